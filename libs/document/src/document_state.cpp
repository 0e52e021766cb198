#include "inkrig/document/document_state.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <map>
#include <set>

namespace inkrig::document {
namespace {

std::uint64_t nextSkeletonRevision() {
    static std::atomic<std::uint64_t> revision{0};
    return ++revision;
}

// For every joint of every new rig, the joint of the same shape's old rig at its place (within
// half the part's width there), or -1.
std::vector<std::vector<int>> matchJoints(const geometry::Model& model,
                                          const std::vector<rig::ShapeRig>& oldRigs,
                                          const std::vector<rig::ShapeRig>& newRigs) {
    std::vector<std::vector<int>> match(newRigs.size());
    for (size_t s = 0; s < newRigs.size(); ++s) {
        const auto& joints = newRigs[s].skeleton.joints;
        match[s].assign(joints.size(), -1);
        if (s >= oldRigs.size())
            continue;
        const auto& old = oldRigs[s].skeleton.joints;
        for (size_t j = 0; j < joints.size(); ++j) {
            const double tolerance = 0.5 * model.shapes[s].prunedAxis.radius[joints[j].node];
            double best = std::numeric_limits<double>::infinity();
            for (size_t k = 0; k < old.size(); ++k) {
                const double d = (old[k].position - joints[j].position).norm();
                if (d <= tolerance && d < best) {
                    best = d;
                    match[s][j] = static_cast<int>(k);
                }
            }
        }
    }
    return match;
}

rig::Pose remapPose(const rig::Pose& pose, const std::vector<int>& match) {
    rig::Pose result;
    result.rootTranslation = pose.rootTranslation;
    result.rotations.reserve(match.size());
    for (int old : match)
        result.rotations.push_back(old >= 0 && old < static_cast<int>(pose.rotations.size())
                                       ? pose.rotations[old]
                                       : Eigen::Quaterniond::Identity());
    return result;
}

std::vector<geometry::Outline> outlinesOf(const std::vector<Stroke>& strokes) {
    std::vector<geometry::Outline> outlines;
    outlines.reserve(strokes.size());
    for (const Stroke& stroke : strokes)
        outlines.push_back(stroke.outline);
    return outlines;
}

Result<void> runSurface(DocumentState& state) {
    if (state.strokes->empty()) {
        if (auto valid = geometry::validateInflationParams(*state.inflation); !valid)
            return valid;
        state.model = std::make_shared<const geometry::Model>();
        return {};
    }
    auto model = geometry::buildModel(outlinesOf(*state.strokes), *state.inflation);
    if (!model)
        return std::unexpected(model.error());
    state.model = std::make_shared<const geometry::Model>(std::move(*model));
    return {};
}

// The edits without those the rig build dropped (by index).
template <class Edit>
void dropEdits(Shared<std::vector<Edit>>& edits, const std::vector<rig::DroppedJointEdit>& gone) {
    if (gone.empty())
        return;
    std::set<int> indices;
    for (const auto& edit : gone)
        indices.insert(edit.edit);
    std::vector<Edit> kept;
    for (int e = 0; e < static_cast<int>(edits->size()); ++e)
        if (!indices.contains(e))
            kept.push_back((*edits)[e]);
    edits = std::make_shared<const std::vector<Edit>>(std::move(kept));
}

Result<void> runSkeleton(DocumentState& state, std::vector<rig::DroppedJointEdit>* dropped) {
    // The old rigs lend their bone-heat systems where the surface is the same.
    const std::span<const rig::ShapeRig> old =
        state.rigs ? std::span<const rig::ShapeRig>(*state.rigs) : std::span<const rig::ShapeRig>{};
    auto build =
        rig::buildRig(*state.model, *state.rigParams, *state.jointEdits, *state.pieceEdits, old);
    if (!build)
        return std::unexpected(build.error());
    dropEdits(state.jointEdits, build->dropped);
    if (dropped)
        dropped->insert(dropped->end(), build->dropped.begin(), build->dropped.end());
    // Piece edits that no longer apply go too; stateOfProject() counts them.
    dropEdits(state.pieceEdits, build->droppedPieceEdits);
    const auto match = matchJoints(*state.model, *state.rigs, build->rigs);
    std::vector<rig::Pose> poses;
    for (size_t s = 0; s < build->rigs.size(); ++s)
        poses.push_back(s < state.poses->size() ? remapPose((*state.poses)[s], match[s])
                                                : rig::Pose::rest(build->rigs[s].skeleton));
    if (!state.animation->rotations.empty()) {
        // The tracks follow their joints; a new joint starts without keys.
        anim::Clip clip = *state.animation;
        clip.rotations.assign(build->rigs.empty() ? 0 : build->rigs[0].skeleton.joints.size(), {});
        for (size_t j = 0; j < clip.rotations.size(); ++j)
            if (const int old = match[0][j];
                old >= 0 && old < int(state.animation->rotations.size()))
                clip.rotations[j] = state.animation->rotations[old];
        if (clip.rotations.empty())
            clip = anim::Clip{};
        state.animation = std::make_shared<const anim::Clip>(std::move(clip));
    }
    state.poses = std::make_shared<const std::vector<rig::Pose>>(std::move(poses));
    state.rigs = std::make_shared<const std::vector<rig::ShapeRig>>(std::move(build->rigs));
    state.skeletonRevision = nextSkeletonRevision();
    return {};
}

void runSkin(DocumentState& state) {
    auto rigs = *state.rigs;
    for (size_t s = 0; s < rigs.size(); ++s)
        rig::bindSkin(state.model->shapes[s], state.rigParams->weights, rigs[s]);
    state.rigs = std::make_shared<const std::vector<rig::ShapeRig>>(std::move(rigs));
}

}  // namespace

DocumentState DocumentState::empty() {
    DocumentState state;
    state.strokes = std::make_shared<const std::vector<Stroke>>();
    state.inflation = std::make_shared<const geometry::InflationParams>();
    state.rigParams = std::make_shared<const rig::RigParams>();
    state.jointEdits = std::make_shared<const std::vector<rig::JointEdit>>();
    state.pieceEdits = std::make_shared<const std::vector<rig::PieceEdit>>();
    state.model = std::make_shared<const geometry::Model>();
    state.rigs = std::make_shared<const std::vector<rig::ShapeRig>>();
    state.poses = std::make_shared<const std::vector<rig::Pose>>();
    state.animation = std::make_shared<const anim::Clip>();
    state.motion = std::make_shared<const MotionSource>();
    return state;
}

Changes changesBetween(const DocumentState& before, const DocumentState& after) {
    Changes changes;
    auto mark = [&](bool changed, Change change) {
        if (changed)
            changes |= change;
    };
    mark(before.strokes != after.strokes, Change::Strokes);
    mark(before.inflation != after.inflation || before.rigParams != after.rigParams,
         Change::Parameters);
    mark(before.jointEdits != after.jointEdits || before.pieceEdits != after.pieceEdits,
         Change::JointEdits);
    mark(before.model != after.model, Change::Surface);
    mark(before.skeletonRevision != after.skeletonRevision, Change::Skeleton);
    mark(before.rigs != after.rigs, Change::Weights);
    mark(before.poses != after.poses, Change::Pose);
    mark(before.animation != after.animation, Change::Animation);
    mark(before.motion != after.motion, Change::Motion);
    mark(before.stale != after.stale, Change::Stale);
    return changes;
}

Result<DocumentState> recompute(DocumentState state, Stage from,
                                std::vector<rig::DroppedJointEdit>* dropped) {
    from = std::min(from, state.stale);
    if (from <= Stage::Surface)
        if (auto done = runSurface(state); !done)
            return std::unexpected(done.error());
    if (from <= Stage::Skeleton) {
        if (auto done = runSkeleton(state, dropped); !done)
            return std::unexpected(done.error());
    } else if (from <= Stage::Skin) {
        runSkin(state);
    }
    state.stale = Stage::Current;
    return state;
}

rig::SampledClip bakedAnimation(const DocumentState& state) {
    if (state.animation->rotations.empty() || state.rigs->empty())
        return {};
    return anim::bake(*state.animation, state.rigs->front().skeleton);
}

Project projectOf(const DocumentState& state) {
    Project project;
    project.strokes = *state.strokes;
    project.nextStrokeId = state.nextStrokeId;
    project.inflation = *state.inflation;
    project.rig = *state.rigParams;
    project.jointEdits = *state.jointEdits;
    project.pieceEdits = *state.pieceEdits;
    project.poses = *state.poses;
    project.animation = *state.animation;
    project.motion = *state.motion;
    for (const rig::ShapeRig& rig : *state.rigs) {
        std::vector<std::string> names;
        for (const rig::Joint& joint : rig.skeleton.joints)
            names.push_back(joint.name);
        project.jointNames.push_back(std::move(names));
    }
    return project;
}

namespace {

// The rotations of a pose given per named joint, in the skeleton's order; unknown names are
// reported.
Result<rig::Pose> poseForSkeleton(const rig::Pose& pose, const std::vector<std::string>* names,
                                  const rig::Skeleton& skeleton, const std::string& what,
                                  std::vector<std::string>* warnings) {
    const size_t count = names ? names->size() : skeleton.joints.size();
    if (pose.rotations.size() != count)
        return fail(ErrorCode::ParseError, what + " has " + std::to_string(pose.rotations.size()) +
                                               " rotations for " + std::to_string(count) +
                                               " joints");
    if (!names)
        return pose;
    std::map<std::string, int> index;
    for (int j = 0; j < static_cast<int>(skeleton.joints.size()); ++j)
        index[skeleton.joints[j].name] = j;
    rig::Pose result = rig::Pose::rest(skeleton);
    result.rootTranslation = pose.rootTranslation;
    for (size_t k = 0; k < count; ++k) {
        const auto found = index.find((*names)[k]);
        if (found != index.end())
            result.rotations[found->second] = pose.rotations[k];
        else if (warnings)
            warnings->push_back(what + ": the skeleton has no joint \"" + (*names)[k] +
                                "\" any more; its rotation is left out");
    }
    return result;
}

}  // namespace

Result<DocumentState> stateOfProject(const Project& project, std::vector<std::string>* warnings) {
    std::set<StrokeId> ids;
    for (const Stroke& stroke : project.strokes)
        if (stroke.id == 0 || !ids.insert(stroke.id).second)
            return fail(ErrorCode::ParseError,
                        "stroke id " + std::to_string(stroke.id) + " is 0 or repeated");
    const StrokeId aboveAll = ids.empty() ? 1 : *ids.rbegin() + 1;
    if (project.nextStrokeId != 0 && project.nextStrokeId < aboveAll)
        return fail(ErrorCode::ParseError, "nextStrokeId: " + std::to_string(project.nextStrokeId) +
                                               " is not above stroke id " +
                                               std::to_string(aboveAll - 1));
    if (const std::string problem = rig::validateRigParams(project.rig); !problem.empty())
        return fail(ErrorCode::InvalidParameter, problem);
    DocumentState state = DocumentState::empty();
    state.strokes = std::make_shared<const std::vector<Stroke>>(project.strokes);
    state.nextStrokeId = std::max(project.nextStrokeId, aboveAll);
    state.inflation = std::make_shared<const geometry::InflationParams>(project.inflation);
    state.rigParams = std::make_shared<const rig::RigParams>(project.rig);
    state.jointEdits = std::make_shared<const std::vector<rig::JointEdit>>(project.jointEdits);
    state.pieceEdits = std::make_shared<const std::vector<rig::PieceEdit>>(project.pieceEdits);
    std::vector<rig::DroppedJointEdit> dropped;
    auto built = recompute(std::move(state), Stage::Surface, &dropped);
    if (!built)
        return built;
    if (warnings)
        for (const auto& edit : dropped)
            warnings->push_back("joint edit " + std::to_string(edit.edit + 1) +
                                " was dropped: " + edit.reason);
    if (warnings && built && built->pieceEdits->size() < project.pieceEdits.size())
        warnings->push_back(std::to_string(project.pieceEdits.size() - built->pieceEdits->size()) +
                            " piece edit(s) were dropped: their pieces or joints are gone");
    const auto& rigs = *built->rigs;
    auto namesOf = [&](size_t shape) -> const std::vector<std::string>* {
        return shape < project.jointNames.size() ? &project.jointNames[shape] : nullptr;
    };
    if (!project.poses.empty()) {
        if (project.poses.size() != rigs.size())
            return fail(ErrorCode::ParseError,
                        "the project has " + std::to_string(project.poses.size()) + " poses for " +
                            std::to_string(rigs.size()) + " shapes");
        std::vector<rig::Pose> poses;
        for (size_t s = 0; s < rigs.size(); ++s) {
            auto pose = poseForSkeleton(project.poses[s], namesOf(s), rigs[s].skeleton,
                                        "the pose of shape " + std::to_string(s + 1), warnings);
            if (!pose)
                return std::unexpected(pose.error());
            poses.push_back(std::move(*pose));
        }
        built->poses = std::make_shared<const std::vector<rig::Pose>>(std::move(poses));
    }
    if (!project.animation.rotations.empty()) {
        if (rigs.empty())
            return fail(ErrorCode::ParseError, "the project has an animation but no drawing");
        const anim::Clip& given = project.animation;
        const std::vector<std::string>* names = namesOf(0);
        const size_t count = names ? names->size() : rigs[0].skeleton.joints.size();
        if (given.rotations.size() != count)
            return fail(ErrorCode::ParseError,
                        "the animation has " + std::to_string(given.rotations.size()) +
                            " tracks for " + std::to_string(count) + " joints");
        anim::Clip clip = given;
        if (names) {
            // Tracks go to the joints of the same name.
            std::map<std::string, int> index;
            for (int j = 0; j < static_cast<int>(rigs[0].skeleton.joints.size()); ++j)
                index[rigs[0].skeleton.joints[j].name] = j;
            clip.rotations.assign(rigs[0].skeleton.joints.size(), {});
            for (size_t k = 0; k < count; ++k) {
                const auto found = index.find((*names)[k]);
                if (found != index.end())
                    clip.rotations[found->second] = given.rotations[k];
                else if (warnings && !given.rotations[k].empty())
                    warnings->push_back("the animation: the skeleton has no joint \"" +
                                        (*names)[k] + "\" any more; its keys are left out");
            }
        }
        if (const std::string problem = clip.validate(rigs[0].skeleton.joints.size());
            !problem.empty())
            return fail(ErrorCode::ParseError, "the animation: " + problem);
        built->animation = std::make_shared<const anim::Clip>(std::move(clip));
    }
    if (!project.motion.empty()) {
        const double flat = project.motion.params.flatThreshold;
        if (!(flat > 0.0 && flat < 1.0))
            return fail(ErrorCode::ParseError, "motion.flatThreshold: must be in (0, 1)");
        built->motion = std::make_shared<const MotionSource>(project.motion);
    }
    return built;
}

}  // namespace inkrig::document
