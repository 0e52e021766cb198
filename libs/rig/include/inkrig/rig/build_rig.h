#pragma once

#include <vector>

#include "inkrig/base/error.h"
#include "inkrig/geometry/build_model.h"
#include "inkrig/rig/attach_pieces.h"
#include "inkrig/rig/build_skeleton.h"
#include "inkrig/rig/build_spine_tree.h"
#include "inkrig/rig/compute_weights.h"
#include "inkrig/rig/find_joints.h"
#include "inkrig/rig/joint_edits.h"

namespace inkrig::rig {

/// Every parameter of the rig stages, with the defaults `inkrig rig` uses.
struct RigParams {
    JointParams joints;
    JointTypeParams types;
    WeightParams weights;

    bool operator==(const RigParams&) const = default;
};

/// Every rig stage's result for one shape.
struct ShapeRig {
    SpineTree tree;
    Skeleton skeleton;
    std::vector<Binding> bindings;
    SkinWeights weights;
    /// A separately drawn piece hangs from a joint of a larger shape (attachPieces()); the
    /// first shape, the body, is free.
    PieceAttachment attachedTo;
    /// Bone heat's factorised system, kept for the next binding of the same surface.
    std::shared_ptr<const HeatSystem> heat;
};

/// The rig stages for one shape: spine tree, joints, skeleton, binding, weights. `edits` are
/// the user's joint edits that belong to this shape, with their indices in the whole edit list
/// (see applySiteEdits()); those that no longer apply are appended to `dropped`.
/// `heat`: a previous rig's HeatSystem to use again where it fits.
ShapeRig buildShapeRig(const geometry::ShapeModel& shape, const RigParams& params,
                       std::span<const std::pair<int, JointEdit>> edits = {},
                       std::vector<DroppedJointEdit>* dropped = nullptr,
                       std::shared_ptr<const HeatSystem> heat = nullptr);

/// The skin stage alone, for a rig whose skeleton stays: new bindings and weights.
void bindSkin(const geometry::ShapeModel& shape, const WeightParams& params, ShapeRig& rig);

/// Every shape's rig with the user's joint edits, and the edits that no longer apply.
struct RigBuild {
    std::vector<ShapeRig> rigs;
    std::vector<DroppedJointEdit> dropped;            ///< in edit order
    std::vector<DroppedJointEdit> droppedPieceEdits;  ///< piece edits that no longer apply
};

/// One rig per shape of the model, in the model's order, pieces attached by default
/// (attachPieces()). Fails with InvalidParameter when a parameter is outside its documented
/// range.
Result<std::vector<ShapeRig>> buildRig(const geometry::Model& model, const RigParams& params);

/// buildRig() with the user's joint edits (each goes to the shape nearest its point,
/// shapeOfEdits(), and is applied there) and piece edits (attachPieces()). `previous`: the
/// rigs of an earlier build, whose bone-heat systems are used again where they fit (a joint
/// edit on an unchanged surface).
Result<RigBuild> buildRig(const geometry::Model& model, const RigParams& params,
                          std::span<const JointEdit> edits,
                          std::span<const PieceEdit> pieceEdits = {},
                          std::span<const ShapeRig> previous = {});

/// An empty string when every parameter is within its documented range, or what is not.
std::string validateRigParams(const RigParams& params);

}  // namespace inkrig::rig
