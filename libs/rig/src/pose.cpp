#include "inkrig/rig/pose.h"

#include <algorithm>
#include <cmath>

namespace inkrig::rig {
Eigen::Quaterniond normalizedOrIdentity(const Eigen::Quaterniond& q) {
    const double n = q.norm();
    if (!(n > 1e-12) || !std::isfinite(n))
        return Eigen::Quaterniond::Identity();
    return Eigen::Quaterniond(q.coeffs() / n);
}

bool Pose::operator==(const Pose& other) const {
    if (rotations.size() != other.rotations.size() || rootTranslation != other.rootTranslation)
        return false;
    for (size_t j = 0; j < rotations.size(); ++j)
        if (rotations[j].coeffs() != other.rotations[j].coeffs())
            return false;
    return true;
}

Pose Pose::rest(const Skeleton& skeleton) {
    Pose pose;
    pose.rotations.assign(skeleton.joints.size(), Eigen::Quaterniond::Identity());
    return pose;
}

std::vector<Eigen::Isometry3d> restTransforms(const Skeleton& skeleton) {
    std::vector<Eigen::Isometry3d> rest(skeleton.joints.size());
    for (size_t j = 0; j < skeleton.joints.size(); ++j) {
        rest[j] = Eigen::Isometry3d::Identity();
        rest[j].linear() = normalizedOrIdentity(skeleton.joints[j].orientation).toRotationMatrix();
        rest[j].translation() = skeleton.joints[j].position;
    }
    return rest;
}

std::vector<Eigen::Isometry3d> posedTransforms(const Skeleton& skeleton, const Pose& pose) {
    const std::vector<Eigen::Isometry3d> rest = restTransforms(skeleton);
    std::vector<Eigen::Isometry3d> posed(rest.size());
    for (size_t j = 0; j < rest.size(); ++j) {
        const int parent = skeleton.joints[j].parent;
        const Eigen::Quaterniond r = j < pose.rotations.size()
                                         ? normalizedOrIdentity(pose.rotations[j])
                                         : Eigen::Quaterniond::Identity();
        Eigen::Isometry3d rotation = Eigen::Isometry3d::Identity();
        rotation.linear() = r.toRotationMatrix();
        if (parent < 0) {
            posed[j] = rest[j] * rotation;
            if (pose.rootTranslation.allFinite())
                posed[j].pretranslate(pose.rootTranslation);
        } else {
            posed[j] = posed[parent] * (rest[parent].inverse() * rest[j]) * rotation;
        }
    }
    return posed;
}

std::vector<Eigen::Matrix<float, 3, 4>> skinningMatrices(const Skeleton& skeleton,
                                                         const Pose& pose) {
    const std::vector<Eigen::Isometry3d> rest = restTransforms(skeleton);
    const std::vector<Eigen::Isometry3d> posed = posedTransforms(skeleton, pose);
    std::vector<Eigen::Matrix<float, 3, 4>> matrices(rest.size());
    for (size_t j = 0; j < rest.size(); ++j)
        matrices[j] = (posed[j] * rest[j].inverse()).matrix().topRows<3>().cast<float>();
    return matrices;
}

Eigen::Quaterniond clampJointToLimits(const Joint& joint, const Eigen::Quaterniond& rotation) {
    const Eigen::Quaterniond q = normalizedOrIdentity(rotation);
    if (joint.parent < 0)
        return q;  // the root moves freely
    if (joint.type == JointType::Hinge) {
        // The turn about z: the swing–twist decomposition's twist about the hinge axis.
        double angle = 2.0 * std::atan2(q.z(), q.w());
        if (angle > M_PI)
            angle -= 2 * M_PI;
        if (angle < -M_PI)
            angle += 2 * M_PI;
        angle = std::clamp(angle, joint.limits.minAngle, joint.limits.maxAngle);
        return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Vec3::UnitZ()));
    }
    // Ball: twist about x (the bone) and the swing that carries x to its new direction.
    Eigen::Quaterniond twist(q.w(), q.x(), 0.0, 0.0);
    twist = twist.norm() > 1e-12 ? twist.normalized() : Eigen::Quaterniond::Identity();
    Eigen::Quaterniond swing = q * twist.conjugate();
    double twistAngle = 2.0 * std::atan2(twist.x(), twist.w());
    if (twistAngle > M_PI)
        twistAngle -= 2 * M_PI;
    if (twistAngle < -M_PI)
        twistAngle += 2 * M_PI;
    twistAngle = std::clamp(twistAngle, -joint.limits.twist, joint.limits.twist);
    Eigen::AngleAxisd swingAxisAngle(swing);
    double swingAngle = swingAxisAngle.angle();
    if (swingAngle > M_PI)
        swingAngle -= 2 * M_PI;
    swingAngle = std::clamp(swingAngle, -joint.limits.swing, joint.limits.swing);
    return Eigen::Quaterniond(Eigen::AngleAxisd(swingAngle, swingAxisAngle.axis())) *
           Eigen::Quaterniond(Eigen::AngleAxisd(twistAngle, Vec3::UnitX()));
}

Pose clampToLimits(const Skeleton& skeleton, const Pose& pose) {
    Pose clamped = pose;
    clamped.rotations.resize(skeleton.joints.size(), Eigen::Quaterniond::Identity());
    for (size_t j = 0; j < skeleton.joints.size(); ++j)
        clamped.rotations[j] = clampJointToLimits(skeleton.joints[j], clamped.rotations[j]);
    return clamped;
}

}  // namespace inkrig::rig
