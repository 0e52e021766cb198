#include <QtTest>

#include <QProcess>

#include <unistd.h>

// The Debian package CPack writes: its name, its files, its dependencies (found by
// dpkg-shlibdeps from what the programs link), and, as root in CI, that apt installs it, the
// installed tool runs, and apt removes it again.
class TestDebPackage : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_package;

    struct Run {
        int exitCode = -1;
        QString out, err;
    };
    static Run run(const QString& program, const QStringList& arguments, const QString& folder = {},
                   int timeoutMs = 600000) {
        QProcess process;
        if (!folder.isEmpty())
            process.setWorkingDirectory(folder);
        process.start(program, arguments);
        if (!process.waitForFinished(timeoutMs))
            qFatal("%s did not finish", qPrintable(program));
        return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
                QString::fromUtf8(process.readAllStandardOutput()),
                QString::fromUtf8(process.readAllStandardError())};
    }
    static QString field(const QString& info, const QString& name) {
        for (const QString& line : info.split('\n'))
            if (line.trimmed().startsWith(name + ": "))
                return line.trimmed().mid(name.size() + 2);
        return {};
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        const Run cpack =
            run(CPACK_COMMAND, {"-G", "DEB", "--config", INKRIG_CPACK_CONFIG, "-B", m_dir.path()});
        QVERIFY2(cpack.exitCode == 0, qPrintable(cpack.out + cpack.err));
        m_package = m_dir.filePath("inkrig_" INKRIG_VERSION "_amd64.deb");
        QVERIFY2(QFileInfo(m_package).isFile(), qPrintable(cpack.out));
        qInfo("%s: %lld bytes", qPrintable(QFileInfo(m_package).fileName()),
              QFileInfo(m_package).size());
    }

    void controlFieldsAndDependencies() {
        const Run info = run("dpkg-deb", {"--info", m_package});
        QCOMPARE(info.exitCode, 0);
        QCOMPARE(field(info.out, "Package"), QString("inkrig"));
        QCOMPARE(field(info.out, "Version"), QString(INKRIG_VERSION));
        QCOMPARE(field(info.out, "Architecture"), QString("amd64"));
        QCOMPARE(field(info.out, "Section"), QString("graphics"));
        const QString depends = field(info.out, "Depends");
        qInfo("Depends: %s", qPrintable(depends));
        // What the programs link, as dpkg-shlibdeps found it (with versions), not a hand list.
        for (const QString package :
             {"libc6 (>=", "libstdc++6 (>=", "libqt6core6 (>=", "libqt6gui6 (>=",
              "libqt6widgets6 (>=", "libqt6svg6 (>=", "libvtk9.1 (>=", "libx11-6"})
            QVERIFY2(depends.contains(package), qPrintable(package + " not in " + depends));
    }

    void containsTheInstalledTree() {
        const Run contents = run("dpkg-deb", {"--contents", m_package});
        QCOMPARE(contents.exitCode, 0);
        QStringList paths;
        for (const QString& line : contents.out.split('\n', Qt::SkipEmptyParts))
            paths << line.section(' ', -1);  // the path is the last field
        for (const QString path :
             {"./usr/bin/inkrig", "./usr/bin/inkrig-studio",
              "./usr/lib/inkrig/plugins/libinkrig_bvh_plugin.so",
              "./usr/share/inkrig/sketches/doll.json", "./usr/share/inkrig/motions/walk.bvh",
              "./usr/share/doc/inkrig/README.md", "./usr/share/man/man1/inkrig.1.gz",
              "./usr/share/man/man1/inkrig-batch.1.gz",
              "./usr/share/applications/inkrig-studio.desktop",
              "./usr/share/mime/packages/inkrig.xml",
              "./usr/share/icons/hicolor/scalable/apps/inkrig.svg",
              "./usr/share/icons/hicolor/48x48/apps/inkrig.png"})
            QVERIFY2(paths.contains(path), qPrintable(path + " is not in the package"));
        for (const QString& path : paths)
            QVERIFY2(path == "./" || path.startsWith("./usr/"), qPrintable(path));
    }

    void aptInstallsRunsAndRemovesIt() {
        if (geteuid() != 0 || qEnvironmentVariable("CI") != "true")
            QSKIP("installs into the system only as root in CI (CI=true)");
        // Another apt may hold the lock for a while (a setup run): wait for it.
        const QStringList lock{"-o", "DPkg::Lock::Timeout=300"};
        const Run install = run("apt-get",
                                lock + QStringList{"install", "-y", "--no-install-recommends",
                                                   "./" + QFileInfo(m_package).fileName()},
                                m_dir.path());
        QVERIFY2(install.exitCode == 0, qPrintable(install.out + install.err));
        const Run version = run("/usr/bin/inkrig", {"--version"});
        const Run remove = run("apt-get", lock + QStringList{"remove", "-y", "inkrig"});
        QVERIFY2(version.exitCode == 0, qPrintable(version.err));
        QVERIFY2(version.out.startsWith("inkrig " INKRIG_VERSION "\n"), qPrintable(version.out));
        QVERIFY2(version.out.contains("plugin: /usr/lib/inkrig/plugins/libinkrig_bvh_plugin.so"),
                 qPrintable(version.out));
        QVERIFY2(remove.exitCode == 0, qPrintable(remove.out + remove.err));
        QVERIFY(!QFileInfo::exists("/usr/bin/inkrig"));
    }
};

QTEST_GUILESS_MAIN(TestDebPackage)
#include "tst_deb.moc"
