#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>

#include "inkrig/base/error.h"
#include "inkrig/plugins/motion_import.h"

namespace inkrig::bvh {

/// How readBvh() spreads the work; the defaults suit every caller (tests set them to compare
/// the threaded and the single-thread reader). The result, warnings and errors do not depend
/// on them: the motion rows read on several threads give the same clip, bit for bit, the same
/// warnings and the same (earliest) error as one thread.
struct ReadBvhOptions {
    /// A motion section (the text after "Frame Time:") of at least this many bytes is read on
    /// several threads; a smaller one on the calling thread. Default 1 MiB.
    size_t threadThresholdBytes = size_t(1) << 20;
    /// The most threads to read with, the calling one included; 0 (the default) means
    /// std::thread::hardware_concurrency(), 1 the calling thread only.
    unsigned threads = 0;
};

/// Reads a Biovision Hierarchy (BVH) motion file from memory.
///
/// Accepted: any whitespace layout (spaces, tabs, blank lines, LF, CRLF, lone CR, mixed), a
/// UTF-8 byte order mark;
/// joint names are the rest of their line, so "mixamorig:Hips" and names with spaces work;
/// CHANNELS with any subset of the six channels in any order, on any joint. The rotation of a
/// joint whose channels list e.g. `Zrotation Xrotation Yrotation` is Rz·Rx·Ry (angles in
/// degrees, composed in the listed order, as BVH, Assimp and Blender do). Position channels,
/// on the root or any other joint, replace the offset as the local translation (an axis
/// without a channel keeps the offset's value). End Sites become joints named "<parent>_End"
/// with endSite set. Numbers are decimal or scientific ("1.87e-05"). Axes and units are kept
/// as the file has them (a Z-up skeleton stays Z-up).
///
/// Fails with ParseError, the message naming the line and what was expected, for: an empty
/// file, a missing HIERARCHY / ROOT / joint name / brace / MOTION / "Frames:" / "Frame Time:",
/// an unknown channel name, a repeated channel or joint name, a non-numeric or non-finite
/// value, a zero or negative frame time, and a motion row with the wrong number of values
/// ("line 912: expected 96 values, found 95").
///
/// Warnings (the import goes on): a declared frame count that differs from the rows present
/// (the rows present are used); a last row that the end of the file cuts short — no line
/// break after it and fewer values than a frame has — is dropped (a file cut off mid-row
/// still loads); position channels on only some axes of a joint.
///
/// A large motion section is read on several threads (see ReadBvhOptions).
Result<plugins::MotionImport> readBvh(std::string_view text, const ReadBvhOptions& options = {});

/// Reads the BVH file at `path` (see readBvh()). Fails with FileNotFound or FileUnreadable
/// when the file cannot be read; error messages start with the file name.
Result<plugins::MotionImport> readBvhFile(const std::filesystem::path& path,
                                          const ReadBvhOptions& options = {});

/// Whether `head`, the first bytes of a file, looks like BVH: after an optional UTF-8 byte
/// order mark and whitespace it starts with the keyword HIERARCHY.
bool looksLikeBvh(std::string_view head);

}  // namespace inkrig::bvh
