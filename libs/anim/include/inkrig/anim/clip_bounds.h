#pragma once

#include <cstddef>

namespace inkrig::anim {

/// Bounds every clip keeps, so that baking, playing and exporting one stays bounded and finite
/// (Clip::validate() and MotionClip::validate() check them; readers refuse what breaks them,
/// with the line or the field): from 1 to 1 000 frames a second, and at most 500 000 frames
/// (a clip's length × framesPerSecond; a motion clip's rows), 4.6 hours at 30 frames a second.
/// A doll retargeted onto a clip of 10^6 frames took 11.6 s of CPU and 2.2 GB to write.
inline constexpr double kMinFramesPerSecond = 1.0;
inline constexpr double kMaxFramesPerSecond = 1000.0;
inline constexpr size_t kMaxClipFrames = 500'000;

}  // namespace inkrig::anim
