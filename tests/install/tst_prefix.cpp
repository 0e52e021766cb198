#include <QtTest>

#include <QImage>
#include <QProcess>

// `cmake --install` into a temporary prefix, the tree then moved elsewhere: the programs run
// from there find their plugins and the bundled sketches and clips beside them, never in the
// build tree (whose programs are the only ones that look there).
class TestInstallPrefix : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_prefix;  // the installed tree, after it was moved

    struct Run {
        int exitCode = -1;
        QString out, err;
    };
    // Runs a program as a user would, without $INKRIG_PLUGIN_PATH and in the test's folder.
    Run run(const QString& program, const QStringList& arguments,
            const QStringList& environment = {}) const {
        QProcess process;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove("INKRIG_PLUGIN_PATH");
        env.remove("INKRIG_RESOURCE_DIR");
        env.insert("XDG_CONFIG_HOME", m_dir.filePath("config"));
        env.insert("INKRIG_RECOVERY_DIR", m_dir.filePath("recovery"));
        for (const QString& setting : environment)
            env.insert(setting.section('=', 0, 0), setting.section('=', 1));
        process.setProcessEnvironment(env);
        process.setWorkingDirectory(m_dir.path());
        process.start(program, arguments);
        if (!process.waitForFinished(300000))
            qFatal("%s did not finish", qPrintable(program));
        return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
                QString::fromUtf8(process.readAllStandardOutput()),
                QString::fromUtf8(process.readAllStandardError())};
    }
    QString installed(const QString& path) const { return m_prefix + "/" + path; }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        const QString prefix = m_dir.filePath("prefix");
        const Run install =
            run(CMAKE_COMMAND, {"--install", INKRIG_BINARY_DIR, "--prefix", prefix});
        QVERIFY2(install.exitCode == 0, qPrintable(install.out + install.err));
        // Moved: nothing may point back at where it was installed.
        QVERIFY(QDir().mkpath(m_dir.filePath("elsewhere")));
        m_prefix = m_dir.filePath("elsewhere/inkrig");
        QVERIFY(QDir().rename(prefix, m_prefix));
    }

    void treeHasItsFiles() {
        const QStringList files{"bin/inkrig",
                                "bin/inkrig-studio",
                                "lib/inkrig/plugins/libinkrig_bvh_plugin.so",
                                "share/inkrig/sketches/doll.json",
                                "share/inkrig/sketches/README.md",
                                "share/inkrig/motions/walk.bvh",
                                "share/inkrig/motions/jump.bvh",
                                "share/doc/inkrig/README.md",
                                "share/doc/inkrig/docs/doll-walk-filmstrip.png",
                                "share/man/man1/inkrig.1.gz",
                                "share/man/man1/inkrig-batch.1.gz",
                                "share/man/man1/inkrig-retarget.1.gz",
                                "share/man/man1/inkrig-studio.1.gz",
                                "share/applications/inkrig-studio.desktop",
                                "share/mime/packages/inkrig.xml",
                                "share/icons/hicolor/scalable/apps/inkrig.svg"};
        for (const QString& file : files)
            QVERIFY2(QFileInfo(installed(file)).isFile(), qPrintable(file));
        for (int size : {16, 24, 32, 48, 64, 128, 256}) {
            const QImage icon(
                installed(QString("share/icons/hicolor/%1x%1/apps/inkrig.png").arg(size)));
            QCOMPARE(icon.size(), QSize(size, size));
            QVERIFY(icon.hasAlphaChannel());
        }
        // Nothing of the build or the tests is installed.
        QVERIFY(!QFileInfo::exists(installed("bin/inkrig-bench")));
        QVERIFY(QDir(installed("bin")).entryList(QDir::Files).size() == 2);
    }

    // The programs need no library from the build tree, and their RUNPATH is relative to them.
    void programsLinkNothingFromTheBuild() {
        for (const QString& file : QStringList{"bin/inkrig", "bin/inkrig-studio",
                                               "lib/inkrig/plugins/libinkrig_bvh_plugin.so"}) {
            const Run ldd = run("ldd", {installed(file)});
            QCOMPARE(ldd.exitCode, 0);
            QVERIFY2(!ldd.out.contains("not found"), qPrintable(ldd.out));
            QVERIFY2(!ldd.out.contains(INKRIG_BINARY_DIR), qPrintable(ldd.out));
            const Run dynamic = run("readelf", {"-d", installed(file)});
            QCOMPARE(dynamic.exitCode, 0);
            for (const QString& line : dynamic.out.split('\n'))
                if (line.contains("(RUNPATH)") || line.contains("(RPATH)"))
                    QVERIFY2(line.contains("[$ORIGIN/../lib]"), qPrintable(line));
        }
    }

    void versionNamesTheInstalledPlugin() {
        const Run version = run(installed("bin/inkrig"), {"--version"});
        QCOMPARE(version.exitCode, 0);
        QVERIFY2(version.out.startsWith("inkrig " INKRIG_VERSION "\n"), qPrintable(version.out));
        QVERIFY2(version.out.contains(QRegularExpression("libraries: Qt 6\\.\\S+, CGAL 5\\.\\S+, "
                                                         "Eigen 3\\.\\S+, Clipper \\d")),
                 qPrintable(version.out));
        const QString plugin =
            QFileInfo(installed("lib/inkrig/plugins/libinkrig_bvh_plugin.so")).canonicalFilePath();
        QVERIFY2(version.out.contains("plugin: " + plugin + "\n"), qPrintable(version.out));
        QCOMPARE(version.out.count("plugin: "), 1);  // not the build tree's as well
    }

    void retargetsAnInstalledSketchOntoTheInstalledWalk() {
        const QString glb = m_dir.filePath("doll-walk.glb");
        const Run retarget =
            run(installed("bin/inkrig"), {"retarget", installed("share/inkrig/sketches/doll.json"),
                                          installed("share/inkrig/motions/walk.bvh"), "-o", glb});
        QVERIFY2(retarget.exitCode == 0, qPrintable(retarget.err));
        QVERIFY2(!retarget.err.contains("plugin"), qPrintable(retarget.err));
        QVERIFY2(retarget.out.contains("121 frames"), qPrintable(retarget.out));
        QVERIFY(QFileInfo(glb).size() > 10000);
    }

    // The studio's --screenshot without a display (offscreen): it starts, opens the installed
    // sketch and writes the picture (the 3D view needs a display; the rest works).
    void studioTakesAScreenshotOffscreen() {
        const QString png = m_dir.filePath("studio.png");
        const Run studio = run(installed("bin/inkrig-studio"),
                               {"--screenshot", png, "--size", "800x600", "--whole-window",
                                installed("share/inkrig/sketches/doll.json")},
                               {"QT_QPA_PLATFORM=offscreen"});
        QVERIFY2(studio.exitCode == 0, qPrintable(studio.err));
        QVERIFY2(studio.out.contains("wrote " + png), qPrintable(studio.out));
        QVERIFY2(!studio.err.contains("lugins not loaded") && !studio.err.contains("no motion"),
                 qPrintable(studio.err));
        const QImage picture(png);
        QCOMPARE(picture.width(), 800);  // the docks may make the window a little taller
        QVERIFY(picture.height() >= 600);
        const Run version =
            run(installed("bin/inkrig-studio"), {"--version"}, {"QT_QPA_PLATFORM=offscreen"});
        QVERIFY2(version.out.contains(INKRIG_VERSION), qPrintable(version.out + version.err));
    }

    void desktopEntryAndMimeTypeAreValid() {
        const Run desktop =
            run("desktop-file-validate", {installed("share/applications/inkrig-studio.desktop")});
        QVERIFY2(desktop.exitCode == 0, qPrintable(desktop.out + desktop.err));
        // The MIME database built from the installed package file knows .inkrig projects.
        const Run mime = run("update-mime-database", {installed("share/mime")});
        QVERIFY2(mime.exitCode == 0, qPrintable(mime.err));
        QFile type(installed("share/mime/application/x-inkrig-project.xml"));
        QVERIFY(type.open(QIODevice::ReadOnly));
        QVERIFY(type.readAll().contains("*.inkrig"));
    }

    void manPagesComeFromTheHelp() {
        for (const QString& page : QStringList{"inkrig", "inkrig-batch", "inkrig-studio"}) {
            const Run text = run("gzip", {"-dc", installed("share/man/man1/" + page + ".1.gz")});
            QCOMPARE(text.exitCode, 0);
            QVERIFY2(text.out.contains(".TH " + page.toUpper() + " \"1\""), qPrintable(text.out));
            QVERIFY2(text.out.contains(INKRIG_VERSION), qPrintable(page));
        }
        const Run batch = run("gzip", {"-dc", installed("share/man/man1/inkrig-batch.1.gz")});
        QVERIFY2(batch.out.contains("jobs"), qPrintable(batch.out));
        const Run main = run("gzip", {"-dc", installed("share/man/man1/inkrig.1.gz")});
        QVERIFY2(main.out.contains("retarget"), qPrintable(main.out));
        QVERIFY2(main.out.contains("inkrig-batch(1)"), qPrintable(main.out));
    }
};

QTEST_GUILESS_MAIN(TestInstallPrefix)
#include "tst_prefix.moc"
