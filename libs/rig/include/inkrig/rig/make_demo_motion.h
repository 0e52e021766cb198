#pragma once

#include <vector>

#include "inkrig/rig/pose.h"

namespace inkrig::rig {

/// A clip sampled at a fixed rate: one pose per frame.
struct SampledClip {
    double framesPerSecond = 30.0;
    std::vector<Pose> frames;  ///< frame k is at time k / framesPerSecond

    double durationSeconds() const {
        return frames.empty() ? 0.0 : (frames.size() - 1) / framesPerSecond;
    }
};

/// A short looping clip that swings every joint within its limits, so a rigged file plays in
/// any viewer: hinges turn about the sketch normal, ball joints swing in and out of the
/// sketch plane, each joint a little after its parent. The first and last frames are the rest
/// pose. `seconds` > 0 and `framesPerSecond` > 0, or the clip is empty.
SampledClip makeDemoMotion(const Skeleton& skeleton, double seconds = 4.0,
                           double framesPerSecond = 30.0);

}  // namespace inkrig::rig
