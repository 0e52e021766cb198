#pragma once

#include <QString>
#include <QTest>

#include "inkrig/io/read_outlines.h"
#include "inkrig/rig/build_rig.h"
#include "inkrig/rig/make_demo_motion.h"

// Bundled samples and real shapes, meshed and rigged, for the rig tests.
namespace inkrig::test {

inline QString samplePath(const QString& name) {
    return QString(INKRIG_RESOURCES_DIR) + "/sketches/" + name + ".json";
}
inline QString shapePath(const QString& file) {
    return QString(INKRIG_SHARED_DATA_DIR) + "/shapes/" + file;
}

struct Rigged {
    geometry::Model model;
    std::vector<rig::ShapeRig> rigs;
};

inline Rigged rigFile(const QString& path, const rig::RigParams& params = {},
                      const geometry::InflationParams& inflation = {}) {
    auto file = io::readOutlines(path);
    if (!file)
        qFatal("%s: %s", qPrintable(path), file.error().message.c_str());
    auto model = geometry::buildModel(file->outlines, inflation);
    if (!model)
        qFatal("%s: %s", qPrintable(path), model.error().message.c_str());
    auto rigs = rig::buildRig(*model, params);
    if (!rigs)
        qFatal("%s: %s", qPrintable(path), rigs.error().message.c_str());
    return {std::move(*model), std::move(*rigs)};
}

/// A file name under resources/sketches ("doll.json") or ../shared/data/shapes ("x.svg").
inline QString fixturePath(const QString& name) {
    return name.endsWith(".json") ? QString(INKRIG_RESOURCES_DIR) + "/sketches/" + name
                                  : shapePath(name);
}

/// A rigged sample with the demo motion of its first shape, 2 s at 24 frames/s.
struct RiggedSample : Rigged {
    rig::SampledClip clip;
};

inline RiggedSample rigSample(const QString& name) {
    RiggedSample sample{rigFile(fixturePath(name)), {}};
    sample.clip = rig::makeDemoMotion(sample.rigs[0].skeleton, 2.0, 24.0);
    return sample;
}

/// Rows "<name>, rig only" and "<name>, animated" (columns name, animated) over the samples the
/// export tests use: bundled sketches, a rigid egg (one joint) and a two-shape icon.
inline void addExportSampleRows() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<bool>("animated");
    for (const char* name : {"doll.json", "hand.json", "sea_star.json", "robot.json", "egg.json",
                             "fontawesome_person.svg"}) {
        QTest::addRow("%s, rig only", name) << QString(name) << false;
        QTest::addRow("%s, animated", name) << QString(name) << true;
    }
}

inline int countOrigin(const rig::Skeleton& skeleton, rig::JointOrigin origin) {
    int count = 0;
    for (const auto& joint : skeleton.joints)
        count += joint.origin == origin;
    return count;
}

}  // namespace inkrig::test
