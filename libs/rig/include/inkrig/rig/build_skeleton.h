#pragma once

#include <numbers>
#include <vector>

#include "inkrig/rig/find_joints.h"

namespace inkrig::rig {

/// How joint types and limits are chosen.
struct JointTypeParams {
    /// A joint with a single bone at least this × its mean width long (a finger, a leg, an
    /// antenna) is a hinge about the sketch-plane normal; others are ball joints.
    double hingeAspect = 2.0;
    double hingeLimit = 100.0 * std::numbers::pi / 180.0;  ///< hinge range ±, radians
    double chainLimit = 45.0 * std::numbers::pi / 180.0;   ///< chain hinge range ±, radians
    double ballSwing = 75.0 * std::numbers::pi / 180.0;    ///< ball swing cone, radians
    double ballTwist = 45.0 * std::numbers::pi / 180.0;    ///< ball twist ±, radians

    bool operator==(const JointTypeParams&) const = default;
};

/// Turns joint sites into a skeleton: the joint hierarchy in depth-first order with readable
/// names, a type and limits for each joint, and the curved bones between joints (and from a
/// joint to each leaf below it) with a frame at every node. Cannot fail.
Skeleton buildSkeleton(const geometry::ShapeModel& shape, const SpineTree& tree,
                       const std::vector<JointSite>& sites, const JointTypeParams& params = {});

}  // namespace inkrig::rig
