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
MotionClip faceMotionForward(const MotionClip& clip, const MotionChains& chains,
                             bool side = false);

/// What faceMotionForward() changes: the root joint's rotation and translation in every frame
/// (the other joints keep theirs), without copying the clip. Empty when nothing changes (no
/// spine or no frames).
struct ForwardRoot {
    std::vector<Eigen::Quaterniond> rotations;  ///< one per frame
    std::vector<Eigen::Vector3d> translations;  ///< one per frame
};
/// `side` (here and in faceMotionForward()): every frame is turned a quarter more, so that the
/// performer faces the viewer's right (their forward along the sketch's +x) and moves across
/// the drawing.
ForwardRoot faceRootForward(const MotionClip& clip, const MotionChains& chains,
                            bool side = false);

}  // namespace inkrig::anim
