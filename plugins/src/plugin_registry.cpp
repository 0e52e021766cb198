#include "inkrig/plugins/plugin_registry.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLibrary>
#include <QPluginLoader>
#include <QSet>

namespace inkrig::plugins {

namespace {

// Enough for every format's signature ("HIERARCHY" may follow a long comment or a BOM).
constexpr qint64 kProbeBytes = 4096;

QByteArray readHead(QFile& file) {
    return file.read(kProbeBytes);
}

}  // namespace

bool PluginRegistry::runsFromBuildTree() {
#ifdef INKRIG_BUILD_DIR
    if (!QCoreApplication::instance())
        return true;
    const QString build = QFileInfo(QStringLiteral(INKRIG_BUILD_DIR)).canonicalFilePath();
    const QString app = QFileInfo(QCoreApplication::applicationDirPath()).canonicalFilePath();
    return !build.isEmpty() && (app == build || app.startsWith(build + '/'));
#else
    return false;
#endif
}

QStringList PluginRegistry::defaultSearchPaths() {
    QStringList paths =
        qEnvironmentVariable("INKRIG_PLUGIN_PATH").split(QLatin1Char(':'), Qt::SkipEmptyParts);
    if (QCoreApplication::instance()) {
        const QString appDir = QCoreApplication::applicationDirPath();
        paths << appDir + "/plugins" << appDir + "/../plugins" << appDir + "/../lib/inkrig/plugins";
    }
    // Only a program of this build tree looks into it: an installed copy, or one moved
    // elsewhere, finds the plugins installed beside it and never those of a build.
#ifdef INKRIG_BUILD_PLUGIN_DIR
    if (runsFromBuildTree())
        paths << QStringLiteral(INKRIG_BUILD_PLUGIN_DIR);
#endif
    return paths;
}

PluginRegistry::PluginRegistry(const QStringList& searchPaths) : m_searchPaths(searchPaths) {
    QSet<QString> seen;
    for (const QString& folder : m_searchPaths) {
        const QDir dir(folder);
        if (!dir.exists())
            continue;
        const QFileInfoList entries =
            dir.entryInfoList(QDir::Files | QDir::NoDotAndDotDot, QDir::Name);
        for (const QFileInfo& entry : entries) {
            if (!QLibrary::isLibrary(entry.fileName()))
                continue;
            const QString canonical = entry.canonicalFilePath();
            if (canonical.isEmpty() || seen.contains(canonical))
                continue;
            seen.insert(canonical);
            loadFile(entry.absoluteFilePath());
        }
    }
}

PluginRegistry::~PluginRegistry() = default;

void PluginRegistry::loadFile(const QString& filePath) {
    auto loader = std::make_unique<QPluginLoader>(filePath);
    const QString fileName = QFileInfo(filePath).fileName();
    QObject* instance = loader->instance();
    if (!instance) {
        m_failures.push_back({filePath, fileName + ": " + loader->errorString()});
        return;
    }
    auto* importer = qobject_cast<MotionImporter*>(instance);
    if (!importer) {
        m_failures.push_back(
            {filePath, fileName + ": not an Inkrig plugin this version knows (it offers none of "
                                  "the interfaces " INKRIG_MOTION_IMPORTER_IID ")"});
        loader->unload();
        return;
    }
    m_motionImporters.push_back(importer);
    m_loaders.push_back(std::move(loader));
}

QStringList PluginRegistry::loadedFiles() const {
    QStringList files;
    for (const auto& loader : m_loaders)
        files << QFileInfo(loader->fileName()).absoluteFilePath();
    return files;
}

std::vector<MotionFormat> PluginRegistry::motionFormats() const {
    std::vector<MotionFormat> formats;
    for (const MotionImporter* importer : m_motionImporters)
        formats.push_back({importer->name(), importer->extensions()});
    return formats;
}

QString PluginRegistry::motionFileFilter() const {
    QStringList filters, allPatterns;
    for (const MotionFormat& format : motionFormats()) {
        QStringList patterns;
        for (const QString& extension : format.extensions)
            patterns << "*." + extension;
        allPatterns << patterns;
        filters << format.name + " (" + patterns.join(' ') + ")";
    }
    if (filters.size() > 1)
        filters.prepend("All motion files (" + allPatterns.join(' ') + ")");
    filters << QStringLiteral("All files (*)");
    return filters.join(";;");
}

MotionImporter* PluginRegistry::findMotionImporter(const QString& path) const {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return nullptr;
    const QByteArray head = readHead(file);
    const QString extension = QFileInfo(path).suffix().toLower();
    for (MotionImporter* importer : m_motionImporters)
        if (importer->extensions().contains(extension) && importer->probe(head, path))
            return importer;
    for (MotionImporter* importer : m_motionImporters)
        if (importer->probe(head, path))
            return importer;
    return nullptr;
}

Result<MotionImport> PluginRegistry::importMotion(const QString& path) const {
    if (!QFileInfo::exists(path))
        return fail(ErrorCode::FileNotFound, "no such file: " + path.toStdString());
    MotionImporter* importer = findMotionImporter(path);
    if (!importer) {
        if (!QFileInfo(path).isReadable())
            return fail(ErrorCode::FileUnreadable, "cannot read " + path.toStdString());
        return fail(ErrorCode::UnsupportedFormat,
                    QFileInfo(path).fileName().toStdString() +
                        ": no motion importer reads this file (formats offered: " +
                        motionFileFilter().toStdString() + ")");
    }
    return importer->import(path);
}

}  // namespace inkrig::plugins
