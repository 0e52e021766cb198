#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "inkrig/geometry/build_model.h"
#include "inkrig/rig/find_joints.h"

namespace inkrig::rig {

enum class JointEditKind : std::uint8_t {
    Add,      ///< a joint where the automatic rule put none
    Remove,   ///< no joint where the automatic rule put one
    SetType,  ///< a joint with another type or other limits than the automatic ones
};

/// A change the user made to the automatic skeleton. It is kept by its place on the sketch
/// plane, not by joint index, so that it applies again when the surface is rebuilt (a new
/// stroke renumbers every joint and moves every axis node a little).
struct JointEdit {
    JointEditKind kind = JointEditKind::Add;
    Vec2 at = Vec2::Zero();            ///< the joint's place (Add: where it goes)
    JointType type = JointType::Ball;  ///< SetType only
    JointLimits limits;                ///< SetType only

    static JointEdit add(const Vec2& at) { return {JointEditKind::Add, at, {}, {}}; }
    static JointEdit remove(const Vec2& at) { return {JointEditKind::Remove, at, {}, {}}; }
    static JointEdit setType(const Vec2& at, JointType type, const JointLimits& limits) {
        return {JointEditKind::SetType, at, type, limits};
    }

    bool operator==(const JointEdit& other) const;
};

/// An edit that no longer applies, and why ("no joint near (12.0, 40.5) any more").
struct DroppedJointEdit {
    int edit = -1;  ///< index into the edit list
    std::string reason;
};

/// The place on a model's pruned axes nearest to a sketch point: the shape and the node.
struct AxisPlace {
    int shape = -1;
    int node = -1;
    double distance = 0.0;  ///< from the point to the node, sketch units
};

/// The axis node nearest `at` over every shape of the model, or nothing for an empty model.
std::optional<AxisPlace> nearestAxisNode(const geometry::Model& model, const Vec2& at);

/// Which shape each edit belongs to: the one with the axis node nearest its point (-1 for an
/// empty model).
std::vector<int> shapeOfEdits(const geometry::Model& model, std::span<const JointEdit> edits);

/// Applies the Add and Remove edits to one shape's automatic joint sites, in order, and returns
/// the sites in spine-tree pre-order (what buildSkeleton() needs). `edits` holds the edits of
/// this shape with their indices in the whole list, for the dropped reports:
/// - Add goes to the axis node nearest its point when the point lies within that node's
///   radius (the part's half-width) and the node is not a leaf; a joint already within half
///   the radius becomes a manual one instead of getting a neighbour;
/// - Remove takes away the joint nearest its point when it lies within the joint node's radius
///   and is not the root.
/// An edit that cannot apply is appended to `dropped`.
std::vector<JointSite> applySiteEdits(const geometry::ShapeModel& shape, const SpineTree& tree,
                                      std::vector<JointSite> sites,
                                      std::span<const std::pair<int, JointEdit>> edits,
                                      std::vector<DroppedJointEdit>& dropped);

/// Applies the SetType edits to a built skeleton: the joint nearest each point, within its
/// node's radius, gets the edit's type and limits (which must keep the skeleton's invariant 4;
/// validJointLimits() checks). Dropped edits are appended to `dropped`.
void applyTypeEdits(const geometry::ShapeModel& shape, Skeleton& skeleton,
                    std::span<const std::pair<int, JointEdit>> edits,
                    std::vector<DroppedJointEdit>& dropped);

/// An empty string when `limits` suit a joint of `type` (Skeleton invariant 4, all finite,
/// at most ±π), or what is wrong with them.
std::string validJointLimits(JointType type, const JointLimits& limits);

/// The joint of `skeleton` nearest `at` within its node's radius, or -1.
int jointNear(const geometry::ShapeModel& shape, const Skeleton& skeleton, const Vec2& at);

}  // namespace inkrig::rig
