#pragma once

#include <string>
#include <vector>

#include "inkrig/anim/make_procedural_motion.h"
#include "inkrig/bvh/write_bvh.h"

namespace inkrig::tools {

/// A motion the project ships in resources/motions: made by the project itself (the real
/// clips in ../shared/data may not be shipped), written by inkrig-make-motions and checked by
/// the plugins::bundled_motions test to be exactly what this code makes.
struct BundledMotion {
    std::string fileName;
    anim::ProceduralMotionParams params;
};

inline std::vector<BundledMotion> bundledMotions() {
    anim::ProceduralMotionParams walk;  // four one-second cycles at 30 frames a second
    anim::ProceduralMotionParams jump;
    jump.kind = anim::ProceduralMotionKind::Jump;
    return {{"walk.bvh", walk}, {"jump.bvh", jump}};
}

/// Four decimals: a tenth of a millimetre and a ten-thousandth of a degree, a third the size.
inline bvh::WriteBvhOptions bundledMotionOptions() {
    bvh::WriteBvhOptions options;
    options.decimals = 4;
    return options;
}

}  // namespace inkrig::tools
