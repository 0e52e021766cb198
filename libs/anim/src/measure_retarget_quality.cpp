#include "inkrig/anim/measure_retarget_quality.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "inkrig/rig/pose.h"
#include "retarget_plan.h"

namespace inkrig::anim {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

double planarAngleDegrees(Vector3d a, Vector3d b) {
    a.z() = 0.0;
    b.z() = 0.0;
    if (a.norm() < 1e-12 || b.norm() < 1e-12)
        return 0.0;
    return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

}  // namespace

Result<RetargetQuality> measureRetargetQuality(const MotionClip& original,
                                               const rig::Skeleton& skeleton,
                                               const MotionMapping& mapping, const Clip& result,
                                               const RetargetParams& params) {
    const detail::PreparedMotion prepared = detail::prepareMotion(original, params);
    const MotionClip& clip = prepared.standing ? *prepared.standing : original;
    Result<detail::RetargetPlan> planned =
        detail::planPreparedRetarget(original, prepared, skeleton, mapping, params);
    if (!planned)
        return std::unexpected(planned.error());
    const detail::RetargetPlan& plan = *planned;
    if (std::string problem = result.validate(skeleton.joints.size()); !problem.empty())
        return fail(ErrorCode::InvalidParameter, "retargeted clip: " + problem);

    // Each leg tip's point in its joint's rest frame: the end of the joint's longest bone.
    const std::vector<Eigen::Isometry3d> rest = rig::restTransforms(skeleton);
    std::vector<Vector3d> tipLocal;
    for (int joint : plan.legLimbTips) {
        Vector3d tip = skeleton.joints[size_t(joint)].position;
        double longest = -1.0;
        for (const rig::Bone& bone : skeleton.bones)
            if (bone.joint == joint && bone.length > longest && !bone.frames.empty()) {
                longest = bone.length;
                tip = bone.frames.back().position;
            }
        tipLocal.push_back(rest[size_t(joint)].inverse() * tip);
    }

    const size_t frames = clip.frameCount();
    const std::vector<bool> hinge = hingeJoints(skeleton);
    const double fps = clip.framesPerSecond;
    const Vector3d up = plan.chains.up;
    std::vector<Quaterniond> scratch;
    std::vector<Vector3d> positions;
    std::vector<std::vector<Vector3d>> mocapFeet(frames), characterFeet(frames);
    std::vector<double> lowestFoot(plan.legContactJoints.size(), 1e300);
    rig::Pose pose;
    RetargetQuality quality;
    double errorSum = 0.0, rawSum = 0.0;
    size_t samples = 0;
    for (size_t f = 0; f < frames; ++f) {
        detail::motionPositions(plan, clip, f, scratch, positions);
        samplePose(result, hinge, double(f) / fps, pose);
        const std::vector<Eigen::Isometry3d> posed = rig::posedTransforms(skeleton, pose);
        for (size_t j = 0; j < skeleton.joints.size(); ++j) {
            const detail::JointPlan& p = plan.joints[j];
            if (p.start < 0)
                continue;
            const Vector3d d = detail::segmentDirection(plan, p, positions, nullptr);
            const Vector3d bone = posed[j].linear() * Vector3d::UnitX();
            const double error = planarAngleDegrees(bone, p.align * d);
            errorSum += error;
            rawSum += planarAngleDegrees(bone, d);
            quality.maxDirectionErrorDegrees = std::max(quality.maxDirectionErrorDegrees, error);
            ++samples;
        }
        for (size_t k = 0; k < plan.legLimbTips.size(); ++k) {
            characterFeet[f].push_back(posed[size_t(plan.legLimbTips[k])] * tipLocal[k]);
            const Vector3d foot = positions[size_t(plan.legContactJoints[k])];
            mocapFeet[f].push_back(foot);
            lowestFoot[k] = std::min(lowestFoot[k], foot.dot(up));
        }
    }
    if (samples > 0) {
        quality.meanDirectionErrorDegrees = errorSum / double(samples);
        quality.meanRawAngleDegrees = rawSum / double(samples);
    }

    const double legLength = plan.chains.legLength;
    double slideSum = 0.0;
    for (size_t f = 0; f + 1 < frames; ++f)
        for (size_t k = 0; k < plan.legLimbTips.size(); ++k) {
            const Vector3d a = mocapFeet[f][k], b = mocapFeet[f + 1][k];
            Vector3d step = b - a;
            step -= step.dot(up) * up;
            const bool low = std::max(a.dot(up), b.dot(up)) - lowestFoot[k] < 0.1 * legLength;
            if (!low || step.norm() * fps >= 0.5 * legLength)
                continue;
            Vector3d slide = characterFeet[f + 1][k] - characterFeet[f][k];
            slide.y() = 0.0;  // the sketch's up
            slideSum += slide.norm() * fps;
            ++quality.contactSamples;
        }
    if (quality.contactSamples > 0) {
        quality.footSlideSpeed = slideSum / double(quality.contactSamples);
        if (plan.characterLegLength > 0.0)
            quality.footSlideLegsPerSecond = quality.footSlideSpeed / plan.characterLegLength;
    }
    return quality;
}

}  // namespace inkrig::anim
