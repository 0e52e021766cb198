#include "example_files.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include "inkrig/plugins/plugin_registry.h"

namespace inkrig::studio {
namespace {

bool isResourceDirectory(const QString& folder) {
    return QFileInfo(folder + "/sketches").isDir() || QFileInfo(folder + "/motions").isDir();
}

QStringList filesIn(const QString& subfolder, const QString& pattern) {
    const QString root = findResourceDirectory();
    if (root.isEmpty())
        return {};
    const QDir folder(root + "/" + subfolder);
    QStringList files;
    for (const QFileInfo& entry : folder.entryInfoList({pattern}, QDir::Files, QDir::Name))
        files << entry.absoluteFilePath();
    return files;
}

}  // namespace

QString findResourceDirectory() {
    const QString fromEnvironment = qEnvironmentVariable("INKRIG_RESOURCE_DIR");
    if (!fromEnvironment.isEmpty() && isResourceDirectory(fromEnvironment))
        return QFileInfo(fromEnvironment).absoluteFilePath();
    const QString installed = QCoreApplication::applicationDirPath() + "/../share/inkrig";
    if (isResourceDirectory(installed))
        return QFileInfo(installed).canonicalFilePath();
    // Only a studio of this build tree uses the checkout's files (the plugins' rule).
    if (plugins::PluginRegistry::runsFromBuildTree() &&
        isResourceDirectory(QStringLiteral(INKRIG_RESOURCES_DIR)))
        return QStringLiteral(INKRIG_RESOURCES_DIR);
    return {};
}

QStringList exampleSketches() {
    return filesIn("sketches", "*.json");
}

QStringList exampleMotions() {
    return filesIn("motions", "*.bvh");
}

}  // namespace inkrig::studio
