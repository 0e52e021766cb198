#include "chain_wave.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/rig/pose.h"

namespace inkrig::anim::detail {

using Eigen::Quaterniond;
using Eigen::Vector3d;

Stride performerStride(const RetargetPlan& plan, const MotionClip& clip) {
    Stride stride;
    const MotionChain* left = plan.chains.find(ChainKind::LeftLeg);
    const MotionChain* right = plan.chains.find(ChainKind::RightLeg);
    const size_t frames = clip.frameCount();
    if (!left || !right || frames < 3)
        return stride;
    const Vector3d forward = plan.chains.forward, up = plan.chains.up;
    const auto swing = [&](const MotionChain& leg, const std::vector<Vector3d>& positions) {
        const Vector3d v =
            positions[size_t(leg.joints.back())] -
            positions[size_t(leg.joints[std::min(leg.limbStart, leg.joints.size() - 1)])];
        return std::atan2(v.dot(forward), -v.dot(up));
    };
    std::vector<Quaterniond> rotations;
    std::vector<Vector3d> positions;
    std::vector<double> angle(frames);
    double mean = 0.0;
    for (size_t f = 0; f < frames; ++f) {
        motionPositions(plan, clip, f, rotations, positions);
        angle[f] = 0.5 * std::remainder(swing(*left, positions) - swing(*right, positions),
                                        2.0 * std::numbers::pi);
        mean += angle[f] / double(frames);
    }
    double variance = 0.0;
    for (double a : angle)
        variance += (a - mean) * (a - mean) / double(frames);
    // Upward crossings of the mean, each past a band of a fifth of the spread, so that
    // jitter about the mean does not count.
    const double band = 0.2 * std::sqrt(variance);
    std::vector<size_t> crossings;
    bool below = false;
    for (size_t f = 0; f < frames; ++f) {
        if (angle[f] - mean < -band)
            below = true;
        else if (below && angle[f] - mean > band) {
            crossings.push_back(f);
            below = false;
        }
    }
    if (crossings.size() < 2 || !(band > 0.0))
        return stride;
    std::vector<double> periods;
    for (size_t k = 1; k < crossings.size(); ++k)
        periods.push_back(double(crossings[k] - crossings[k - 1]));
    std::ranges::nth_element(periods, periods.begin() + long(periods.size() / 2));
    stride.periodFrames = periods[periods.size() / 2];
    for (double& a : angle)
        a -= mean;
    stride.angle = std::move(angle);
    return stride;
}

namespace {

// Joint j bends about the sketch normal as the stride did `place` of a period before (a period
// later where that is before the clip starts: the gait repeats), by `gain` times the stride's
// angle, at most 60°, within its limits where they hold.
void bendAsTheStride(const rig::Skeleton& skeleton, size_t j, double place, double gain,
                     const Stride& stride, const std::vector<bool>& limits,
                     std::vector<std::vector<RotationKey>>& keys) {
    const size_t frames = stride.angle.size();
    const double most = 60.0 * std::numbers::pi / 180.0;
    const double delay = place * stride.periodFrames;
    for (size_t f = 0; f < frames; ++f) {
        double at = double(f) - delay;
        while (at < 0.0)
            at += stride.periodFrames;
        const size_t k = std::min(frames - 1, size_t(std::lround(at)));
        const double bend = std::clamp(gain * stride.angle[k], -most, most);
        Quaterniond& key = keys[j][f].value;
        key = (key * Quaterniond(Eigen::AngleAxisd(bend, Vector3d::UnitZ()))).normalized();
        if (j < limits.size() && limits[j])
            key = rig::clampJointToLimits(skeleton.joints[j], key);
    }
}

}  // namespace

size_t waveAlongChain(const rig::Skeleton& skeleton, const std::vector<CharacterLimb>& limbs,
                      const Stride& stride, const std::vector<bool>& limits,
                      std::vector<std::vector<RotationKey>>& keys) {
    if (!isChainLike(limbs) || !(stride.periodFrames > 0.0) ||
        keys.size() != skeleton.joints.size())
        return 0;
    const size_t frames = stride.angle.size();
    size_t joints = 0;
    double length = 0.0;
    for (const CharacterLimb& limb : limbs) {
        joints += limb.joints.size();
        length += limb.length;
    }
    if (joints == 0 || !(length > 0.0))
        return 0;
    const double gain = 4.0 / double(joints);
    size_t bent = 0;
    for (size_t l = 0; l < limbs.size(); ++l) {
        const CharacterLimb& limb = limbs[l];
        for (size_t i = 0; i < limb.joints.size(); ++i) {
            const size_t j = size_t(limb.joints[i]);
            if (keys[j].size() != frames)
                continue;
            // The joint's place along the chain, from the head's end. One limb: its root end
            // is taken for the head (the skeleton's root is where the body is thickest), so
            // out from it. Two: the first limb walked from its tip in, the second out from the
            // root; a bend turns the first limb's part beyond it the other way round the
            // chain, hence the sign.
            const double arc = limb.starts[i] * limb.length;
            const double place = limbs.size() == 1 ? arc / length
                                 : l == 0          ? (limb.length - arc) / length
                                                   : (limbs[0].length + arc) / length;
            const double sign = l == 0 && limbs.size() == 2 ? -1.0 : 1.0;
            bendAsTheStride(skeleton, j, place, sign * gain, stride, limits, keys);
            ++bent;
        }
    }
    return bent;
}

Stem stemOf(const rig::Skeleton& skeleton, int baseJoint) {
    Stem stem;
    if (baseJoint <= 0 || size_t(baseJoint) >= skeleton.joints.size())
        return stem;
    for (int j = baseJoint; j > 0; j = skeleton.joints[size_t(j)].parent)
        stem.joints.push_back(size_t(j));
    stem.fromRoot.assign(stem.joints.size(), 0.0);
    for (size_t i = stem.joints.size(); i-- > 0;) {
        const rig::Joint& joint = skeleton.joints[stem.joints[i]];
        stem.length += (joint.position - skeleton.joints[size_t(joint.parent)].position).norm();
        stem.fromRoot[i] = stem.length;
    }
    return stem;
}

size_t swayOnBase(const rig::Skeleton& skeleton, int baseJoint, const Stride& stride,
                  const std::vector<bool>& limits, std::vector<std::vector<RotationKey>>& keys) {
    const Stem stem = stemOf(skeleton, baseJoint);
    if (!(stem.length > 0.0) || !(stride.periodFrames > 0.0) ||
        keys.size() != skeleton.joints.size())
        return 0;
    // Placed by their distance from the root along the stem.
    const double gain = std::min(1.0, 4.0 / double(stem.joints.size()));
    size_t bent = 0;
    for (size_t i = 0; i < stem.joints.size(); ++i) {
        const size_t j = stem.joints[i];
        if (keys[j].size() != stride.angle.size())
            continue;
        bendAsTheStride(skeleton, j, stem.fromRoot[i] / stem.length, gain, stride, limits, keys);
        ++bent;
    }
    return bent;
}

void holdBase(const rig::Skeleton& skeleton, int baseJoint,
              std::vector<std::vector<RotationKey>>& keys, std::vector<Vector3d>& moves) {
    const size_t joints = skeleton.joints.size();
    if (baseJoint <= 0 || size_t(baseJoint) >= joints || keys.size() != joints ||
        keys.front().size() != moves.size())
        return;
    const std::vector<Eigen::Isometry3d> rest = rig::restTransforms(skeleton);
    const Eigen::Isometry3d& base = rest[size_t(baseJoint)];
    const Quaterniond rootRest(rest[0].linear());
    const Vector3d rootAt = rest[0].translation();
    rig::Pose pose = rig::Pose::rest(skeleton);
    for (size_t f = 0; f < moves.size(); ++f) {
        for (size_t j = 0; j < joints; ++j)
            pose.rotations[j] = keys[j][f].value;
        pose.rootTranslation = moves[f];
        const std::vector<Eigen::Isometry3d> posed = rig::posedTransforms(skeleton, pose);
        // The whole figure moved by `back` puts the base where it is drawn: the root's posed
        // frame T(t) R₀ r becomes back T(t) R₀ r.
        const Eigen::Isometry3d back = base * posed[size_t(baseJoint)].inverse();
        const Quaterniond turn(back.linear());
        Quaterniond& key = keys[0][f].value;
        key = (rootRest.conjugate() * turn * rootRest * key).normalized();
        moves[f] = back * (moves[f] + rootAt) - rootAt;
    }
}

}  // namespace inkrig::anim::detail
