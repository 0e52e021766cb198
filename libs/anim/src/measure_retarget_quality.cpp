#include "inkrig/anim/measure_retarget_quality.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "chain_wave.h"
#include "inkrig/anim/find_body_plan.h"
#include "inkrig/rig/pose.h"
#include "retarget_plan.h"

namespace inkrig::anim {
namespace {

using detail::JointPlan;
using Eigen::Quaterniond;
using Eigen::Vector3d;

double planarAngleDegrees(Vector3d a, Vector3d b) {
    a.z() = 0.0;
    b.z() = 0.0;
    if (a.norm() < 1e-12 || b.norm() < 1e-12)
        return 0.0;
    return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

// The chain a mocap joint belongs to, or nullptr.
const MotionChain* chainOf(const MotionChains& chains, int joint) {
    for (const MotionChain& chain : chains.chains)
        if (std::find(chain.joints.begin(), chain.joints.end(), joint) != chain.joints.end())
            return &chain;
    return nullptr;
}

// A character limb measured against the performer's limb it points as.
struct MeasuredLimb {
    LimbFidelity fidelity;
    int first = -1, last = -1;  // character joints
    Vector3d tipLocal;          // the limb's tip in its last joint's rest frame
    int base = -1, end = -1;    // mocap joints: the limb's real root, the chain's end
    bool mirrored = false;
    Eigen::Matrix3d toView;      // the performer as the limb's group sees them
    std::vector<double> angles;  // degrees, one per measured frame
};

void summarise(std::vector<double>& angles, LimbFidelity& fidelity) {
    fidelity.frames = angles.size();
    if (angles.empty())
        return;
    std::sort(angles.begin(), angles.end());
    double sum = 0.0;
    size_t within = 0;
    for (double a : angles) {
        sum += a;
        within += a <= 30.0;
    }
    fidelity.meanDegrees = sum / double(angles.size());
    fidelity.p90Degrees = angles[std::min(angles.size() - 1, size_t(0.9 * double(angles.size())))];
    fidelity.within30 = double(within) / double(angles.size());
}

}  // namespace

Result<RetargetQuality> measureRetargetQuality(const MotionClip& original,
                                               const rig::Skeleton& skeleton,
                                               const MotionMapping& mapping, const Clip& result,
                                               const RetargetParams& params) {
    const detail::PreparedMotion prepared = detail::prepareMotion(original, params, mapping.views);
    const MotionClip& clip = prepared.standing ? *prepared.standing : original;
    Result<detail::RetargetPlan> planned =
        detail::planPreparedRetarget(original, prepared, skeleton, mapping, params);
    if (!planned)
        return std::unexpected(planned.error());
    const detail::RetargetPlan& plan = *planned;
    if (std::string problem = result.validate(skeleton.joints.size()); !problem.empty())
        return fail(ErrorCode::InvalidParameter, "retargeted clip: " + problem);

    // Rest frames, and the ends of the joints' longest bones.
    const std::vector<Eigen::Isometry3d> rest = rig::restTransforms(skeleton);
    const std::vector<Vector3d> boneEnds = rig::restBoneEnds(skeleton);

    // The limbs that point where an arm, a leg or the head points.
    std::vector<MeasuredLimb> measured;
    for (const CharacterLimb& limb : findCharacterLimbs(skeleton)) {
        const MappedJoint* entry = mapping.find(skeleton.joints[size_t(limb.joints.front())].name);
        const JointPlan& first = plan.joints[size_t(limb.joints.front())];
        if (!entry || entry->relative || first.start < 0)
            continue;
        const MotionChain* chain = chainOf(plan.chains, first.start);
        if (!chain || !(chain->kind == ChainKind::Head || chain->kind == ChainKind::LeftArm ||
                        chain->kind == ChainKind::RightArm || chain->kind == ChainKind::LeftLeg ||
                        chain->kind == ChainKind::RightLeg))
            continue;
        MeasuredLimb m;
        m.fidelity.joint = entry->joint;
        m.fidelity.chain = chain->kind;
        m.first = limb.joints.front();
        m.last = limb.joints.back();
        m.tipLocal = rest[size_t(m.last)].inverse() * limb.tip;
        m.base = chain->joints[chain->limbStart];
        m.end = chain->joints.back();
        m.mirrored = entry->mirrored;
        m.toView = first.toView;
        if (m.base != m.end)
            measured.push_back(std::move(m));
    }

    // Each joint's chord (to the end of its longest bone) in its rest frame.
    std::vector<Vector3d> chordsLocal(skeleton.joints.size());
    for (size_t j = 0; j < skeleton.joints.size(); ++j)
        chordsLocal[j] = rest[j].linear().transpose() * (boneEnds[j] - skeleton.joints[j].position);

    const size_t frames = clip.frameCount();
    const std::vector<bool> hinge = hingeJoints(skeleton);
    const double fps = clip.framesPerSecond;
    std::vector<Quaterniond> scratch;
    std::vector<Vector3d> positions;
    std::vector<std::vector<Vector3d>> mocapFeet(plan.legs.size(), std::vector<Vector3d>(frames));
    std::vector<std::vector<Vector3d>> characterFeet = mocapFeet;
    // An object's base: its two ends count as feet that are always down, its stem (the base's
    // joint up to the root) as the leg length.
    const BodyPlan body = findBodyPlan(skeleton);
    std::vector<int> baseEnds;
    if (plan.baseJoint > 0)
        for (const DrawnLeg& end : body.legs)
            baseEnds.push_back(end.joints.back());
    const double stemLength = detail::stemOf(skeleton, plan.baseJoint).length;
    std::vector<std::vector<Vector3d>> baseFeet(baseEnds.size(), std::vector<Vector3d>(frames));
    rig::Pose pose;
    RetargetQuality quality;
    double errorSum = 0.0, rawSum = 0.0;
    size_t samples = 0;
    for (size_t f = 0; f < frames; ++f) {
        detail::motionPositions(plan, clip, f, scratch, positions);
        samplePose(result, hinge, double(f) / fps, pose);
        const std::vector<Eigen::Isometry3d> posed = rig::posedTransforms(skeleton, pose);
        for (MeasuredLimb& m : measured) {
            Vector3d performer = m.toView * (positions[size_t(m.end)] - positions[size_t(m.base)]);
            if (m.mirrored)
                performer.x() = -performer.x();
            const double full = performer.norm();
            performer.z() = 0.0;
            if (!(performer.norm() >= params.flatThreshold * full) || !(full > 0.0))
                continue;  // pointing at the viewer
            const Vector3d character =
                posed[size_t(m.last)] * m.tipLocal - posed[size_t(m.first)].translation();
            m.angles.push_back(planarAngleDegrees(character, performer));
        }
        for (size_t j = 0; j < skeleton.joints.size(); ++j) {
            const JointPlan& p = plan.joints[j];
            if (p.start < 0)
                continue;
            double full = 0.0;
            const Vector3d d = detail::segmentDirection(plan, p, positions, &full);
            if (!(Eigen::Vector2d(d.x(), d.y()).norm() >= params.flatThreshold * full))
                continue;  // pointing at the viewer: no direction in the drawing to compare
            const Vector3d bone = posed[j].linear() * Vector3d::UnitX();
            const double error = planarAngleDegrees(bone, p.align * d);
            errorSum += error;
            rawSum += planarAngleDegrees(posed[j].linear() * chordsLocal[j], d);
            quality.maxTargetErrorDegrees = std::max(quality.maxTargetErrorDegrees, error);
            ++samples;
        }
        for (size_t k = 0; k < plan.legs.size(); ++k) {
            const int last = plan.legs[k].joints.back();
            characterFeet[k][f] = posed[size_t(last)].translation() +
                                  posed[size_t(last)].linear() * plan.legs[k].tipLocal;
            mocapFeet[k][f] = positions[size_t(plan.legs[k].contactJoint)];
        }
        for (size_t k = 0; k < baseEnds.size(); ++k) {
            const size_t end = size_t(baseEnds[k]);
            baseFeet[k][f] =
                posed[end].translation() + posed[end].linear() * rest[end].linear().transpose() *
                                               (boneEnds[end] - skeleton.joints[end].position);
        }
    }
    if (samples > 0) {
        quality.meanTargetErrorDegrees = errorSum / double(samples);
        quality.meanBoneToSegmentDegrees = rawSum / double(samples);
    }
    std::vector<double> all;
    for (MeasuredLimb& m : measured) {
        all.insert(all.end(), m.angles.begin(), m.angles.end());
        summarise(m.angles, m.fidelity);
        quality.limbs.push_back(std::move(m.fidelity));
    }
    quality.overall.joint = "all";
    summarise(all, quality.overall);

    const std::vector<std::vector<bool>> down = detail::footDown(plan, mocapFeet, fps);
    // The sketch's up is y, or z for a body drawn from above (it stands on the drawing's plane).
    const int upAxis = body.topView ? 2 : 1;
    double slideSum = 0.0;
    auto slideOf = [&](const std::vector<Vector3d>& foot, size_t f) {
        Vector3d slide = foot[f + 1] - foot[f];
        slide[upAxis] = 0.0;  // along the ground only
        return slide.norm() * fps;
    };
    for (size_t k = 0; k < plan.legs.size(); ++k)
        for (size_t f = 0; f + 1 < frames; ++f) {
            if (!down[k][f])
                continue;
            slideSum += slideOf(characterFeet[k], f);
            ++quality.contactSamples;
        }
    for (const std::vector<Vector3d>& foot : baseFeet)
        for (size_t f = 0; f + 1 < frames; ++f) {
            slideSum += slideOf(foot, f);
            ++quality.contactSamples;
        }
    if (quality.contactSamples > 0) {
        quality.footSlideSpeed = slideSum / double(quality.contactSamples);
        const double legLength = baseEnds.empty() ? plan.characterLegLength : stemLength;
        if (legLength > 0.0)
            quality.footSlideLegsPerSecond = quality.footSlideSpeed / legLength;
    }
    return quality;
}

}  // namespace inkrig::anim
