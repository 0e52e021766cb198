#include "inkrig/document/document.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include <QFileInfo>
#include <QUndoCommand>

#include "inkrig/document/document_files.h"
#include "inkrig/document/project_file.h"
#include "inkrig/geometry/build_contours.h"

namespace inkrig::document {
namespace {

QString pointText(const geometry::Vec2& p) {
    return QStringLiteral("(%1, %2)").arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1);
}

bool samePose(const rig::Pose& a, const rig::Pose& b) {
    if (a.rotations.size() != b.rotations.size() || a.rootTranslation != b.rootTranslation)
        return false;
    for (size_t j = 0; j < a.rotations.size(); ++j)
        if (a.rotations[j].coeffs() != b.rotations[j].coeffs())
            return false;
    return true;
}

bool samePoses(const std::vector<rig::Pose>& a, const std::vector<rig::Pose>& b) {
    return std::ranges::equal(a, b, samePose);
}

bool sameStrokes(const std::vector<Stroke>& a, const std::vector<Stroke>& b) {
    return std::ranges::equal(a, b, [](const Stroke& x, const Stroke& y) {
        return x.id == y.id && x.outline.points == y.outline.points &&
               x.outline.pressure == y.outline.pressure && x.outline.hole == y.outline.hole;
    });
}

template <class T>
bool sameTrack(const anim::Track<T>& a, const anim::Track<T>& b) {
    return std::ranges::equal(a.keys(), b.keys(), [](const auto& x, const auto& y) {
        if constexpr (std::is_same_v<T, Eigen::Quaterniond>)
            return x.time == y.time && x.value.coeffs() == y.value.coeffs() &&
                   x.interpolation == y.interpolation;
        else
            return x.time == y.time && x.value == y.value && x.interpolation == y.interpolation;
    });
}

bool sameClip(const anim::Clip& a, const anim::Clip& b) {
    return a.framesPerSecond == b.framesPerSecond && a.length == b.length &&
           a.looping == b.looping && sameTrack(a.rootTranslation, b.rootTranslation) &&
           std::ranges::equal(a.rotations, b.rotations,
                              [](const auto& x, const auto& y) { return sameTrack(x, y); });
}

// True when two states hold the same user data by value (the derived parts follow from it).
bool sameUserData(const DocumentState& a, const DocumentState& b) {
    return sameStrokes(*a.strokes, *b.strokes) && *a.inflation == *b.inflation &&
           *a.rigParams == *b.rigParams && *a.jointEdits == *b.jointEdits &&
           *a.pieceEdits == *b.pieceEdits &&
           samePoses(*a.poses, *b.poses) && sameClip(*a.animation, *b.animation) &&
           *a.motion == *b.motion && a.stale == b.stale;
}

Result<void> invalidEdit(const QString& message) {
    return fail(ErrorCode::InvalidEdit, message.toStdString());
}

template <class T>
Shared<T> share(T value) {
    return std::make_shared<const T>(std::move(value));
}

}  // namespace

namespace detail {

// One undo step: the document's state before and after. Undo and redo install one or the
// other; the removed stroke, the old skeleton, the previous pose live in `m_before`.
class DocumentCommand final : public QUndoCommand {
public:
    DocumentCommand(Document& document, CommandId id, const QString& text, DocumentState before,
                    DocumentState after, DragId drag)
        : QUndoCommand(text),
          m_document(document),
          m_id(id),
          m_drag(drag),
          m_before(std::move(before)),
          m_after(std::move(after)) {}

    // Only the steps of a drag merge, so each command kind has its id only then.
    int id() const override { return m_drag != 0 ? static_cast<int>(m_id) : -1; }

    bool mergeWith(const QUndoCommand* other) override {
        const auto* next = static_cast<const DocumentCommand*>(other);
        if (next->m_drag != m_drag)
            return false;
        m_after = next->m_after;
        setObsolete(sameUserData(m_before, m_after));
        return true;
    }

    void redo() override { m_document.applyState(m_after, changesBetween(m_before, m_after)); }
    void undo() override { m_document.applyState(m_before, changesBetween(m_after, m_before)); }

private:
    Document& m_document;
    CommandId m_id;
    DragId m_drag;
    DocumentState m_before;
    DocumentState m_after;
};

}  // namespace detail

using detail::DocumentCommand;

Document::Document(QObject* parent) : QObject(parent), m_state(DocumentState::empty()) {}

Document::~Document() {
    // The commands refer to the document: delete them while it is still whole.
    m_undoStack.clear();
}

void Document::applyState(const DocumentState& state, Changes changes) {
    m_state = state;
    if (changes)
        emit changed(changes);
}

void Document::setFilePath(const QString& path) {
    if (path == m_filePath)
        return;
    m_filePath = path;
    emit filePathChanged(path);
}

Result<void> Document::push(CommandId id, const QString& text, Result<DocumentState> after,
                            DragId drag, const std::vector<rig::DroppedJointEdit>& dropped) {
    if (!after)
        return std::unexpected(after.error());
    if (sameUserData(m_state, *after) && after->model == m_state.model &&
        after->rigs == m_state.rigs)
        return {};
    m_undoStack.push(new DocumentCommand(*this, id, text, m_state, std::move(*after), drag));
    if (!dropped.empty()) {
        QStringList reasons;
        for (const auto& edit : dropped)
            reasons << QString::fromStdString(edit.reason);
        emit editsDropped(reasons);
    }
    return {};
}

QString Document::jointName(int shape, int joint) const {
    return QString::fromStdString((*m_state.rigs)[shape].skeleton.joints[joint].name);
}

Result<void> Document::checkSkeletonCurrent() const {
    if (m_state.stale <= Stage::Skeleton)
        return invalidEdit("the skeleton is out of date; rebuild the surface first");
    return {};
}

Result<void> Document::checkJoint(int shape, int joint) const {
    if (shape < 0 || shape >= static_cast<int>(m_state.rigs->size()) || joint < 0 ||
        joint >= static_cast<int>((*m_state.rigs)[shape].skeleton.joints.size()))
        return invalidEdit(
            QStringLiteral("there is no joint %1 in shape %2").arg(joint).arg(shape));
    return {};
}

Result<void> Document::checkEditableJoint(int shape, int joint) const {
    if (auto current = checkSkeletonCurrent(); !current)
        return current;
    return checkJoint(shape, joint);
}

Result<DocumentState> Document::withStrokes(std::vector<Stroke> strokes, Stage from,
                                            std::vector<rig::DroppedJointEdit>& dropped) const {
    DocumentState state = m_state;
    for (const Stroke& stroke : strokes)
        state.nextStrokeId = std::max(state.nextStrokeId, stroke.id + 1);
    state.strokes = share(std::move(strokes));
    if (!m_liveUpdate) {
        state.stale = std::min(state.stale, from);
        return state;
    }
    return recompute(std::move(state), from, &dropped);
}

Result<DocumentState> Document::withSkeletonInputs(
    DocumentState state, std::vector<rig::DroppedJointEdit>& dropped) const {
    if (!m_liveUpdate) {
        state.stale = std::min(state.stale, Stage::Skeleton);
        return state;
    }
    return recompute(std::move(state), Stage::Skeleton, &dropped);
}

Result<DocumentState> Document::withJointEdits(std::vector<rig::JointEdit> edits) const {
    DocumentState state = m_state;
    state.jointEdits = share(std::move(edits));
    std::vector<rig::DroppedJointEdit> dropped;
    auto after = recompute(std::move(state), Stage::Skeleton, &dropped);
    if (after && !dropped.empty())
        return fail(ErrorCode::InvalidEdit, dropped.front().reason);
    return after;
}

// Strokes

Result<StrokeId> Document::addStroke(geometry::Outline outline) {
    if (auto valid = geometry::checkOutline(outline, "the stroke"); !valid)
        return std::unexpected(valid.error());
    const StrokeId id = m_state.nextStrokeId;
    std::vector<Stroke> strokes = *m_state.strokes;
    strokes.push_back({id, std::move(outline)});
    std::vector<rig::DroppedJointEdit> dropped;
    if (auto pushed = push(CommandId::AddStroke, tr("Add Stroke"),
                           withStrokes(std::move(strokes), Stage::Surface, dropped), 0, dropped);
        !pushed)
        return std::unexpected(pushed.error());
    return id;
}

Result<void> Document::eraseStroke(StrokeId id) {
    std::vector<Stroke> strokes = *m_state.strokes;
    const auto found = std::ranges::find(strokes, id, &Stroke::id);
    if (found == strokes.end())
        return invalidEdit(QStringLiteral("there is no stroke %1 to erase").arg(id));
    strokes.erase(found);
    std::vector<rig::DroppedJointEdit> dropped;
    return push(CommandId::EraseStroke, tr("Erase Stroke"),
                withStrokes(std::move(strokes), Stage::Surface, dropped), 0, dropped);
}

Result<void> Document::editStroke(StrokeId id, geometry::Outline outline, DragId drag) {
    if (auto valid = geometry::checkOutline(outline, "the stroke"); !valid)
        return valid;
    std::vector<Stroke> strokes = *m_state.strokes;
    const auto found = std::ranges::find(strokes, id, &Stroke::id);
    if (found == strokes.end())
        return invalidEdit(QStringLiteral("there is no stroke %1 to edit").arg(id));
    found->outline = std::move(outline);
    std::vector<rig::DroppedJointEdit> dropped;
    return push(CommandId::EditStroke, tr("Edit Stroke"),
                withStrokes(std::move(strokes), Stage::Surface, dropped), drag, dropped);
}

// Surface

Result<void> Document::setInflationParams(const geometry::InflationParams& params) {
    if (auto valid = geometry::validateInflationParams(params); !valid)
        return valid;
    if (params == *m_state.inflation)
        return {};
    DocumentState state = m_state;
    state.inflation = share(params);
    std::vector<rig::DroppedJointEdit> dropped;
    Result<DocumentState> after = state;
    if (m_liveUpdate)
        after = recompute(std::move(state), Stage::Surface, &dropped);
    else
        after->stale = Stage::Surface;
    return push(CommandId::SetInflation, tr("Change Inflation"), std::move(after), 0, dropped);
}

Result<void> Document::rebuildSurface() {
    if (m_state.stale == Stage::Current)
        return {};
    std::vector<rig::DroppedJointEdit> dropped;
    return push(CommandId::RebuildSurface, tr("Rebuild Surface"),
                recompute(m_state, m_state.stale, &dropped), 0, dropped);
}

// Skeleton

Result<void> Document::computeSkeleton() {
    if (m_state.jointEdits->empty() && m_state.stale == Stage::Current)
        return {};
    DocumentState state = m_state;
    state.jointEdits = share(std::vector<rig::JointEdit>{});
    return push(CommandId::ComputeSkeleton, tr("Compute Skeleton"),
                recompute(std::move(state), Stage::Skeleton));
}

Result<void> Document::setJointParams(const rig::JointParams& params) {
    rig::RigParams rigParams = *m_state.rigParams;
    const bool sensitivityOnly = [&] {
        rig::JointParams other = params;
        other.sensitivity = rigParams.joints.sensitivity;
        return other == rigParams.joints;
    }();
    rigParams.joints = params;
    if (const std::string problem = rig::validateRigParams(rigParams); !problem.empty())
        return fail(ErrorCode::InvalidParameter, problem);
    if (rigParams == *m_state.rigParams)
        return {};
    DocumentState state = m_state;
    state.rigParams = share(rigParams);
    std::vector<rig::DroppedJointEdit> dropped;
    return push(CommandId::SetJointParams,
                sensitivityOnly ? tr("Set Joint Sensitivity") : tr("Change Joint Parameters"),
                withSkeletonInputs(std::move(state), dropped), 0, dropped);
}

Result<void> Document::setJointSensitivity(double sensitivity) {
    rig::JointParams params = m_state.rigParams->joints;
    params.sensitivity = sensitivity;
    return setJointParams(params);
}

Result<void> Document::addJoint(const geometry::Vec2& at) {
    if (auto current = checkSkeletonCurrent(); !current)
        return current;
    const auto place = rig::nearestAxisNode(*m_state.model, at);
    if (!place)
        return invalidEdit(tr("there is no drawing to add a joint to"));
    const geometry::ShapeModel& shape = m_state.model->shapes[place->shape];
    if (place->distance > shape.prunedAxis.radius[place->node])
        return invalidEdit(
            tr("%1 is outside the drawing; click inside a part to add a joint").arg(pointText(at)));
    const rig::Skeleton& skeleton = (*m_state.rigs)[place->shape].skeleton;
    if (const int near = rig::jointNear(shape, skeleton, at);
        near >= 0 && (skeleton.joints[near].position.head<2>() - at).norm() <=
                         0.5 * shape.prunedAxis.radius[skeleton.joints[near].node])
        return invalidEdit(tr("joint %1 is already there").arg(jointName(place->shape, near)));
    std::vector<rig::JointEdit> edits = *m_state.jointEdits;
    edits.push_back(rig::JointEdit::add(at));
    return push(CommandId::AddJoint, tr("Add Joint"), withJointEdits(std::move(edits)));
}

namespace {

// The joint edits with joint `joint` taken away: the Add edit that made it goes, or a Remove
// edit comes; the SetType edit on it goes and is returned.
std::vector<rig::JointEdit> editsWithoutJoint(const geometry::ShapeModel& shape,
                                              const rig::Joint& joint,
                                              const std::vector<rig::JointEdit>& edits,
                                              std::optional<rig::JointEdit>* typeEdit) {
    const geometry::Vec2 at = joint.position.head<2>();
    const double radius = shape.prunedAxis.radius[joint.node];
    auto onJoint = [&](const rig::JointEdit& edit) { return (edit.at - at).norm() <= radius; };
    // The Add edit that made a manual joint: the one nearest it.
    int madeBy = -1;
    if (joint.origin == rig::JointOrigin::Manual)
        for (int e = 0; e < static_cast<int>(edits.size()); ++e)
            if (edits[e].kind == rig::JointEditKind::Add && onJoint(edits[e]) &&
                (madeBy < 0 || (edits[e].at - at).norm() < (edits[madeBy].at - at).norm()))
                madeBy = e;
    std::vector<rig::JointEdit> result;
    for (int e = 0; e < static_cast<int>(edits.size()); ++e) {
        if (edits[e].kind == rig::JointEditKind::SetType && onJoint(edits[e])) {
            if (typeEdit)
                *typeEdit = edits[e];
        } else if (e != madeBy) {
            result.push_back(edits[e]);
        }
    }
    const bool removedAdd = madeBy >= 0;
    if (!removedAdd)
        result.push_back(rig::JointEdit::remove(at));
    return result;
}

}  // namespace

Result<void> Document::removeJoint(int shape, int joint) {
    if (auto valid = checkEditableJoint(shape, joint); !valid)
        return valid;
    const rig::Joint& target = (*m_state.rigs)[shape].skeleton.joints[joint];
    if (target.parent < 0)
        return invalidEdit(tr("the root joint cannot be removed"));
    const geometry::ShapeModel& shapeModel = m_state.model->shapes[shape];
    DocumentState state = m_state;
    state.jointEdits = share(editsWithoutJoint(shapeModel, target, *m_state.jointEdits, nullptr));
    auto after = recompute(state, Stage::Skeleton);
    if (!after)
        return std::unexpected(after.error());
    // A manual joint that took over an automatic one leaves the automatic one behind.
    const rig::Skeleton& rebuilt = (*after->rigs)[shape].skeleton;
    if (std::ranges::any_of(rebuilt.joints,
                            [&](const rig::Joint& j) { return j.node == target.node; })) {
        std::vector<rig::JointEdit> edits = *state.jointEdits;
        edits.push_back(rig::JointEdit::remove(target.position.head<2>()));
        state.jointEdits = share(std::move(edits));
        after = recompute(std::move(state), Stage::Skeleton);
    }
    return push(CommandId::RemoveJoint, tr("Remove Joint %1").arg(jointName(shape, joint)),
                std::move(after));
}

Result<void> Document::moveJoint(int shape, int joint, const geometry::Vec2& to, DragId drag) {
    if (auto valid = checkEditableJoint(shape, joint); !valid)
        return valid;
    const rig::Joint& target = (*m_state.rigs)[shape].skeleton.joints[joint];
    if (target.parent < 0)
        return invalidEdit(tr("the root joint stays at the centre of the body"));
    const geometry::ShapeModel& shapeModel = m_state.model->shapes[shape];
    const geometry::PrunedAxis& axis = shapeModel.prunedAxis;
    const auto place = rig::nearestAxisNode(*m_state.model, to);
    if (!place || place->shape != shape || place->distance > axis.radius[place->node])
        return invalidEdit(
            tr("%1 is outside the part; a joint moves along its part's spine").arg(pointText(to)));
    if (place->node == target.node)
        return {};
    std::optional<rig::JointEdit> typeEdit;
    std::vector<rig::JointEdit> edits =
        editsWithoutJoint(shapeModel, target, *m_state.jointEdits, &typeEdit);
    edits.push_back(rig::JointEdit::add(to));
    if (typeEdit) {
        typeEdit->at = to;
        edits.push_back(*typeEdit);
    }
    return push(CommandId::MoveJoint, tr("Move Joint %1").arg(jointName(shape, joint)),
                withJointEdits(std::move(edits)), drag);
}

Result<void> Document::setJointType(int shape, int joint, rig::JointType type,
                                    const rig::JointLimits& limits) {
    if (auto valid = checkEditableJoint(shape, joint); !valid)
        return valid;
    if (const std::string problem = rig::validJointLimits(type, limits); !problem.empty())
        return fail(ErrorCode::InvalidParameter, problem);
    const rig::Joint& target = (*m_state.rigs)[shape].skeleton.joints[joint];
    const geometry::Vec2 at = target.position.head<2>();
    const double radius = m_state.model->shapes[shape].prunedAxis.radius[target.node];
    std::vector<rig::JointEdit> edits;
    for (const rig::JointEdit& edit : *m_state.jointEdits)
        if (edit.kind != rig::JointEditKind::SetType || (edit.at - at).norm() > radius)
            edits.push_back(edit);
    edits.push_back(rig::JointEdit::setType(at, type, limits));
    DocumentState state = m_state;
    state.jointEdits = share(std::move(edits));
    auto after = recompute(std::move(state), Stage::Skeleton);
    if (!after)
        return std::unexpected(after.error());
    // The pose stays within the new limits.
    std::vector<rig::Pose> poses = *after->poses;
    poses[shape] = rig::clampToLimits((*after->rigs)[shape].skeleton, poses[shape]);
    after->poses = share(std::move(poses));
    return push(CommandId::SetJointType,
                (type == rig::JointType::Hinge ? tr("Make %1 a Hinge") : tr("Make %1 a Ball Joint"))
                    .arg(jointName(shape, joint)),
                std::move(after));
}

Result<void> Document::attachPiece(int piece, int target, int joint) {
    if (auto current = checkSkeletonCurrent(); !current)
        return current;
    const auto& rigs = *m_state.rigs;
    if (piece <= 0 || piece >= int(rigs.size()))
        return invalidEdit(piece == 0 ? tr("the body (the largest shape) does not hang from anything")
                                      : tr("there is no piece %1").arg(piece + 1));
    if (target >= piece)
        return invalidEdit(tr("a piece hangs from a larger shape only"));
    if (target >= 0)
        if (auto valid = checkJoint(target, joint); !valid)
            return valid;
    rig::PieceEdit edit;
    // A place inside the piece: its root sits on its axis.
    edit.piece = rigs[size_t(piece)].skeleton.joints[0].position.head<2>();
    edit.free = target < 0;
    if (target >= 0)
        edit.to = rigs[size_t(target)].skeleton.joints[size_t(joint)].position.head<2>();
    std::vector<rig::PieceEdit> edits;
    for (const rig::PieceEdit& old : *m_state.pieceEdits)
        if (rig::shapeAt(*m_state.model, old.piece) != piece)
            edits.push_back(old);
    edits.push_back(edit);
    DocumentState state = m_state;
    state.pieceEdits = share(std::move(edits));
    auto after = recompute(std::move(state), Stage::Skeleton);
    if (!after)
        return std::unexpected(after.error());
    if ((*after->rigs)[size_t(piece)].attachedTo == rigs[size_t(piece)].attachedTo)
        return {};  // nothing changes
    return push(CommandId::AttachPiece,
                target < 0 ? tr("Free Piece %1").arg(piece + 1)
                           : tr("Attach Piece %1 to %2").arg(piece + 1).arg(jointName(target, joint)),
                std::move(after));
}

// Skin

Result<void> Document::bindSkin(const rig::WeightParams& params) {
    rig::RigParams rigParams = *m_state.rigParams;
    rigParams.weights = params;
    if (const std::string problem = rig::validateRigParams(rigParams); !problem.empty())
        return fail(ErrorCode::InvalidParameter, problem);
    if (rigParams == *m_state.rigParams && m_state.stale == Stage::Current)
        return {};
    DocumentState state = m_state;
    state.rigParams = share(rigParams);
    Result<DocumentState> after = state;
    if (m_liveUpdate)
        after = recompute(std::move(state), Stage::Skin);
    else
        after->stale = std::min(after->stale, Stage::Skin);
    return push(CommandId::BindSkin,
                params.method == rig::WeightMethod::Smooth ? tr("Bind Skin (Smooth Weights)")
                                                           : tr("Bind Skin (Paper Weights)"),
                std::move(after));
}

// Pose and animation

namespace {

// The clip of a state, or a new one for the first shape's joints.
anim::Clip clipToEdit(const DocumentState& state) {
    if (!state.animation->rotations.empty())
        return *state.animation;
    return anim::Clip::forJoints(state.rigs->front().skeleton.joints.size(), 30.0, 0.0);
}

// Groups key references by track: joint → indices (−1 is the root).
std::map<int, std::vector<size_t>> byTrack(std::span<const KeyRef> keys) {
    std::map<int, std::vector<size_t>> tracks;
    for (const KeyRef& key : keys)
        tracks[key.joint].push_back(key.index);
    return tracks;
}

}  // namespace

Result<void> Document::poseJoint(int shape, int joint, const Eigen::Quaterniond& rotation,
                                 DragId drag, std::optional<PoseTime> at) {
    if (auto valid = checkJoint(shape, joint); !valid)
        return valid;
    if (at && (!std::isfinite(at->time) || at->time < 0.0))
        return fail(ErrorCode::InvalidParameter, "a key's time must be 0 or later");
    const bool onTimeline = at && shape == 0;
    std::vector<rig::Pose> poses = *m_state.poses;
    rig::Pose& pose = poses[shape];
    if (onTimeline && !m_state.animation->rotations.empty())
        pose = animationPose(at->time);
    pose.rotations[joint] = rig::normalizedOrIdentity(rotation);
    pose = rig::clampToLimits((*m_state.rigs)[shape].skeleton, pose);
    DocumentState state = m_state;
    if (onTimeline && at->autoKey) {
        anim::Clip clip = clipToEdit(m_state);
        auto& track = clip.rotations[joint];
        // A key already there keeps its interpolation: auto-key changes values, not curves.
        const auto existing = std::ranges::find_if(track.keys(), [&](const auto& key) {
            return std::abs(key.time - at->time) <= 1e-9;
        });
        track.setKey(at->time, pose.rotations[joint],
                     existing != track.keys().end() ? existing->interpolation
                                                    : anim::Interpolation::Smooth);
        clip.length = std::max(clip.length, at->time);
        state.animation = share(std::move(clip));
    }
    state.poses = share(std::move(poses));
    return push(CommandId::PoseJoint, tr("Pose Joint %1").arg(jointName(shape, joint)),
                std::move(state), drag);
}

Result<void> Document::setRootTranslation(int shape, const geometry::Vec3& translation,
                                          DragId drag) {
    if (auto valid = checkJoint(shape, 0); !valid)
        return valid;
    if (!translation.allFinite())
        return fail(ErrorCode::InvalidParameter, "the root translation must be finite");
    std::vector<rig::Pose> poses = *m_state.poses;
    poses[shape].rootTranslation = translation;
    DocumentState state = m_state;
    state.poses = share(std::move(poses));
    return push(CommandId::PoseJoint, tr("Move Root"), std::move(state), drag);
}

Result<void> Document::resetPose() {
    std::vector<rig::Pose> poses;
    for (const rig::ShapeRig& rig : *m_state.rigs)
        poses.push_back(rig::Pose::rest(rig.skeleton));
    if (samePoses(poses, *m_state.poses))
        return {};
    DocumentState state = m_state;
    state.poses = share(std::move(poses));
    return push(CommandId::ResetPose, tr("Reset Pose"), std::move(state));
}

Result<void> Document::setAnimation(anim::Clip clip) {
    if (!clip.rotations.empty()) {
        if (m_state.rigs->empty())
            return invalidEdit(tr("there is no skeleton to animate"));
        if (const std::string problem = clip.validate(m_state.rigs->front().skeleton.joints.size());
            !problem.empty())
            return fail(ErrorCode::InvalidParameter, problem);
    }
    const QString text = clip.rotations.empty() ? tr("Remove Animation") : tr("Set Animation");
    DocumentState state = m_state;
    state.animation = share(std::move(clip));
    return push(CommandId::SetAnimation, text, std::move(state));
}

bool KeyClipboard::empty() const {
    return root.empty() &&
           std::ranges::all_of(rotations, [](const auto& keys) { return keys.empty(); });
}


Result<void> Document::checkKeys(std::span<const KeyRef> keys) const {
    const anim::Clip& clip = *m_state.animation;
    for (const KeyRef& key : keys) {
        const size_t size = key.joint < 0 ? clip.rootTranslation.size()
                            : key.joint < int(clip.rotations.size())
                                ? clip.rotations[key.joint].size()
                                : 0;
        if (key.index >= size)
            return invalidEdit(tr("there is no key %1 on that track").arg(key.index));
    }
    if (keys.empty())
        return invalidEdit(tr("no keys are selected"));
    return {};
}

Result<void> Document::insertKeys(std::span<const int> joints, bool root, double time,
                                  anim::Interpolation interpolation) {
    if (m_state.rigs->empty())
        return invalidEdit(tr("there is no skeleton to animate"));
    if (!std::isfinite(time) || time < 0.0)
        return fail(ErrorCode::InvalidParameter, "a key's time must be 0 or later");
    const rig::Pose& pose = m_state.poses->front();
    anim::Clip clip = clipToEdit(m_state);
    for (int joint : joints) {
        if (joint < 0 || joint >= int(clip.rotations.size()))
            return invalidEdit(tr("there is no joint %1 to key").arg(joint));
        clip.rotations[joint].setKey(time, pose.rotations[joint], interpolation);
    }
    if (root)
        clip.rootTranslation.setKey(time, pose.rootTranslation, interpolation);
    if (joints.empty() && !root)
        return invalidEdit(tr("select the joints to key"));
    clip.length = std::max(clip.length, time);
    DocumentState state = m_state;
    state.animation = share(std::move(clip));
    return push(CommandId::InsertKeys, tr("Insert Keyframe"), std::move(state));
}

Result<void> Document::removeKeys(std::span<const KeyRef> keys) {
    if (auto valid = checkKeys(keys); !valid)
        return valid;
    anim::Clip clip = *m_state.animation;
    for (const auto& [joint, indices] : byTrack(keys)) {
        if (joint < 0)
            clip.rootTranslation.removeKeys(indices);
        else
            clip.rotations[joint].removeKeys(indices);
    }
    DocumentState state = m_state;
    state.animation = share(std::move(clip));
    return push(CommandId::RemoveKeys, keys.size() == 1 ? tr("Delete Key") : tr("Delete Keys"),
                std::move(state));
}

Result<std::vector<KeyRef>> Document::moveKeys(std::span<const KeyRef> keys, double offset,
                                               DragId drag) {
    if (auto valid = checkKeys(keys); !valid)
        return std::unexpected(valid.error());
    if (!std::isfinite(offset))
        return fail(ErrorCode::InvalidParameter, "the offset must be a finite number of seconds");
    anim::Clip clip = *m_state.animation;
    std::vector<KeyRef> moved;
    for (const auto& [joint, indices] : byTrack(keys)) {
        auto place = [&](auto& track) {
            std::vector<double> times;
            double earliest = std::numeric_limits<double>::infinity();
            for (size_t i : indices)
                earliest = std::min(earliest, track.keys()[i].time);
            const double applied = std::max(offset, -earliest);
            for (size_t i : indices)
                times.push_back(track.keys()[i].time + applied);
            track.moveKeys(indices, offset);
            for (double t : times)
                for (size_t i = 0; i < track.size(); ++i)
                    if (std::abs(track.keys()[i].time - t) < 1e-9)
                        moved.push_back({joint, i});
        };
        if (joint < 0)
            place(clip.rootTranslation);
        else
            place(clip.rotations[joint]);
    }
    double last = clip.length;
    for (const auto& track : clip.rotations)
        if (!track.empty())
            last = std::max(last, track.keys().back().time);
    if (!clip.rootTranslation.empty())
        last = std::max(last, clip.rootTranslation.keys().back().time);
    clip.length = last;
    DocumentState state = m_state;
    state.animation = share(std::move(clip));
    if (auto pushed = push(CommandId::MoveKeys, tr("Move Keys"), std::move(state), drag); !pushed)
        return std::unexpected(pushed.error());
    std::ranges::sort(moved);
    moved.erase(std::unique(moved.begin(), moved.end()), moved.end());
    return moved;
}

Result<void> Document::setKeyInterpolation(std::span<const KeyRef> keys,
                                           anim::Interpolation interpolation) {
    if (auto valid = checkKeys(keys); !valid)
        return valid;
    anim::Clip clip = *m_state.animation;
    for (const KeyRef& key : keys) {
        if (key.joint < 0)
            clip.rootTranslation.setInterpolation(key.index, interpolation);
        else
            clip.rotations[key.joint].setInterpolation(key.index, interpolation);
    }
    const char* names[] = {"Constant", "Linear", "Smooth"};
    DocumentState state = m_state;
    state.animation = share(std::move(clip));
    return push(CommandId::SetInterpolation,
                tr("Interpolation: %1").arg(tr(names[static_cast<int>(interpolation)])),
                std::move(state));
}

Result<void> Document::setClipTiming(double framesPerSecond, double length, bool looping) {
    if (m_state.rigs->empty())
        return invalidEdit(tr("there is no skeleton to animate"));
    anim::Clip clip = clipToEdit(m_state);
    clip.framesPerSecond = framesPerSecond;
    clip.length = length;
    clip.looping = looping;
    if (const std::string problem = clip.validate(clip.rotations.size()); !problem.empty())
        return fail(ErrorCode::InvalidParameter, problem);
    DocumentState state = m_state;
    state.animation = share(std::move(clip));
    return push(CommandId::SetClipTiming, tr("Change Clip Timing"), std::move(state));
}

KeyClipboard Document::copyKeys(double from, double to, std::span<const int> joints) const {
    KeyClipboard clipboard;
    const anim::Clip& clip = *m_state.animation;
    clipboard.rotations.resize(clip.rotations.size());
    for (int joint : joints) {
        if (joint < 0)
            clipboard.root = clip.rootTranslation.copyRange(from, to);
        else if (joint < int(clip.rotations.size()))
            clipboard.rotations[joint] = clip.rotations[joint].copyRange(from, to);
    }
    return clipboard;
}

Result<void> Document::pasteKeys(const KeyClipboard& keys, double time) {
    if (m_state.rigs->empty())
        return invalidEdit(tr("there is no skeleton to animate"));
    if (keys.empty())
        return invalidEdit(tr("there are no copied keys to paste"));
    if (!std::isfinite(time) || time < 0.0)
        return fail(ErrorCode::InvalidParameter, "keys are pasted at 0 or later");
    anim::Clip clip = clipToEdit(m_state);
    if (keys.rotations.size() > clip.rotations.size())
        return invalidEdit(tr("the keys were copied from another skeleton"));
    double last = clip.length;
    for (size_t j = 0; j < keys.rotations.size(); ++j) {
        clip.rotations[j].paste(keys.rotations[j], time);
        if (!clip.rotations[j].empty())
            last = std::max(last, clip.rotations[j].keys().back().time);
    }
    clip.rootTranslation.paste(keys.root, time);
    if (!clip.rootTranslation.empty())
        last = std::max(last, clip.rootTranslation.keys().back().time);
    clip.length = last;
    DocumentState state = m_state;
    state.animation = share(std::move(clip));
    return push(CommandId::PasteKeys, tr("Paste Keys"), std::move(state));
}

Result<anim::RetargetTally> Document::retargetMotion(const anim::MotionClip& clip,
                                                     MotionSource source) {
    if (m_state.rigs->empty())
        return std::unexpected(
            invalidEdit(tr("there is no skeleton to retarget the motion onto")).error());
    if (auto current = checkSkeletonCurrent(); !current)
        return std::unexpected(current.error());
    auto retargeted = anim::retargetMotion(clip, m_state.rigs->front().skeleton, source.mapping,
                                           source.params);
    if (!retargeted)
        return std::unexpected(retargeted.error());
    DocumentState state = m_state;
    state.animation = share(std::move(retargeted->clip));
    state.motion = share(std::move(source));
    const QString name = QFileInfo(QString::fromStdString(state.motion->clipPath)).fileName();
    if (auto pushed = push(CommandId::RetargetMotion,
                           name.isEmpty() ? tr("Retarget Motion") : tr("Retarget %1").arg(name),
                           std::move(state));
        !pushed)
        return std::unexpected(pushed.error());
    return std::move(retargeted->tally);
}

rig::Pose Document::animationPose(double time) const {
    if (m_state.rigs->empty())
        return {};
    if (m_state.animation->rotations.empty())
        return m_state.poses->front();
    rig::Pose pose;
    anim::samplePose(*m_state.animation, anim::hingeJoints(m_state.rigs->front().skeleton), time,
                     pose);
    return pose;
}

Result<std::vector<std::string>> Document::resetTo(const Project& project) {
    std::vector<std::string> warnings;
    auto state = stateOfProject(project, &warnings);
    if (!state)
        return std::unexpected(state.error());
    resetToState(std::move(*state));
    return warnings;
}

void Document::resetToState(DocumentState state) {
    m_undoStack.clear();
    const Changes changes = changesBetween(m_state, state) | Change::Stale;
    applyState(state, changes);
    m_undoStack.setClean();
}

Result<void> Document::save(const QString& path) {
    if (auto saved = saveProjectFile(project(), path); !saved)
        return saved;
    m_undoStack.setClean();
    setFilePath(path);
    return {};
}

Result<std::vector<std::string>> Document::open(const QString& path) {
    auto opened = loadProject(path);
    if (!opened)
        return std::unexpected(opened.error());
    resetToState(std::move(opened->state));
    setFilePath(path);
    return std::move(opened->warnings);
}

Result<std::vector<std::string>> Document::restoreRecovery(const QString& path) {
    auto opened = loadProject(path);
    if (!opened)
        return std::unexpected(opened.error());
    resetToState(std::move(opened->state));
    // A clean index that no step reaches: the document counts as modified until saved.
    m_undoStack.resetClean();
    setFilePath(opened->recoveryOf);
    return std::move(opened->warnings);
}

}  // namespace inkrig::document
