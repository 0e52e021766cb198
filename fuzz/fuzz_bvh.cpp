// The BVH reader (plugins/bvh), and the clips it accepts retargeted onto the doll.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.h"
#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/bvh/read_bvh.h"

using namespace inkrig;

namespace {

bool sameImport(const plugins::MotionImport& a, const plugins::MotionImport& b) {
    if (a.warnings != b.warnings || a.clip.joints.size() != b.clip.joints.size() ||
        a.clip.framesPerSecond != b.clip.framesPerSecond ||
        a.clip.rotations.size() != b.clip.rotations.size() ||
        a.clip.translations != b.clip.translations)
        return false;
    for (size_t i = 0; i < a.clip.rotations.size(); ++i)
        if (a.clip.rotations[i].coeffs() != b.clip.rotations[i].coeffs())
            return false;
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    bvh::ReadBvhOptions oneThread;
    oneThread.threads = 1;
    const auto read = bvh::readBvh(text, oneThread);

    // The threaded reader promises the same clip, warnings and (earliest) error.
    bvh::ReadBvhOptions threaded;
    threaded.threadThresholdBytes = 0;
    threaded.threads = 3;
    const auto readThreaded = bvh::readBvh(text, threaded);
    if (read.has_value() != readThreaded.has_value() ||
        (read && !sameImport(*read, *readThreaded)) ||
        (!read && read.error().message != readThreaded.error().message))
        fuzz::brokenPromise("the threaded BVH reader disagrees with the single-thread one");
    if (!read)
        return 0;

    const anim::MotionClip& clip = read->clip;
    if (const std::string broken = clip.validate(); !broken.empty())
        fuzz::brokenPromise("readBvh() accepted a clip that does not validate: " + broken);
    if (clip.frameCount() > fuzz::kMaxRetargetedFrames)
        return 0;
    const auto mapping = anim::mapMotionToSkeleton(clip, fuzz::dollSkeleton());
    if (mapping)
        fuzz::retargetOntoDoll(clip, *mapping);
    return 0;
}
