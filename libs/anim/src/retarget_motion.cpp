#include "inkrig/anim/retarget_motion.h"

#include <algorithm>
#include <cmath>

#include "inkrig/rig/pose.h"
#include "retarget_plan.h"

namespace inkrig::anim {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// The rotation that turns x onto the unit vector v, within the joint's limits, by
// rig::clampToLimits' rule: a hinge keeps its turn about z, clamped; a ball swings (no twist),
// its swing angle clamped to the cone. Half-angle quaternions throughout: no trigonometry.
Quaterniond jointRotation(const detail::JointPlan& joint, const Vector3d& v, bool& clamped) {
    clamped = false;
    if (joint.hinge) {
        // The turn about z that takes x to (v.x, v.y): (1 + cos, sin) normalised is its half
        // angle; within (−π, π], its angle grows with z / w.
        const double c = v.x(), s = v.y();
        const double n = std::sqrt(c * c + s * s);
        if (n < 1e-12)
            return Quaterniond::Identity();
        double w = 1.0 + c / n, z = s / n;
        if (w < 1e-12) {  // straight back: a half turn, past either limit
            clamped = true;
            return std::abs(joint.limits.maxAngle) >= std::abs(joint.limits.minAngle)
                       ? joint.maxTurn
                       : joint.minTurn;
        }
        const double norm = std::sqrt(w * w + z * z);
        w /= norm;
        z /= norm;
        if (z * joint.maxTurn.w() > w * joint.maxTurn.z()) {
            clamped = true;
            return joint.maxTurn;
        }
        if (z * joint.minTurn.w() < w * joint.minTurn.z()) {
            clamped = true;
            return joint.minTurn;
        }
        return Quaterniond(w, 0.0, 0.0, z);
    }
    // Swing about x × v = (0, −v.z, v.y).
    const double s = std::sqrt(v.y() * v.y() + v.z() * v.z());
    if (v.x() < joint.cosSwing) {
        clamped = true;
        if (s < 1e-12)  // straight back: swing about z
            return Quaterniond(joint.cosHalfSwing, 0.0, 0.0, joint.sinHalfSwing);
        const double k = joint.sinHalfSwing / s;
        return Quaterniond(joint.cosHalfSwing, 0.0, -v.z() * k, v.y() * k);
    }
    const Quaterniond q(1.0 + v.x(), 0.0, -v.z(), v.y());
    return q.coeffs().squaredNorm() > 1e-24 ? q.normalized() : Quaterniond::Identity();
}

}  // namespace

Result<RetargetResult> retargetMotion(const MotionClip& clip, const rig::Skeleton& skeleton,
                                      const MotionMapping& mapping,
                                      const RetargetParams& params) {
    Result<detail::RetargetPlan> planned = detail::planRetarget(clip, skeleton, mapping, params);
    if (!planned)
        return std::unexpected(planned.error());
    const detail::RetargetPlan& plan = *planned;
    const size_t frames = clip.frameCount();
    const size_t joints = skeleton.joints.size();

    RetargetResult result;
    RetargetTally& tally = result.tally;
    tally.frames = frames;
    tally.mappedJoints = plan.mapped;
    tally.unmappedJoints = joints - plan.mapped;
    tally.skippedEntries = plan.skipped;
    tally.notes = plan.notes;
    tally.rootScale = plan.rootScale;

    const double fps = clip.framesPerSecond;
    result.clip = Clip::forJoints(joints, fps, double(frames - 1) / fps);
    std::vector<std::vector<RotationKey>> keys(joints);
    for (auto& track : keys)
        track.reserve(frames);
    std::vector<Vector3d> rootPositions(frames);
    double ground = 1e300;

    std::vector<Quaterniond> motionRotations, posed(joints);
    std::vector<Vector3d> positions;
    const double blendStart = 0.5 * params.flatThreshold, blendWidth = 0.5 * params.flatThreshold;
    const Vector3d up = plan.chains.up;
    for (size_t f = 0; f < frames; ++f) {
        detail::motionPositions(plan, clip, f, motionRotations, positions);
        for (const Vector3d& p : positions)
            ground = std::min(ground, p.dot(up));
        rootPositions[f] = plan.rootMotionJoint >= 0 ? positions[size_t(plan.rootMotionJoint)]
                                                     : Vector3d::Zero();
        const double time = double(f) / fps;
        for (size_t j = 0; j < joints; ++j) {
            const detail::JointPlan& p = plan.joints[j];
            const int parent = skeleton.joints[j].parent;
            Quaterniond rotation = Quaterniond::Identity();
            if (parent < 0) {
                if (plan.rootMotionJoint >= 0)
                    rotation = detail::rootTurn(
                        plan, motionRotations[size_t(plan.rootMotionJoint)], p.restWorld);
                posed[j] = p.restWorld * rotation;
            } else {
                const Quaterniond frame = posed[size_t(parent)] * p.restLocal;
                if (p.start >= 0) {
                    double full = 0.0;
                    const Vector3d d = detail::segmentDirection(plan, p, positions, &full);
                    const double length = d.norm();
                    const double weight =
                        full > 0.0 ? std::clamp((length / full - blendStart) / blendWidth, 0.0, 1.0)
                                   : 0.0;
                    if (weight > 0.0) {
                        const Vector3d local = frame.conjugate() * (p.align * (d / length));
                        bool clamped = false;
                        rotation = jointRotation(p, local, clamped);
                        tally.clampedSamples += clamped;
                        if (weight < 1.0)
                            rotation = Quaterniond::Identity().slerp(weight, rotation);
                    }
                    tally.heldSamples += weight < 1.0;
                }
                posed[j] = frame * rotation;
            }
            if (!rotation.coeffs().allFinite())
                rotation = Quaterniond::Identity();
            keys[j].push_back({time, rotation, Interpolation::Linear});
        }
    }
    for (size_t j = 0; j < joints; ++j)
        result.clip.rotations[j].assign(std::move(keys[j]));

    // The root: horizontally from frame 0, vertically from the rest height above the ground.
    std::vector<TranslationKey> translations;
    translations.reserve(frames);
    const Vector3d origin = rootPositions.front();
    for (size_t f = 0; f < frames; ++f) {
        Vector3d move = Vector3d::Zero();
        if (plan.rootMotionJoint >= 0) {
            Vector3d delta = rootPositions[f] - origin;
            delta -= delta.dot(up) * up;
            delta += (rootPositions[f].dot(up) - ground - plan.restRootHeight) * up;
            move = plan.rootScale * (plan.chains.toSketch * delta);
            if (plan.flatten)
                move.z() = 0.0;
            if (!move.allFinite())
                move = Vector3d::Zero();
        }
        translations.push_back({double(f) / fps, move, Interpolation::Linear});
    }
    result.clip.rootTranslation.assign(std::move(translations));
    return result;
}

}  // namespace inkrig::anim
