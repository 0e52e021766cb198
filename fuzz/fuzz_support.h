#pragma once

// What the fuzz targets share: a way to report a broken promise (libFuzzer keeps the input
// that aborts) and the fixed character and clip that fuzzed mappings and clips are tried on.

#include <string>

#include <QByteArray>

#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/anim/motion.h"
#include "inkrig/rig/skeleton.h"

namespace inkrig::fuzz {

/// Prints `what` and aborts: a function broke what its header promises for this input.
[[noreturn]] void brokenPromise(const std::string& what);

/// The fuzzer's input as a QByteArray (no copy: valid while libFuzzer's buffer is).
QByteArray bytesOf(const unsigned char* data, size_t size);

/// The skeleton of resources/sketches/doll.json, built once with the default parameters.
const rig::Skeleton& dollSkeleton();

/// The first 8 frames of resources/motions/walk.bvh, read once.
const anim::MotionClip& walkClip();

/// Most frames a fuzzed clip may have to be retargeted too (longer ones are only read): keeps
/// one input within milliseconds, so that a run tries many.
constexpr size_t kMaxRetargetedFrames = 64;

/// Retargets `clip` onto the doll with `mapping` and checks the promises of
/// anim::retargetMotion(): a clip that validates, keys always finite.
void retargetOntoDoll(const anim::MotionClip& clip, const anim::MotionMapping& mapping);

}  // namespace inkrig::fuzz
