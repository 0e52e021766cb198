#pragma once

#include "inkrig/rig/pose.h"
#include "inkrig/rig/sampled_clip.h"

namespace inkrig::rig {

/// A short looping clip that swings every joint within its limits, so a rigged file plays in
/// any viewer: hinges turn about the sketch normal, ball joints swing in and out of the
/// sketch plane, each joint a little after its parent. The first and last frames are the rest
/// pose. `seconds` > 0 and `framesPerSecond` > 0, or the clip is empty.
SampledClip makeDemoMotion(const Skeleton& skeleton, double seconds = 4.0,
                           double framesPerSecond = 30.0);

}  // namespace inkrig::rig
