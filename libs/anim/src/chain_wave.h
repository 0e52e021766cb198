#pragma once

#include <vector>

#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/anim/track.h"
#include "retarget_plan.h"

namespace inkrig::anim::detail {

/// The performer's stride frame by frame: half the angle between their thighs in the side
/// view (thigh to the end of the leg's chain, radians, positive with the left leg forward),
/// and the gait's period in frames, the median between the stride's upward crossings of its
/// mean. Without two legs or two such crossings, `angle` is empty and the period 0.
struct Stride {
    std::vector<double> angle;
    double periodFrames = 0.0;
};
Stride performerStride(const RetargetPlan& plan, const MotionClip& clip);

/// A travelling wave along a chain-like drawing (isChainLike()): from the head's end (the
/// root of a single limb, the tip of the first of two) to the other, each joint bends about the
/// sketch normal as the stride did a fraction of a period before, that fraction its place along the
/// chain, so that one wavelength runs down the body each stride; the bend is the stride's angle
/// times 4 / (the chain's joints), at most 60°, within the joint's limits where they hold (`limits`
/// per joint). `limbs`: findCharacterLimbs(skeleton). Returns the joints bent.
size_t waveAlongChain(const rig::Skeleton& skeleton, const std::vector<CharacterLimb>& limbs,
                      const Stride& stride, const std::vector<bool>& limits,
                      std::vector<std::vector<RotationKey>>& keys);

/// An object's stem (BodyPlanKind::Object): the joints from the base's joint up to the root's
/// child, each one's distance from the root along the stem, and the stem's length.
struct Stem {
    std::vector<size_t> joints;
    std::vector<double> fromRoot;
    double length = 0.0;
};
Stem stemOf(const rig::Skeleton& skeleton, int baseJoint);

/// An object on a base (BodyPlanKind::Object): the stride bends its stem, the joints from the
/// base's joint up to the root's child, as waveAlongChain() bends a chain, from the root's end,
/// by the stride's angle times min(1, 4 / the stem's joints). Returns the joints bent.
size_t swayOnBase(const rig::Skeleton& skeleton, int baseJoint, const Stride& stride,
                  const std::vector<bool>& limits, std::vector<std::vector<RotationKey>>& keys);

/// Holds an object's base where it is drawn: in every frame the root's key (`keys[0]`) and
/// translation (`moves`, one per frame) change so that the whole figure moves rigidly to put
/// the base's joint at its rest position and orientation.
void holdBase(const rig::Skeleton& skeleton, int baseJoint,
              std::vector<std::vector<RotationKey>>& keys, std::vector<Eigen::Vector3d>& moves);

}  // namespace inkrig::anim::detail
