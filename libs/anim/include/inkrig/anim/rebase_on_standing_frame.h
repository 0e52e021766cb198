#pragma once

#include <optional>

#include "inkrig/anim/find_motion_chains.h"
#include "inkrig/anim/motion.h"

namespace inkrig::anim {

/// Retargeting compares every bone with its rest pose, so the rest pose (every rotation the
/// identity) must stand as the performer stands. Most files do (a T-pose or an A-pose), but
/// some keep their skeleton lying along an axis and stand it up by the frames' rotations
/// (Bandai's clips rest along +x and stand along +y). This finds such a clip: the rest pose's
/// hips-to-head direction (the hips: the joint the legs branch from) more than 45° from the
/// motion's mean hips-to-head direction (over up to 64 frames spread over the clip). It
/// returns the clip rebased (rebaseMotion()) on its first frame when that one stands (within
/// 30° of the mean: clips usually start standing at ease), else on its most upright frame,
/// the one whose hips-to-head direction is nearest the mean; nothing when the rest pose
/// already stands, or
/// when the clip has no frames or no spine and head (findMotionChains() decides).
/// mapMotionToSkeleton(), retargetMotion() and measureRetargetQuality() apply it themselves.
std::optional<MotionClip> rebaseOnStandingFrame(const MotionClip& clip);
/// The same with the clip's chains already found (findMotionChains(clip)).
std::optional<MotionClip> rebaseOnStandingFrame(const MotionClip& clip, const MotionChains& chains);

}  // namespace inkrig::anim
