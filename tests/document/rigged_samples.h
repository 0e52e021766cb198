#pragma once

#include <QString>

#include "inkrig/geometry/build_model.h"
#include "inkrig/io/read_outlines.h"
#include "inkrig/rig/build_rig.h"
#include "inkrig/rig/make_demo_motion.h"

// Bundled sketches and real shapes, meshed and rigged with the defaults, for the export tests.
namespace inkrig::test {

/// A file name under resources/sketches ("doll.json") or ../shared/data/shapes ("x.svg"), as a
/// path.
inline QString riggedSamplePath(const QString& name) {
    if (name.endsWith(".json"))
        return QString(INKRIG_RESOURCES_DIR) + "/sketches/" + name;
    return QString(INKRIG_SHARED_DATA_DIR) + "/shapes/" + name;
}

struct RiggedSample {
    geometry::Model model;
    std::vector<rig::ShapeRig> rigs;
    rig::SampledClip clip;  ///< the demo motion of the first shape, 2 s at 24 frames/s
};

/// Reads, meshes, rigs and animates a sample; aborts the test program on any failure.
inline RiggedSample rigSample(const QString& name) {
    const QString path = riggedSamplePath(name);
    auto file = io::readOutlines(path);
    if (!file)
        qFatal("%s: %s", qPrintable(path), file.error().message.c_str());
    auto model = geometry::buildModel(file->outlines, {});
    if (!model)
        qFatal("%s: %s", qPrintable(path), model.error().message.c_str());
    auto rigs = rig::buildRig(*model, {});
    if (!rigs)
        qFatal("%s: %s", qPrintable(path), rigs.error().message.c_str());
    RiggedSample sample{std::move(*model), std::move(*rigs), {}};
    sample.clip = rig::makeDemoMotion(sample.rigs[0].skeleton, 2.0, 24.0);
    return sample;
}

}  // namespace inkrig::test
