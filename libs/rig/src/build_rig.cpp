#include "inkrig/rig/build_rig.h"

#include <cmath>

namespace inkrig::rig {
namespace {

Result<void> validateParams(const RigParams& params) {
    auto bad = [](const std::string& what) { return fail(ErrorCode::InvalidParameter, what); };
    const JointParams& j = params.joints;
    if (!(j.sensitivity > 0.0 && j.sensitivity <= 10.0))
        return bad("joint sensitivity must be in (0, 10], got " + std::to_string(j.sensitivity));
    if (!(j.minPartSize >= -1.0 && j.minPartSize <= 10.0))
        return bad("minimum part size must be in [-1, 10], got " + std::to_string(j.minPartSize));
    if (!(j.chainAspect >= 1.0 && j.chainSpacing > 0.0 && std::isfinite(j.chainAspect) &&
          std::isfinite(j.chainSpacing)))
        return bad("chain aspect must be ≥ 1 and chain spacing > 0");
    if (!(params.weights.blend > 0.0 && params.weights.blend <= 4.0))
        return bad("weight blend must be in (0, 4], got " + std::to_string(params.weights.blend));
    return {};
}

}  // namespace

ShapeRig buildShapeRig(const geometry::ShapeModel& shape, const RigParams& params) {
    ShapeRig rig;
    rig.tree = buildSpineTree(shape);
    rig.skeleton =
        buildSkeleton(shape, rig.tree, findJoints(shape, rig.tree, params.joints), params.types);
    rig.bindings = bindToSpine(shape, rig.tree, rig.skeleton);
    rig.weights = computeWeights(shape, rig.tree, rig.skeleton, rig.bindings, params.weights);
    return rig;
}

Result<std::vector<ShapeRig>> buildRig(const geometry::Model& model, const RigParams& params) {
    if (auto valid = validateParams(params); !valid)
        return std::unexpected(valid.error());
    std::vector<ShapeRig> rigs;
    rigs.reserve(model.shapes.size());
    for (const auto& shape : model.shapes)
        rigs.push_back(buildShapeRig(shape, params));
    return rigs;
}

}  // namespace inkrig::rig
