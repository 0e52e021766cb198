#pragma once

#include <filesystem>
#include <string>

#include "inkrig/anim/motion.h"
#include "inkrig/base/error.h"

namespace inkrig::bvh {

/// How writeBvh() lays out the channels and numbers.
struct WriteBvhOptions {
    /// Rotation channel order, a permutation of "XYZ": "ZYX" writes `Zrotation Yrotation
    /// Xrotation`, meaning R = Rz·Ry·Rx.
    std::string rotationOrder = "ZYX";
    /// Digits after the decimal point of every value (offsets, positions, angles in degrees).
    int decimals = 6;
    /// Write position channels on every joint (6 channels each). Off: only the root has
    /// positions and the other joints' translations are taken to be their offsets.
    bool positionsOnEveryJoint = false;
};

/// The clip as BVH text: ROOT and JOINTs in the clip's order, End Site joints as End Sites
/// (their names are not stored: readBvh() names them "<parent>_End"), one motion row per
/// frame, Frame Time = 1 / framesPerSecond. Euler angles keep the middle angle in
/// [−90°, 90°] and the others in (−180°, 180°]. Fails with InvalidParameter when the clip
/// breaks an invariant (MotionClip::validate()) or the options are out of range.
Result<std::string> writeBvh(const anim::MotionClip& clip, const WriteBvhOptions& options = {});

/// Writes writeBvh()'s text to `path`, atomically: an existing file is replaced only by the
/// complete new one. Fails with WriteFailed when the file cannot be written (a full disk too).
Result<void> writeBvhFile(const anim::MotionClip& clip, const std::filesystem::path& path,
                          const WriteBvhOptions& options = {});

}  // namespace inkrig::bvh
