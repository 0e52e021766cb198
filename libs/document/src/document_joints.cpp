// The document's commands on the skeleton, its joints and pieces, and the skin.

#include "inkrig/document/document.h"

#include <algorithm>

#include "document_edits.h"

namespace inkrig::document {

using namespace detail;

// Skeleton

Result<void> Document::computeSkeleton() {
    if (m_state.jointEdits->empty() && m_state.stale == Stage::Current)
        return {};
    DocumentState state = m_state;
    state.jointEdits = share(std::vector<rig::JointEdit>{});
    return push(undoEntry(UndoStep::ComputeSkeleton), recompute(std::move(state), Stage::Skeleton));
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
    return push(undoEntry(sensitivityOnly ? UndoStep::SetJointSensitivity
                                          : UndoStep::ChangeJointParameters),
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
    return push(undoEntry(UndoStep::AddJoint), withJointEdits(std::move(edits)));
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
    return push(undoEntry(UndoStep::RemoveJoint, {jointName(shape, joint)}), std::move(after));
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
    return push(undoEntry(UndoStep::MoveJoint, {jointName(shape, joint)}),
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
    return push(
        undoEntry(type == rig::JointType::Hinge ? UndoStep::MakeHinge : UndoStep::MakeBallJoint,
                  {jointName(shape, joint)}),
        std::move(after));
}

Result<void> Document::attachPiece(int piece, int target, int joint) {
    if (auto current = checkSkeletonCurrent(); !current)
        return current;
    const auto& rigs = *m_state.rigs;
    if (piece <= 0 || piece >= int(rigs.size()))
        return invalidEdit(piece == 0
                               ? tr("the body (the largest shape) does not hang from anything")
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
    return push(target < 0 ? undoEntry(UndoStep::FreePiece, {QString::number(piece + 1)})
                           : undoEntry(UndoStep::AttachPiece,
                                       {QString::number(piece + 1), jointName(target, joint)}),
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
    return push(undoEntry(params.method == rig::WeightMethod::Heat     ? UndoStep::BindSkinHeat
                          : params.method == rig::WeightMethod::Smooth ? UndoStep::BindSkinSmooth
                                                                       : UndoStep::BindSkinPaper),
                std::move(after));
}

}  // namespace inkrig::document
