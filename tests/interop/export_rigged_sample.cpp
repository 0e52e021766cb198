// Writes a sketch as a rigged, animated .glb for the interop tests and prints what a viewer
// should find in it: "joints=<bones of the armature> vertex_groups=<groups of each mesh>,…",
// and how long binding the first shape's skin takes (the median of 11): "weights_ms=<ms>".
//
//   export_rigged_sample SKETCH OUTPUT.glb
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <QString>

#include "inkrig/document/write_rigged_gltf.h"
#include "inkrig/io/read_outlines.h"
#include "inkrig/rig/make_demo_motion.h"

using namespace inkrig;

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: export_rigged_sample SKETCH OUTPUT.glb\n");
        return 2;
    }
    const QString input = QString::fromLocal8Bit(argv[1]);
    auto file = io::readOutlines(input);
    if (!file)
        return std::fprintf(stderr, "%s\n", file.error().message.c_str()), 1;
    auto model = geometry::buildModel(file->outlines, {});
    if (!model)
        return std::fprintf(stderr, "%s: %s\n", argv[1], model.error().message.c_str()), 1;
    auto rigs = rig::buildRig(*model, {});
    if (!rigs)
        return std::fprintf(stderr, "%s: %s\n", argv[1], rigs.error().message.c_str()), 1;
    const rig::SampledClip clip = rig::makeDemoMotion((*rigs)[0].skeleton, 2.0, 24.0);
    auto written = document::writeRiggedGltf(*model, *rigs, &clip, QString::fromLocal8Bit(argv[2]));
    if (!written)
        return std::fprintf(stderr, "%s\n", written.error().message.c_str()), 1;
    // One armature with every joint (a piece's skeleton hangs from a joint of the body); each
    // shape has its own skin, so its mesh gets a vertex group per joint of its own skeleton.
    size_t joints = 0;
    std::string groups;
    for (const auto& rig : *rigs) {
        joints += rig.skeleton.joints.size();
        groups += (groups.empty() ? "" : ",") + std::to_string(rig.skeleton.joints.size());
    }
    std::vector<double> times;
    for (int run = 0; run < 11; ++run) {
        rig::ShapeRig again = (*rigs)[0];
        // From scratch, as Blender's are: the heat system factorised again.
        again.heat = nullptr;
        const auto start = std::chrono::steady_clock::now();
        rig::bindSkin(model->shapes[0], {}, again);
        times.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
    }
    std::nth_element(times.begin(), times.begin() + 5, times.end());
    std::printf("joints=%zu vertex_groups=%s weights_ms=%.2f\n", joints, groups.c_str(), times[5]);
    return 0;
}
