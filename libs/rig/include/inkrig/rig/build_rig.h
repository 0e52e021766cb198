#pragma once

#include <vector>

#include "inkrig/base/error.h"
#include "inkrig/geometry/build_model.h"
#include "inkrig/rig/build_skeleton.h"
#include "inkrig/rig/build_spine_tree.h"
#include "inkrig/rig/compute_weights.h"
#include "inkrig/rig/find_joints.h"

namespace inkrig::rig {

/// Every parameter of the rig stages, with the defaults `inkrig rig` uses.
struct RigParams {
    JointParams joints;
    JointTypeParams types;
    WeightParams weights;
};

/// Every rig stage's result for one shape.
struct ShapeRig {
    SpineTree tree;
    Skeleton skeleton;
    std::vector<Binding> bindings;
    SkinWeights weights;
};

/// The rig stages for one shape: spine tree, joints, skeleton, binding, weights.
ShapeRig buildShapeRig(const geometry::ShapeModel& shape, const RigParams& params);

/// One rig per shape of the model, in the model's order. Fails with InvalidParameter when a
/// parameter is outside its documented range.
Result<std::vector<ShapeRig>> buildRig(const geometry::Model& model, const RigParams& params);

}  // namespace inkrig::rig
