#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "inkrig/geometry/build_model.h"
#include "inkrig/rig/joint_edits.h"
#include "inkrig/rig/pose.h"
#include "inkrig/rig/skeleton.h"

namespace inkrig::rig {

struct ShapeRig;

/// Where a separately drawn piece (a shape of the model that is not the first, the body) hangs:
/// a joint of a larger shape it moves with rigidly, or nowhere.
struct PieceAttachment {
    int shape = -1;  ///< the shape it hangs from (always one drawn larger: before it), -1: free
    int joint = -1;  ///< that shape's joint
    bool attached() const { return shape >= 0 && joint >= 0; }
    bool operator==(const PieceAttachment&) const = default;
};

/// A user's choice for a piece, kept by places on the sketch plane so that it applies again when
/// the model is rebuilt (a new stroke renumbers shapes and joints): the piece whose outline holds
/// `piece` (or is nearest it) is attached to the joint at `to` (the nearest) of the larger shape
/// there, or set free.
struct PieceEdit {
    Vec2 piece = Vec2::Zero();
    bool free = false;
    Vec2 to = Vec2::Zero();  ///< unless free
    bool operator==(const PieceEdit&) const = default;
};

/// The shape whose outer outline holds `point`, else the one whose outline comes nearest it; -1
/// for an empty model.
int shapeAt(const geometry::Model& model, const Vec2& point);

/// Each shape's attachment: the first shape (the largest, the body) and rigid nothing-shapes are
/// free; every other piece hangs from the nearest bone of a larger shape (the closest approach
/// between the piece's outline and the bones' points: a head drawn as a circle above the neck
/// hangs from the neck, an eye from the head), by that bone's joint. Edits then apply in order;
/// an edit whose piece is the first shape, or whose target is not a larger shape, is reported in
/// `dropped` (its index and why) and skipped.
std::vector<PieceAttachment> attachPieces(const geometry::Model& model,
                                          std::span<const ShapeRig> rigs,
                                          std::span<const PieceEdit> edits = {},
                                          std::vector<DroppedJointEdit>* dropped = nullptr);

/// Per shape, the rigid model-space motion it follows from what it hangs from: the identity for
/// a free shape; for an attached piece, its joint's posed · rest⁻¹ on top of that joint's own
/// shape's motion. Apply it to the piece's posed joints and skinning matrices. `poses`: one per
/// rig.
std::vector<Eigen::Isometry3d> pieceMotions(std::span<const ShapeRig> rigs,
                                            std::span<const Pose> poses);

}  // namespace inkrig::rig
