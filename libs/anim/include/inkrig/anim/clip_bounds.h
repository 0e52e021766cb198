#pragma once

#include <cstddef>

namespace inkrig::anim {

/// Bounds every clip keeps, so that baking, playing and exporting one stays bounded and finite
/// (Clip::validate() and MotionClip::validate() check them; readers refuse what breaks them,
/// with the line or the field): from 1 to 1 000 frames a second, and at most 1 000 000 frames
/// (a clip's length × framesPerSecond; a motion clip's rows), 9 hours at 30 frames a second.
inline constexpr double kMinFramesPerSecond = 1.0;
inline constexpr double kMaxFramesPerSecond = 1000.0;
inline constexpr size_t kMaxClipFrames = 1'000'000;

}  // namespace inkrig::anim
