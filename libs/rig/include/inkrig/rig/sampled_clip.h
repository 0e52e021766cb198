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

}  // namespace inkrig::rig
