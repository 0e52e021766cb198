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

// A turn about z as the unit complex number cos(θ/2) + i sin(θ/2): the quaternion's w and z.
struct Half {
    double w = 1.0, z = 0.0;
};

Half times(Half a, Half b) {
    return {a.w * b.w - a.z * b.z, a.w * b.z + a.z * b.w};
}

// jointRotation() for a unit vector (vx, vy) in the joint's xy plane: a turn about z, as a Half.
Half planarRotation(const detail::JointPlan& joint, double vx, double vy, bool& clamped) {
    clamped = false;
    double w = 1.0 + vx, z = vy;
    if (w < 1e-12) {  // straight back: a half turn, past any limit below π
        if (joint.hinge) {
            clamped = true;
            const Quaterniond& limit = std::abs(joint.limits.maxAngle) >=
                                               std::abs(joint.limits.minAngle)
                                           ? joint.maxTurn
                                           : joint.minTurn;
            return {limit.w(), limit.z()};
        }
        if (joint.cosSwing > -1.0) {
            clamped = true;
            return {joint.cosHalfSwing, joint.sinHalfSwing};
        }
        return {0.0, 1.0};
    }
    const double inverse = 1.0 / std::sqrt(w * w + z * z);
    w *= inverse;
    z *= inverse;
    if (joint.hinge) {
        if (z * joint.maxTurn.w() > w * joint.maxTurn.z()) {
            clamped = true;
            return {joint.maxTurn.w(), joint.maxTurn.z()};
        }
        if (z * joint.minTurn.w() < w * joint.minTurn.z()) {
            clamped = true;
            return {joint.minTurn.w(), joint.minTurn.z()};
        }
    } else if (vx < joint.cosSwing) {
        clamped = true;
        return {joint.cosHalfSwing, z >= 0.0 ? joint.sinHalfSwing : -joint.sinHalfSwing};
    }
    return {w, z};
}

// One frame of a planar plan (RetargetPlan::planar): the same steps as the general loop in
// retargetMotion(), with every rotation a turn about z.
void retargetPlanarFrame(const detail::RetargetPlan& plan, const rig::Skeleton& skeleton,
                         const std::vector<Quaterniond>& motionRotations,
                         const std::vector<Vector3d>& positions, const RetargetParams& params,
                         double time, std::vector<Half>& posed,
                         std::vector<std::vector<RotationKey>>& keys, RetargetTally& tally) {
    const double blendStart = 0.5 * params.flatThreshold, blendWidth = 0.5 * params.flatThreshold;
    const double fullWeight2 = params.flatThreshold * params.flatThreshold;
    for (size_t j = 0; j < posed.size(); ++j) {
        const detail::JointPlan& p = plan.joints[j];
        const int parent = skeleton.joints[j].parent;
        Half rotation;
        if (parent < 0) {
            if (plan.rootMotionJoint >= 0) {
                const Quaterniond turn = detail::rootTurn(
                    plan, motionRotations[size_t(plan.rootMotionJoint)], p.restWorld);
                rotation = {turn.w(), turn.z()};
            }
            posed[j] = times({p.restWorld.w(), p.restWorld.z()}, rotation);
        } else {
            const Half frame = times(posed[size_t(parent)], {p.restLocal.w(), p.restLocal.z()});
            if (p.start >= 0) {
                // The segment in the sketch frame; its flattened part decides the weight, with
                // no square root unless the bone points at the viewer.
                Vector3d d = plan.chains.toSketch *
                             (positions[size_t(p.end)] - positions[size_t(p.start)]);
                if (p.mirrored)
                    d.x() = -d.x();
                const double full2 = d.squaredNorm(), length2 = d.x() * d.x() + d.y() * d.y();
                double weight = 1.0;
                if (!(length2 >= fullWeight2 * full2))
                    weight = full2 > 0.0 ? std::clamp((std::sqrt(length2 / full2) - blendStart) /
                                                          blendWidth,
                                                      0.0, 1.0)
                                         : 0.0;
                if (weight > 0.0) {
                    const double inverse = 1.0 / std::sqrt(length2);
                    const double tx = (p.alignCos * d.x() - p.alignSin * d.y()) * inverse;
                    const double ty = (p.alignSin * d.x() + p.alignCos * d.y()) * inverse;
                    // Full-angle cosine and sine of the frame, to carry the target into it.
                    const double fc = frame.w * frame.w - frame.z * frame.z;
                    const double fs = 2.0 * frame.w * frame.z;
                    bool clamped = false;
                    rotation = planarRotation(p, fc * tx + fs * ty, -fs * tx + fc * ty, clamped);
                    tally.clampedSamples += clamped;
                    if (weight < 1.0) {
                        const Quaterniond q = Quaterniond::Identity().slerp(
                            weight, Quaterniond(rotation.w, 0.0, 0.0, rotation.z));
                        rotation = {q.w(), q.z()};
                    }
                }
                tally.heldSamples += weight < 1.0;
            }
            posed[j] = times(frame, rotation);
        }
        Quaterniond key(rotation.w, 0.0, 0.0, rotation.z);
        if (!key.coeffs().allFinite())
            key = Quaterniond::Identity();
        keys[j].push_back({time, key, Interpolation::Linear});
    }
}

}  // namespace

static Result<RetargetResult> retargetMotionOfStandingClip(const MotionClip& clip, const rig::Skeleton& skeleton,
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
    std::vector<Half> planar(joints);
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
        if (plan.planar) {
            retargetPlanarFrame(plan, skeleton, motionRotations, positions, params, time, planar,
                                keys, tally);
            continue;
        }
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

Result<RetargetResult> retargetMotion(const MotionClip& clip, const rig::Skeleton& skeleton,
                                      const MotionMapping& mapping,
                                      const RetargetParams& params) {
    const std::optional<MotionClip> prepared = prepareMotionForRetarget(clip, params);
    return retargetMotionOfStandingClip(prepared ? *prepared : clip, skeleton, mapping, params);
}

}  // namespace inkrig::anim
