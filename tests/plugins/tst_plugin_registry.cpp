#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QPluginLoader>
#include <QTemporaryDir>
#include <QTest>

#include "inkrig/plugins/plugin_registry.h"

using namespace inkrig;
using namespace inkrig::plugins;

namespace {

QString bvhFile(const char* name) {
    return QStringLiteral(INKRIG_SHARED_DATA_DIR "/bvh/") + name;
}

bool writeFile(const QString& path, const QByteArray& bytes) {
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size();
}

}  // namespace

class PluginRegistryTest : public QObject {
    Q_OBJECT

private slots:
    void init() { qunsetenv("INKRIG_PLUGIN_PATH"); }

    void loaderLoadsBvhPlugin();
    void registryListsBvh();
    void importsThroughRegistry();
    void picksImporterByExtensionThenProbe();
    void reportsImportErrors();
    void brokenPluginIsReported();
    void defaultSearchPaths();
    void folderListedTwiceLoadsOnce();
};

void PluginRegistryTest::loaderLoadsBvhPlugin() {
    QPluginLoader loader(QStringLiteral(INKRIG_BVH_PLUGIN_FILE));
    QVERIFY2(loader.load(), qPrintable(loader.errorString()));
    QCOMPARE(loader.metaData().value("IID").toString(), QString(INKRIG_MOTION_IMPORTER_IID));
    QCOMPARE(loader.metaData().value("MetaData").toObject().value("name").toString(),
             QString("BVH"));
    auto* importer = qobject_cast<MotionImporter*>(loader.instance());
    QVERIFY(importer);
    QCOMPARE(importer->name(), QString("BVH"));
    QCOMPARE(importer->extensions(), QStringList{"bvh"});
}

void PluginRegistryTest::registryListsBvh() {
    const PluginRegistry registry({QStringLiteral(INKRIG_PLUGIN_OUTPUT_DIR)});
    QVERIFY2(registry.failures().empty(),
             registry.failures().empty() ? "" : qPrintable(registry.failures()[0].message));
    const std::vector<MotionFormat> formats = registry.motionFormats();
    QCOMPARE(formats.size(), size_t(1));
    QCOMPARE(formats[0].name, QString("BVH"));
    QCOMPARE(formats[0].extensions, QStringList{"bvh"});
    QCOMPARE(registry.motionFileFilter(), QString("BVH (*.bvh);;All files (*)"));
    QCOMPARE(registry.loadedFiles().size(), 1);
    QVERIFY(registry.loadedFiles()[0].endsWith("libinkrig_bvh_plugin.so"));
}

void PluginRegistryTest::importsThroughRegistry() {
    const PluginRegistry registry({QStringLiteral(INKRIG_PLUGIN_OUTPUT_DIR)});
    const auto result = registry.importMotion(bvhFile("assimp_Boxing_Toes.bvh"));
    QVERIFY2(result, result ? "" : result.error().message.c_str());
    QCOMPARE(result->clip.frameCount(), size_t(3070));
    QCOMPARE(result->clip.joints.size(), size_t(26));
    QCOMPARE(result->warnings.size(), size_t(1));  // declares 3069 frames
    QCOMPARE(QString::fromStdString(result->clip.validate()), QString());
}

void PluginRegistryTest::picksImporterByExtensionThenProbe() {
    const PluginRegistry registry({QStringLiteral(INKRIG_PLUGIN_OUTPUT_DIR)});
    QTemporaryDir dir;
    QFile source(bvhFile("bvhanim_test_simple.bvh"));
    QVERIFY(source.open(QIODevice::ReadOnly));
    const QByteArray bytes = source.readAll();
    // A BVH file with another extension is still found by its content.
    QVERIFY(writeFile(dir.filePath("motion.txt"), bytes));
    QVERIFY(registry.findMotionImporter(dir.filePath("motion.txt")));
    QVERIFY(registry.importMotion(dir.filePath("motion.txt")));
    // A .bvh file that is not BVH is refused by the probe.
    QVERIFY(writeFile(dir.filePath("fake.bvh"), "glTF binary"));
    QVERIFY(!registry.findMotionImporter(dir.filePath("fake.bvh")));
    const auto fake = registry.importMotion(dir.filePath("fake.bvh"));
    QVERIFY(!fake);
    QCOMPARE(fake.error().code, ErrorCode::UnsupportedFormat);
    QVERIFY(QString::fromStdString(fake.error().message).contains("BVH (*.bvh)"));
}

void PluginRegistryTest::reportsImportErrors() {
    const PluginRegistry registry({QStringLiteral(INKRIG_PLUGIN_OUTPUT_DIR)});
    const auto missing = registry.importMotion("/nonexistent/walk.bvh");
    QVERIFY(!missing);
    QCOMPARE(missing.error().code, ErrorCode::FileNotFound);
    QTemporaryDir dir;
    QVERIFY(writeFile(dir.filePath("bad.bvh"), "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n}\n"));
    const auto bad = registry.importMotion(dir.filePath("bad.bvh"));
    QVERIFY(!bad);
    QCOMPARE(bad.error().code, ErrorCode::ParseError);
    QCOMPARE(QString::fromStdString(bad.error().message),
             QString("bad.bvh: line 5: expected 3 numbers after OFFSET, found \"}\""));
}

void PluginRegistryTest::brokenPluginIsReported() {
    QTemporaryDir dir;
    QVERIFY(writeFile(dir.filePath("libbroken.so"), "this is not a shared library\n"));
    QVERIFY(writeFile(dir.filePath("readme.txt"), "not a library name: ignored\n"));
    qputenv("INKRIG_PLUGIN_PATH", (dir.path() + ":" + INKRIG_PLUGIN_OUTPUT_DIR).toUtf8());
    const PluginRegistry registry;
    QCOMPARE(registry.searchPaths().mid(0, 2), (QStringList{dir.path(), INKRIG_PLUGIN_OUTPUT_DIR}));
    QCOMPARE(registry.failures().size(), size_t(1));
    const PluginFailure& failure = registry.failures()[0];
    QCOMPARE(failure.filePath, dir.filePath("libbroken.so"));
    QVERIFY2(failure.message.startsWith("libbroken.so: ") &&
                 failure.message.size() > QString("libbroken.so: ").size(),
             qPrintable(failure.message));
    qInfo("reported: %s", qPrintable(failure.message));
    // The good plugin still works.
    QCOMPARE(registry.motionFormats().size(), size_t(1));
    QVERIFY(registry.importMotion(bvhFile("bvhanim_test_simple.bvh")));
}

void PluginRegistryTest::defaultSearchPaths() {
    const QStringList paths = PluginRegistry::defaultSearchPaths();
    const QString appDir = QCoreApplication::applicationDirPath();
    QCOMPARE(paths, (QStringList{appDir + "/plugins", appDir + "/../plugins",
                                 appDir + "/../lib/inkrig/plugins", INKRIG_PLUGIN_OUTPUT_DIR}));
    // The test runs from the build tree, so the build's plugin folder is searched.
    QVERIFY(PluginRegistry::runsFromBuildTree());
    // $INKRIG_PLUGIN_PATH adds folders in front of the others.
    qputenv("INKRIG_PLUGIN_PATH", "/a/b::/c");
    QCOMPARE(PluginRegistry::defaultSearchPaths(), (QStringList{"/a/b", "/c"} + paths));
    // The default registry finds the built plugin from the build tree.
    qunsetenv("INKRIG_PLUGIN_PATH");
    const PluginRegistry registry;
    QCOMPARE(registry.motionFormats().size(), size_t(1));
}

void PluginRegistryTest::folderListedTwiceLoadsOnce() {
    const PluginRegistry registry({INKRIG_PLUGIN_OUTPUT_DIR,
                                   QString(INKRIG_PLUGIN_OUTPUT_DIR) + "/../plugins",
                                   "/nonexistent"});
    QCOMPARE(registry.loadedFiles().size(), 1);
    QCOMPARE(registry.motionImporters().size(), size_t(1));
    QVERIFY(registry.failures().empty());
}

QTEST_GUILESS_MAIN(PluginRegistryTest)
#include "tst_plugin_registry.moc"
