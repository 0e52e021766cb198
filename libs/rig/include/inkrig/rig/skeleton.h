#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "inkrig/geometry/types.h"

namespace inkrig::rig {

using geometry::Vec2;
using geometry::Vec3;

/// Why a joint is where it is.
enum class JointOrigin : std::uint8_t {
    Root,        ///< the centroid of the largest junction triangle
    Limb,        ///< the paper's rule: a branch to a leaf, or disjoint circumcircles
    Connection,  ///< where a separately drawn outline joins its parent outline
    Chain,       ///< along a long unbranched part, or at a strong bend in it
    Manual,      ///< added by the user
};

/// Degrees of freedom of a joint.
enum class JointType : std::uint8_t {
    Hinge,  ///< one axis: the sketch-plane normal
    Ball,   ///< three axes
};

/// Default rotation limits, radians. A hinge turns about its axis within [minAngle, maxAngle];
/// a ball swings its bone up to `swing` away from the rest direction and twists about it
/// within ±twist.
struct JointLimits {
    double minAngle = 0.0;
    double maxAngle = 0.0;
    double swing = 0.0;
    double twist = 0.0;
};

/// A joint of the skeleton, in model space (the sketch plane is z = 0).
struct Joint {
    std::string name;  ///< "root", "limb_2_joint_1", …; unique in the skeleton
    int parent = -1;   ///< index of the parent joint; -1 for the root
    int node = -1;     ///< PrunedAxis node the joint sits on
    JointOrigin origin = JointOrigin::Root;
    JointType type = JointType::Ball;
    JointLimits limits;
    /// The type and limits are the user's (a SetType joint edit), not guessed from the drawing:
    /// retargeting keeps them even when it follows the performer's range.
    bool limitsSetByUser = false;
    Vec3 position = Vec3::Zero();  ///< rest position
    /// Rest orientation: x along the joint's bone, z the sketch-plane normal, y = z × x.
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// A point of a curved bone with its frame: tangent, sketch-plane normal, and normal × tangent.
struct BoneFrame {
    Vec3 position;
    Vec3 tangent;
    Vec3 normal;
    Vec3 binormal;
    double arcLength = 0.0;  ///< from the bone's start, sketch units
    /// The part's half-width there: the axis node's distance to the contour, sketch units.
    double radius = 0.0;
    /// The part's half-depth there: the surface's height above the sketch plane over the
    /// point (the inflation makes it close to `radius` on round limbs), sketch units.
    double thickness = 0.0;
};

/// A section of the spine tree between a joint and the next joint or a leaf: the paper's
/// curved bone. It moves with its start joint.
struct Bone {
    int joint = -1;                 ///< the joint it starts at and moves with
    int endJoint = -1;              ///< the joint it ends at, or -1 at a leaf
    std::vector<int> nodes;         ///< PrunedAxis nodes from start to end
    std::vector<BoneFrame> frames;  ///< one per node
    double length = 0.0;
};

/// The body (the part the root's bones carry) as a field over the sketch plane at rest, for
/// keeping limbs out of it: on a grid of square cells, its height above the plane (0 outside)
/// and the signed distance to its outline (negative inside), sketch units.
struct BodyField {
    Vec2 origin = Vec2::Zero();  ///< the first cell's centre
    double cell = 0.0;           ///< the cells' size; 0: no field
    int columns = 0, rows = 0;
    std::vector<float> height;    ///< columns × rows, row by row from origin
    std::vector<float> distance;  ///< columns × rows

    bool empty() const { return !(cell > 0.0) || height.empty(); }
    /// Bilinear samples at a point of the plane; outside the grid, no height and the distance
    /// from the grid's edge on.
    double heightAt(const Vec2& point) const;
    double distanceAt(const Vec2& point) const;
};

/// The skeleton of one shape.
///
/// Invariants (validate() checks them):
/// 1. joints is in depth-first order: every parent index is smaller than its child's; joint 0
///    is the root and the only joint without a parent.
/// 2. Joint names are unique and not empty.
/// 3. Every bone names a valid start joint; endJoint is a child of it or -1; its frames have
///    one entry per node, with unit, orthogonal tangent, normal and binormal.
/// 4. Hinge limits satisfy minAngle ≤ 0 ≤ maxAngle; ball limits are ≥ 0.
/// 5. Bone frames' radius and thickness are finite and ≥ 0.
struct Skeleton {
    std::vector<Joint> joints;
    std::vector<Bone> bones;
    /// The body at rest (bindSkin() measures it from the vertices bound to the root's bones).
    BodyField body;

    /// The first broken invariant, or an empty string.
    std::string validate() const;
};

/// The limbs of a skeleton, in joint order: from each child of the root along first children
/// (the joint names' rule: limb_k_joint_j are limb k's joints).
std::vector<std::vector<int>> limbChains(const Skeleton& skeleton);

/// Per joint, the index into `limbs` (limbChains()) of the limb it belongs to: its chain's, or
/// for a joint branching off a limb (a finger off a hand), that limb's; -1 for the root.
std::vector<int> limbOfJoints(const Skeleton& skeleton, const std::vector<std::vector<int>>& limbs);

/// Per joint, the part's half-width at it: the largest BoneFrame::radius of its bones' first
/// frames (0 for a joint without bones).
std::vector<double> jointRadii(const Skeleton& skeleton);

/// #J points, model space, at rest: where each joint's longest bone ends (the bone its x axis
/// follows: the next joint along a limb, or the tip of a part). A joint without bones gives its
/// own position.
std::vector<Vec3> restBoneEnds(const Skeleton& skeleton);

}  // namespace inkrig::rig
