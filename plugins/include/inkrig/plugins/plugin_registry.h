#pragma once

#include <memory>
#include <vector>

#include <QString>
#include <QStringList>

#include "inkrig/base/error.h"
#include "inkrig/plugins/motion_importer.h"

class QPluginLoader;

namespace inkrig::plugins {

/// A plugin file that could not be used, for the app to show.
struct PluginFailure {
    QString filePath;  ///< absolute path of the plugin file
    QString message;   ///< "libbroken.so: <QPluginLoader::errorString()>"
};

/// A file format a loaded importer offers.
struct MotionFormat {
    QString name;            ///< "BVH"
    QStringList extensions;  ///< {"bvh"}, lower case, no dots
};

/// Finds Inkrig plugins in the plugin folders, loads them with QPluginLoader and hands out their
/// importers. A plugin that fails to load is recorded in failures() and skipped; the others
/// keep working. Plugins stay loaded for the registry's lifetime (Qt keeps the library loaded
/// while any loader refers to it).
class PluginRegistry {
public:
    /// The folders searched by default, in order: the colon-separated $INKRIG_PLUGIN_PATH (if
    /// set); <application dir>/plugins, <application dir>/../plugins and
    /// <application dir>/../lib/inkrig/plugins (the installed folder; only when a
    /// QCoreApplication exists); and the build tree's plugin folder when the program runs from
    /// the build tree (runsFromBuildTree()), so programs there find the built plugins without
    /// installing, and an installed or moved copy never looks into a build.
    static QStringList defaultSearchPaths();
    /// Whether the running program lies inside the build tree it was built in (true without a
    /// QCoreApplication, where the program's folder is unknown).
    static bool runsFromBuildTree();

    /// Loads every plugin in `searchPaths` (folders that do not exist are skipped; a file found
    /// twice, e.g. through a symlinked folder, is loaded once).
    explicit PluginRegistry(const QStringList& searchPaths = defaultSearchPaths());
    ~PluginRegistry();
    PluginRegistry(const PluginRegistry&) = delete;
    PluginRegistry& operator=(const PluginRegistry&) = delete;

    /// The folders that were searched.
    const QStringList& searchPaths() const { return m_searchPaths; }

    /// Absolute paths of the plugin files that loaded, in load order.
    QStringList loadedFiles() const;

    /// Plugin files that were found but could not be used, in the order they were tried.
    const std::vector<PluginFailure>& failures() const { return m_failures; }

    /// The loaded motion importers, in load order (owned by their plugins).
    const std::vector<MotionImporter*>& motionImporters() const { return m_motionImporters; }

    /// The formats the loaded importers offer, in load order.
    std::vector<MotionFormat> motionFormats() const;

    /// A QFileDialog name filter for the motion formats: "BVH (*.bvh);;All files (*)", with an
    /// "All motion files (...)" entry first when there is more than one format.
    QString motionFileFilter() const;

    /// The importer for the file at `path`: the first whose extensions include the file's
    /// extension and whose probe() accepts its first bytes; if none matches by extension,
    /// the first whose probe() accepts the content. nullptr when no importer reads it (or the
    /// file cannot be opened).
    MotionImporter* findMotionImporter(const QString& path) const;

    /// Imports the file at `path` with findMotionImporter()'s importer. Fails with FileNotFound
    /// when there is no such file and UnsupportedFormat when no loaded plugin reads it.
    Result<MotionImport> importMotion(const QString& path) const;

private:
    void loadFile(const QString& filePath);

    QStringList m_searchPaths;
    std::vector<std::unique_ptr<QPluginLoader>> m_loaders;
    std::vector<MotionImporter*> m_motionImporters;
    std::vector<PluginFailure> m_failures;
};

}  // namespace inkrig::plugins
