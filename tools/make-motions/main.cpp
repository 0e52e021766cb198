// inkrig-make-motions <folder>: writes the bundled motion clips (resources/motions).
#include <cstdio>
#include <filesystem>

#include "bundled_motions.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fputs("usage: inkrig-make-motions <folder>\n", stderr);
        return 2;
    }
    const std::filesystem::path folder = argv[1];
    for (const auto& motion : inkrig::tools::bundledMotions()) {
        const auto clip = inkrig::anim::makeProceduralMotion(motion.params);
        const auto written = inkrig::bvh::writeBvhFile(clip, folder / motion.fileName,
                                                       inkrig::tools::bundledMotionOptions());
        if (!written) {
            std::fprintf(stderr, "inkrig-make-motions: %s\n", written.error().message.c_str());
            return 1;
        }
        std::printf("wrote %s (%zu joints, %zu frames)\n",
                    (folder / motion.fileName).string().c_str(), clip.joints.size(),
                    clip.frameCount());
    }
    return 0;
}
