#pragma once

#include <QObject>

#include "inkrig/plugins/motion_importer.h"

namespace inkrig::bvh {

/// The BVH motion importer as a Qt plugin (readBvhFile() behind the MotionImporter interface).
class BvhPlugin : public QObject, public plugins::MotionImporter {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID INKRIG_MOTION_IMPORTER_IID FILE "bvh_plugin.json")
    Q_INTERFACES(inkrig::plugins::MotionImporter)

public:
    QString name() const override;
    QStringList extensions() const override;
    bool probe(QByteArrayView head, const QString& path) const override;
    Result<plugins::MotionImport> import(const QString& path) const override;
};

}  // namespace inkrig::bvh
