#include "inkrig/rig/build_rig.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "inkrig/base/progress.h"
#include "inkrig/rig/measure_body_field.h"
#include "inkrig/rig/symmetrise_joints.h"

namespace inkrig::rig {

std::string validateRigParams(const RigParams& params) {
    const JointParams& j = params.joints;
    if (!(j.sensitivity > 0.0 && j.sensitivity <= 10.0))
        return "joint sensitivity must be in (0, 10], got " + std::to_string(j.sensitivity);
    if (!(j.minPartSize >= -1.0 && j.minPartSize <= 10.0))
        return "minimum part size must be in [-1, 10], got " + std::to_string(j.minPartSize);
    if (!(j.chainAspect >= 1.0 && j.chainSpacing > 0.0 && std::isfinite(j.chainAspect) &&
          std::isfinite(j.chainSpacing)))
        return "chain aspect must be ≥ 1 and chain spacing > 0";
    const JointTypeParams& t = params.types;
    const auto angle = [](double a) { return a >= 0.0 && a <= std::numbers::pi; };
    if (!(t.hingeAspect >= 0.0 && t.hingeAspect <= 1e6))
        return "hinge aspect must be in [0, 10^6], got " + std::to_string(t.hingeAspect);
    if (!(angle(t.hingeLimit) && angle(t.chainLimit) && angle(t.ballSwing) && angle(t.ballTwist)))
        return "joint limits (hinge, chain, swing, twist) must be angles in [0, π]";
    if (!(params.weights.blend > 0.0 && params.weights.blend <= 4.0))
        return "weight blend must be in (0, 4], got " + std::to_string(params.weights.blend);
    return {};
}

void bindSkin(const geometry::ShapeModel& shape, const WeightParams& params, ShapeRig& rig) {
    rig.bindings = bindToSpine(shape, rig.tree, rig.skeleton);
    rig.weights = computeWeights(shape, rig.tree, rig.skeleton, rig.bindings, params, &rig.heat);
    rig.skeleton.body = measureBodyField(shape.surface, rig.bindings);
}

ShapeRig buildShapeRig(const geometry::ShapeModel& shape, const RigParams& params,
                       std::span<const std::pair<int, JointEdit>> edits,
                       std::vector<DroppedJointEdit>* dropped,
                       std::shared_ptr<const HeatSystem> heat) {
    ShapeRig rig;
    rig.heat = std::move(heat);
    rig.tree = buildSpineTree(shape);
    std::vector<JointSite> sites = findJoints(shape, rig.tree, params.joints);
    const MirrorAxis axis = params.joints.symmetric ? findMirrorAxis(shape.shape) : MirrorAxis{};
    if (params.joints.symmetric)
        sites = symmetriseJointSites(shape, axis, rig.tree, std::move(sites), params.types);
    std::vector<DroppedJointEdit> ignored;
    std::vector<DroppedJointEdit>& report = dropped ? *dropped : ignored;
    if (!edits.empty())
        sites = applySiteEdits(shape, rig.tree, std::move(sites), edits, report);
    rig.skeleton = buildSkeleton(shape, rig.tree, sites, params.types);
    if (params.joints.symmetric)
        symmetriseJointTypes(shape, axis, rig.skeleton);
    if (!edits.empty())
        applyTypeEdits(shape, rig.skeleton, edits, report);
    bindSkin(shape, params.weights, rig);
    return rig;
}

Result<RigBuild> buildRig(const geometry::Model& model, const RigParams& params,
                          std::span<const JointEdit> edits, std::span<const PieceEdit> pieceEdits,
                          std::span<const ShapeRig> previous) {
    if (const std::string problem = validateRigParams(params); !problem.empty())
        return fail(ErrorCode::InvalidParameter, problem);
    const std::vector<int> shapeOf = shapeOfEdits(model, edits);
    RigBuild build;
    build.rigs.reserve(model.shapes.size());
    reportProgress("rigging", 0, model.shapes.size());
    for (int s = 0; s < static_cast<int>(model.shapes.size()); ++s) {
        std::vector<std::pair<int, JointEdit>> mine;
        for (int e = 0; e < static_cast<int>(edits.size()); ++e)
            if (shapeOf[e] == s)
                mine.emplace_back(e, edits[e]);
        build.rigs.push_back(
            buildShapeRig(model.shapes[s], params, mine, &build.dropped,
                          size_t(s) < previous.size() ? previous[size_t(s)].heat : nullptr));
        reportProgress("rigging", size_t(s) + 1, model.shapes.size());
    }
    for (int e = 0; e < static_cast<int>(edits.size()); ++e)
        if (shapeOf[e] < 0)
            build.dropped.push_back({e, "there is no drawing for the joint edit to apply to"});
    std::ranges::sort(build.dropped, {}, &DroppedJointEdit::edit);
    const std::vector<PieceAttachment> attachments =
        attachPieces(model, build.rigs, pieceEdits, &build.droppedPieceEdits);
    for (size_t s = 0; s < build.rigs.size(); ++s)
        build.rigs[s].attachedTo = attachments[s];
    return build;
}

Result<std::vector<ShapeRig>> buildRig(const geometry::Model& model, const RigParams& params) {
    auto build = buildRig(model, params, std::span<const JointEdit>{});
    if (!build)
        return std::unexpected(build.error());
    return std::move(build->rigs);
}

}  // namespace inkrig::rig
