#include <QtTest>

#include <QJsonDocument>
#include <QProcess>
#include <QRegularExpression>

#include <csignal>

#include <linux/capability.h>
#include <sys/prctl.h>
#include <unistd.h>

// `inkrig batch` as a pipeline runs it: many files on several threads, bad files reported
// while the rest are written, an output folder that cannot be made, and interruptions.
class TestBatch : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

    struct Run {
        int exitCode = -1;
        QString out, err;
    };
    // `withoutFileOverride`: the process cannot read files its mode forbids, even as root (it
    // loses CAP_DAC_OVERRIDE and CAP_DAC_READ_SEARCH), so that an unreadable file is unreadable.
    static Run inkrig(const QStringList& arguments, bool withoutFileOverride = false) {
        QProcess process;
        if (withoutFileOverride)
            process.setChildProcessModifier([] {
                prctl(PR_CAPBSET_DROP, CAP_DAC_OVERRIDE, 0, 0, 0);
                prctl(PR_CAPBSET_DROP, CAP_DAC_READ_SEARCH, 0, 0, 0);
            });
        process.start(INKRIG_CLI_PATH, arguments);
        if (!process.waitForFinished(300000))
            qFatal("inkrig did not finish");
        return {process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
                QString::fromUtf8(process.readAllStandardError())};
    }
    QString folder(const QString& name) {
        const QString path = m_dir.filePath(name);
        QDir().mkpath(path);
        return path;
    }
    static void write(const QString& path, const QByteArray& content) {
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly))
            qFatal("cannot write test file");
        file.write(content);
    }
    static QString sample(const QString& name) {
        return QString(INKRIG_RESOURCES_DIR) + "/sketches/" + name;
    }
    static void copySample(const QString& name, const QString& to) {
        if (!QFile::copy(sample(name), to))
            qFatal("cannot copy a sample");
    }
    // A complete binary glTF: the header's magic and version, its length the file's, and the
    // JSON chunk whole.
    static bool isCompleteGlb(const QString& path) {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            return false;
        const QByteArray bytes = file.readAll();
        if (bytes.size() < 20 || !bytes.startsWith("glTF"))
            return false;
        const auto word = [&](int at) {
            return quint32(quint8(bytes[at])) | quint32(quint8(bytes[at + 1])) << 8 |
                   quint32(quint8(bytes[at + 2])) << 16 | quint32(quint8(bytes[at + 3])) << 24;
        };
        if (word(4) != 2 || word(8) != quint32(bytes.size()))
            return false;
        const quint32 jsonLength = word(12);
        if (20 + qint64(jsonLength) > bytes.size())
            return false;
        return !QJsonDocument::fromJson(bytes.mid(20, int(jsonLength))).isNull();
    }
    // The table row of a file: "<file>  <result> ...".
    static QString row(const QString& out, const QString& file) {
        for (const QString& line : out.split('\n'))
            if (line.startsWith(file + " "))
                return line.simplified();
        return {};
    }

private slots:
    void rigsEveryFileOfAFolder() {
        const QString in = folder("corpus");
        for (const QString& name :
             QStringList{"doll.json", "sea_star.json", "egg.json", "robot.json"})
            copySample(name, in + "/" + name);
        // An SVG and a traced image from the real shapes, when they are there.
        const QString shapes = QString(INKRIG_SHARED_DATA_DIR) + "/shapes";
        QFile::copy(shapes + "/fontawesome_spider.svg", in + "/spider.svg");
        QFile::copy(shapes + "/mpeg7_octopus-1.gif", in + "/octopus.gif");
        const int files = int(QDir(in).entryList(QDir::Files).size());
        const QString out = m_dir.filePath("corpus-out/deeper");  // made, parents too
        const Run run = inkrig({"batch", in, "-o", out, "--jobs", "2", "--demo-motion"});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err + run.out));
        QVERIFY2(run.out.contains(QString("%1 files: %1 written, 0 failed").arg(files)),
                 qPrintable(run.out));
        QVERIFY2(run.out.contains("on 2 threads"), qPrintable(run.out));
        const QStringList written = QDir(out).entryList(QDir::Files);
        QCOMPARE(written.size(), files);
        for (const QString& name : written) {
            QVERIFY2(name.endsWith(".glb"), qPrintable(name));
            QVERIFY2(isCompleteGlb(out + "/" + name), qPrintable(name));
        }
        // The table: one row a file, its counts and its output.
        const QString doll = row(run.out, in + "/doll.json");
        QVERIFY2(doll.startsWith(in + "/doll.json ok 1 "), qPrintable(run.out));
        QVERIFY2(doll.endsWith(out + "/doll.glb"), qPrintable(doll));
        QVERIFY2(doll.contains(" 121 "), qPrintable(doll));  // the demo clip's frames
        QVERIFY2(row(run.out, in + "/robot.json").contains(" ok "), qPrintable(run.out));
        // Piped: no progress line.
        QVERIFY2(!run.err.contains('\r'), qPrintable(run.err));
    }

    void badFilesAreListedAndTheOthersWritten() {
        const QString in = folder("mixed");
        copySample("doll.json", in + "/doll.json");
        copySample("hand.json", in + "/hand.json");
        write(in + "/empty.json", "");
        write(in + "/garbage.json", "\x01\x02garbage{{{");
        write(in + "/notes.json", "{\"name\": \"not an outline\"}");
        write(in + "/bowtie.json", "{\"outlines\": [[[0,0],[100,100],[100,0],[0,100]]]}");
        write(in + "/text.png", "this is not a picture\n");
        write(in + "/locked.json", "{\"outlines\": [[[0,0],[10,0],[0,10]]]}");
        QFile::setPermissions(in + "/locked.json", QFileDevice::Permissions());
        write(in + "/README.txt", "the drawings of the mixed folder\n");
        const QString out = m_dir.filePath("mixed-out");
        const QString missing = m_dir.filePath("missing.svg");
        const Run run = inkrig({"batch", in, missing, "-o", out, "--jobs", "2"}, true);
        QCOMPARE(run.exitCode, 2);
        // The good ones are written whatever failed beside them.
        QCOMPARE(QDir(out).entryList(QDir::Files), (QStringList{"doll.glb", "hand.glb"}));
        QVERIFY(isCompleteGlb(out + "/doll.glb") && isCompleteGlb(out + "/hand.glb"));
        QVERIFY2(run.out.contains("9 files: 2 written, 7 failed; 1 skipped"), qPrintable(run.out));
        // Each bad one has its row with its error, and its message on stderr.
        const QList<QPair<QString, QString>> expected{
            {in + "/empty.json", "(empty-input)"}, {in + "/garbage.json", "(parse-error)"},
            {in + "/notes.json", "(parse-error)"}, {in + "/bowtie.json", "crosses itself"},
            {in + "/text.png", "(parse-error)"},   {in + "/locked.json", "(file-unreadable)"},
            {missing, "(file-not-found)"}};
        for (const auto& [file, error] : expected) {
            const QString line = row(run.out, file);
            QVERIFY2(line.startsWith(file + " failed "), qPrintable(file + "\n" + run.out));
            QVERIFY2(line.contains(error), qPrintable(line));
            QVERIFY2(run.err.contains("inkrig: error: " + file + ": "), qPrintable(run.err));
        }
        QVERIFY2(row(run.out, in + "/README.txt").contains("skipped not an outline"),
                 qPrintable(run.out));
    }

    void outputFolderThatCannotBeMadeExitsOneBeforeAnyWork() {
        const QString blocker = m_dir.filePath("a-file");
        write(blocker, "a file where the folder should go\n");
        const Run run = inkrig({"batch", sample("doll.json"), "-o", blocker + "/out"});
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.err.contains("cannot create the output folder '" + blocker + "/out'"),
                 qPrintable(run.err));
        QVERIFY2(run.out.isEmpty(), qPrintable(run.out));  // no table: nothing was tried
        // A file as the output folder.
        const Run onFile = inkrig({"batch", sample("doll.json"), "-o", blocker});
        QCOMPARE(onFile.exitCode, 1);
        QVERIFY(onFile.err.contains("cannot create the output folder"));
    }

    void usageErrors_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("message");
        const QString doll = sample("doll.json");
        QTest::newRow("no inputs") << QStringList{"-o", "out"} << "give the folders or files";
        QTest::newRow("no output") << QStringList{doll} << "missing the output folder";
        QTest::newRow("jobs 0") << QStringList{doll, "-o", "out", "--jobs", "0"}
                                << "--jobs needs a whole number";
        QTest::newRow("jobs x") << QStringList{doll, "-o", "out", "-j", "x"}
                                << "--jobs needs a whole number";
        QTest::newRow("two motions")
            << QStringList{doll, "-o", "out", "--motion", "a.bvh", "--demo-motion"} << "not both";
        QTest::newRow("bad mode") << QStringList{doll, "-o", "out", "--mode", "flat"}
                                  << "unknown --mode";
        QTest::newRow("bad view") << QStringList{doll, "-o", "out", "--view", "top"}
                                  << "--view is auto, front or side";
    }
    void usageErrors() {
        QFETCH(QStringList, arguments);
        QFETCH(QString, message);
        const Run run = inkrig(QStringList{"batch"} + arguments);
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains(message), qPrintable(run.err));
        QVERIFY(!QFileInfo::exists("out"));
    }

    void folderWithNothingToRigExitsTwo() {
        const QString in = folder("nothing");
        write(in + "/notes.txt", "no drawings here\n");
        const Run run = inkrig({"batch", in, "-o", m_dir.filePath("nothing-out")});
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains("no outline files, SVGs, images or projects"),
                 qPrintable(run.err));
        QVERIFY(!QFileInfo::exists(m_dir.filePath("nothing-out")));
    }

    void badMotionClipStopsBeforeAnyWork() {
        const QString clip = m_dir.filePath("broken.bvh");
        write(clip, "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n}\n");
        const QString out = m_dir.filePath("broken-clip-out");
        const Run run = inkrig({"batch", sample("doll.json"), "-o", out, "--motion", clip});
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains("broken.bvh: line 5"), qPrintable(run.err));
        QVERIFY(!QFileInfo::exists(out));  // not even the folder is made
    }

    // The same clip onto several drawings at once, and names that collide.
    void retargetsAClipOntoEach() {
        const QString a = folder("motion-a"), b = folder("motion-b");
        copySample("doll.json", a + "/doll.json");
        copySample("doll.json", b + "/doll.json");
        copySample("deer.json", a + "/deer.json");
        const QString out = m_dir.filePath("motion-out");
        const Run run = inkrig({"batch", a, b, "-o", out, "--motion",
                                QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh"});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err + run.out));
        QCOMPARE(QDir(out).entryList(QDir::Files),
                 (QStringList{"deer.glb", "doll-2.glb", "doll.glb"}));
        for (const QString& name : QDir(out).entryList(QDir::Files))
            QVERIFY(isCompleteGlb(out + "/" + name));
        QVERIFY2(row(run.out, a + "/doll.json").contains(" 121 "), qPrintable(run.out));
        QVERIFY2(row(run.out, b + "/doll.json").endsWith(out + "/doll-2.glb"), qPrintable(run.out));
        // The same file named twice is rigged once.
        const Run twice =
            inkrig({"batch", a + "/doll.json", a + "/doll.json", "-o", m_dir.filePath("once")});
        QVERIFY2(twice.out.contains("1 file: 1 written"), qPrintable(twice.out));
    }

    // Ctrl+C: the files in progress are finished, no more start, nothing is half-written, and
    // the table says which were not done; a second Ctrl+C stops at once, still leaving only
    // whole files.
    void interruptedRunLeavesNothingHalfWritten_data() {
        QTest::addColumn<int>("interrupts");
        QTest::newRow("Ctrl+C") << 1;
        QTest::newRow("Ctrl+C twice") << 2;
    }
    void interruptedRunLeavesNothingHalfWritten() {
        QFETCH(int, interrupts);
        const QString in = folder(QString("many-%1").arg(interrupts));
        const int files = 80;
        for (int i = 0; i < files; ++i)
            copySample("lobster.json", in + QString("/lobster-%1.json").arg(i, 2, 10, QChar('0')));
        const QString out = m_dir.filePath(QString("many-%1-out").arg(interrupts));
        QProcess process;
        process.start(INKRIG_CLI_PATH, {"batch", in, "-o", out, "--jobs", "2"});
        QVERIFY(process.waitForStarted());
        QElapsedTimer waited;
        waited.start();
        while (QDir(out).entryList({"*.glb"}, QDir::Files).size() < 2 && waited.elapsed() < 60000)
            QTest::qWait(10);
        QVERIFY2(process.state() == QProcess::Running, "the batch ended before the interrupt");
        for (int k = 0; k < interrupts; ++k) {
            ::kill(pid_t(process.processId()), SIGINT);
            QTest::qWait(5);
        }
        // The batch may have finished already, during the waits between the interrupts, and
        // waitForFinished() returns false for a process that has.
        QVERIFY(process.state() == QProcess::NotRunning || process.waitForFinished(120000));
        const QString stdoutText = QString::fromUtf8(process.readAllStandardOutput());
        const QString stderrText = QString::fromUtf8(process.readAllStandardError());
        QCOMPARE(process.exitStatus(), QProcess::NormalExit);
        QCOMPARE(process.exitCode(), 130);
        QVERIFY2(stderrText.contains("interrupted"), qPrintable(stderrText));
        // Only whole .glb files: no temporary file left, none cut short.
        const QStringList left = QDir(out).entryList(QDir::Files | QDir::Hidden);
        QVERIFY(!left.isEmpty());
        QVERIFY2(left.size() < files, "every file was written: the interrupt came too late");
        for (const QString& name : left) {
            QVERIFY2(name.endsWith(".glb"), qPrintable(name));
            QVERIFY2(isCompleteGlb(out + "/" + name), qPrintable(name));
        }
        // The table lists every file: the written ones ok, the others not done.
        QVERIFY2(stdoutText.contains(QString("%1 files: %2 written, 0 failed, %3 not done")
                                         .arg(files)
                                         .arg(left.size())
                                         .arg(files - left.size())),
                 qPrintable(stdoutText));
        QVERIFY2(stdoutText.contains("interrupted: nothing written"), qPrintable(stdoutText));
    }

    // On a terminal a progress line counts the files and the failures and says the time left;
    // it is erased before the table.
    void progressLineOnATerminal() {
        const QString in = folder("terminal");
        for (int i = 0; i < 24; ++i)
            copySample("lobster.json", in + QString("/lobster-%1.json").arg(i));
        write(in + "/bad.json", "{}");
        const QString out = m_dir.filePath("terminal-out");
        QProcess terminal;
        terminal.start(
            "script",
            {"-qec",
             QString("'%1' batch '%2' -o '%3' --jobs 2 --spacing 2").arg(INKRIG_CLI_PATH, in, out),
             "/dev/null"});
        QVERIFY2(terminal.waitForStarted(), "script(1) (util-linux) is missing");
        QVERIFY(terminal.waitForFinished(300000));
        const QString shown = QString::fromUtf8(terminal.readAllStandardOutput());
        QCOMPARE(terminal.exitCode(), 2);
        QVERIFY2(shown.contains(QRegularExpression(
                     "inkrig: batch: \\d+ of 25 files done, [01] failed, [0-9.]+ s, about \\d+ s "
                     "left")),
                 qPrintable(shown));
        const QString last = shown.mid(shown.lastIndexOf("\033[K"));
        QVERIFY2(!last.contains("files done"), qPrintable(last));
        QVERIFY(shown.contains("25 files: 24 written, 1 failed"));
    }
};

QTEST_GUILESS_MAIN(TestBatch)
#include "tst_batch.moc"
