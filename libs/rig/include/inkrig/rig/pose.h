#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "inkrig/rig/skeleton.h"

namespace inkrig::rig {

/// A pose: each joint's rotation relative to its rest orientation, in the joint's own rest
/// frame (a hinge turns about its local z, the sketch normal), and a translation of the root
/// in model space.
struct Pose {
    std::vector<Eigen::Quaterniond> rotations;  ///< one per joint
    Vec3 rootTranslation = Vec3::Zero();

    /// The rest pose of a skeleton: every rotation the identity.
    static Pose rest(const Skeleton& skeleton);
    /// The same pose to the bit (each rotation's four coefficients).
    bool operator==(const Pose& other) const;
};

/// q normalised; a zero or non-finite quaternion becomes the identity. posedTransforms()
/// applies this to every rotation, and exporters must do the same to match it.
Eigen::Quaterniond normalizedOrIdentity(const Eigen::Quaterniond& q);

/// #J rest transforms, model space: joint position and orientation.
std::vector<Eigen::Isometry3d> restTransforms(const Skeleton& skeleton);

/// #J posed transforms, model space: parent ∘ rest local ∘ rotation, from the root down.
/// A pose with the wrong number of rotations is treated as the rest pose for the missing
/// joints. Zero or non-finite quaternions count as the identity, so nothing turns into NaN.
std::vector<Eigen::Isometry3d> posedTransforms(const Skeleton& skeleton, const Pose& pose);

/// The paper's Mᵢ Lᵢ⁻¹ for every joint: posed ∘ rest⁻¹, as 3×4 float matrices for skinning.
std::vector<Eigen::Matrix<float, 3, 4>> skinningMatrices(const Skeleton& skeleton,
                                                         const Pose& pose);

/// The pose with every rotation inside its joint's limits: a hinge keeps only its turn about
/// the local z axis, clamped to [minAngle, maxAngle]; a ball's swing is clamped to the cone
/// and its twist about the local x axis to ±twist.
Pose clampToLimits(const Skeleton& skeleton, const Pose& pose);

/// One joint's rotation inside its limits, by clampToLimits()' rule (the root's unchanged).
Eigen::Quaterniond clampJointToLimits(const Joint& joint, const Eigen::Quaterniond& rotation);

}  // namespace inkrig::rig
