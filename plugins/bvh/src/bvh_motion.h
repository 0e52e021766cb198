#pragma once

// The BVH reader's MOTION rows: one frame a row, read on several threads for a large section.

#include <string>
#include <vector>

#include "bvh_hierarchy.h"
#include "inkrig/anim/motion.h"
#include "inkrig/base/error.h"
#include "inkrig/bvh/read_bvh.h"

namespace inkrig::bvh::detail {

// The rows of a motion section and what the lines before them said.
struct MotionSection {
    const char* begin = nullptr;  // the first row's line (after "Frame Time:")
    const char* end = nullptr;    // the end of the text
    int line = 1;                 // the line `begin` is on
    int framesLine = 1;           // the "Frames:" line, which errors about the row count name
    size_t declaredFrames = 0;    // what "Frames:" says; only ever a bound on an allocation
};

// Reads the section's rows into clip.rotations and clip.translations (clip.joints is the
// hierarchy's): blank lines are skipped, every other line is one frame of exactly one value per
// channel. A last row that the end of the text cuts short is left out, with a warning. Returns
// the frames read; an error names the line and the value.
Result<size_t> readMotionRows(const MotionSection& section, const std::vector<Channel>& channels,
                              const ReadBvhOptions& options, anim::MotionClip& clip,
                              std::vector<std::string>& warnings);

}  // namespace inkrig::bvh::detail
