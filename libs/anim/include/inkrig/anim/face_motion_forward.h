#pragma once

#include "inkrig/anim/find_motion_chains.h"
#include "inkrig/anim/motion.h"

namespace inkrig::anim {

/// The same motion with the performer always facing the way the rest pose faces: in every
/// frame the whole skeleton is turned about the up axis by the opposite of the hips' heading
/// (the turn about up of the hips' forward axis from its rest direction), and the root's path
/// is turned step by step with it, so that walking round a circle becomes walking straight
/// ahead. A drawn character is flat and always faces the viewer: retargeting in the sketch
/// plane uses this so that a performer who turns around keeps their left limbs on the
/// drawing's left. A frame in which the hips' forward axis is (nearly) vertical keeps the
/// heading of the frame before. `chains` is findMotionChains(clip).
MotionClip faceMotionForward(const MotionClip& clip, const MotionChains& chains);

}  // namespace inkrig::anim
