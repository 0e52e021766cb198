#include <QtTest>

#include <QElapsedTimer>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>

#include <cmath>
#include <csignal>

#include <sys/resource.h>

// The command line as a user runs it: exit codes, messages, and files written or not.
class TestCli : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

    struct Run {
        int exitCode = -1;
        QString out, err;
    };
    // `fileSizeLimit` > 0: no file the command writes may grow past that many bytes, as on a
    // nearly full disk (a write past it fails with EFBIG after a short write, as ENOSPC does).
    static Run inkrig(const QStringList& arguments, rlim_t fileSizeLimit = 0) {
        QProcess process;
        if (fileSizeLimit > 0)
            process.setChildProcessModifier([fileSizeLimit] {
                std::signal(SIGXFSZ, SIG_IGN);
                const rlimit limit{fileSizeLimit, fileSizeLimit};
                setrlimit(RLIMIT_FSIZE, &limit);
            });
        process.start(INKRIG_CLI_PATH, arguments);
        // Ten minutes: a sanitizer build (scripts/sanitize) runs the tool ten times slower.
        if (!process.waitForFinished(600000))
            qFatal("inkrig did not finish");
        return {process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
                QString::fromUtf8(process.readAllStandardError())};
    }
    QString write(const QString& name, const QByteArray& content) {
        const QString path = m_dir.filePath(name);
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly))
            qFatal("cannot write test file");
        file.write(content);
        return path;
    }
    static QString sample(const QString& name) {
        return QString(INKRIG_RESOURCES_DIR) + "/sketches/" + name;
    }

private slots:
    void meshesABundledSample_data() {
        QTest::addColumn<QString>("output");
        QTest::addColumn<QStringList>("options");
        QTest::newRow("obj smooth") << "doll.obj" << QStringList{};
        QTest::newRow("glb teddy") << "doll.glb" << QStringList{"--mode", "teddy"};
        QTest::newRow("stl spacing") << "doll.stl" << QStringList{"--spacing", "10"};
    }
    void meshesABundledSample() {
        QFETCH(QString, output);
        QFETCH(QStringList, options);
        const QString path = m_dir.filePath(output);
        const Run run = inkrig(QStringList{"mesh", sample("doll.json"), "-o", path} + options);
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QVERIFY(run.out.contains("contour samples"));
        QVERIFY(run.out.contains("vertices"));
        QVERIFY(run.out.contains("triangles"));
        QVERIFY(run.out.contains(" ms"));
        QVERIFY(QFileInfo(path).size() > 1000);
    }

    void selfCrossingStrokeIsRejectedAndNothingIsWritten() {
        const QString input =
            write("eight.json", "{\"outlines\": [[[0,0],[100,100],[100,0],[0,100]]]}");
        const QString output = m_dir.filePath("eight.obj");
        const Run run = inkrig({"mesh", input, "-o", output});
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains("crosses itself near (50, 50)"), qPrintable(run.err));
        QVERIFY(!QFile::exists(output));
    }

    void failureLeavesAnExistingFileAlone() {
        const QString output = write("existing.obj", "precious");
        const QString input = write("line.json", "{\"outlines\": [[[0,0],[10,10],[20,20]]]}");
        const Run run = inkrig({"mesh", input, "-o", output});
        QCOMPARE(run.exitCode, 2);
        QVERIFY(run.err.contains("no area"));
        QFile file(output);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), QByteArray("precious"));
    }

    void badInputsExitWithTwo_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("message");
        QTest::newRow("missing file") << "" << QByteArray() << "file-not-found";
        QTest::newRow("empty file") << "empty.json" << QByteArray() << "empty";
        QTest::newRow("garbage") << "garbage.json" << QByteArray("\x01\x02garbage{{{")
                                 << "parse-error";
        QTest::newRow("too few points")
            << "two.json" << QByteArray("{\"outlines\": [[[0,0],[1,1]]]}") << "too-few-points";
        QByteArray squares = "{\"outlines\": [";
        for (int i = 0; i < 1001; ++i)
            squares += QByteArray(i ? "," : "") + "[[" + QByteArray::number(30 * i) + ",0],[" +
                       QByteArray::number(30 * i + 10) + ",0],[" + QByteArray::number(30 * i + 10) +
                       ",10],[" + QByteArray::number(30 * i) + ",10]]";
        QTest::newRow("1001 separate shapes") << "squares.json" << squares + "]}"
                                              << "1001 separate shapes; Inkrig builds at most 1000";
        QTest::newRow("coordinate 1e300")
            << "far.json" << QByteArray("{\"outlines\": [[[0,0],[1e300,0],[0,1e300]]]}")
            << "coordinates are at most";
    }
    void badInputsExitWithTwo() {
        QFETCH(QString, file);
        QFETCH(QByteArray, content);
        QFETCH(QString, message);
        const QString input =
            file.isEmpty() ? m_dir.filePath("does-not-exist.json") : write(file, content);
        const QString output = m_dir.filePath("bad.obj");
        const Run run = inkrig({"mesh", input, "-o", output});
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains(message), qPrintable(run.err));
        QVERIFY(!QFile::exists(output));
    }

    void imageWithoutFigureIsRejected() {
        QImage image(64, 64, QImage::Format_RGB32);
        image.fill(Qt::white);
        const QString input = m_dir.filePath("blank.png");
        QVERIFY(image.save(input));
        const Run run = inkrig({"mesh", input, "-o", m_dir.filePath("blank.obj")});
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains("no-foreground"), qPrintable(run.err));
    }

    void usageErrorsExitWithTwo_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::newRow("nothing") << QStringList{};
        QTest::newRow("unknown command") << QStringList{"frobnicate"};
        QTest::newRow("no output") << QStringList{"mesh", sample("egg.json")};
        QTest::newRow("bad extension") << QStringList{"mesh", sample("egg.json"), "-o", "x.fbx"};
        QTest::newRow("bad mode") << QStringList{"mesh",  sample("egg.json"), "-o",
                                                 "x.obj", "--mode",           "puffy"};
        QTest::newRow("bad spacing")
            << QStringList{"mesh", sample("egg.json"), "-o", "x.obj", "--spacing", "-3"};
    }
    void usageErrorsExitWithTwo() {
        QFETCH(QStringList, arguments);
        const Run run = inkrig(arguments);
        QCOMPARE(run.exitCode, 2);
        QVERIFY(!run.err.isEmpty());
    }

    void rigsABundledSample() {
        const QString glb = m_dir.filePath("hand.glb");
        const QString report = m_dir.filePath("hand.json");
        const Run run = inkrig({"rig", sample("hand.json"), "-o", glb, "--demo-motion", "--report",
                                report, "--weights", "paper", "--sensitivity", "1.5"});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QVERIFY(run.out.contains("joints"));
        QVERIFY(run.out.contains("animation"));
        QVERIFY(QFileInfo(glb).size() > 10000);
        QFile file(report);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
        QCOMPARE(json["format"].toString(), QString("inkrig-rig-report"));
        QCOMPARE(json["version"].toInt(), 1);
        const QJsonObject shape = json["shapes"].toArray().first().toObject();
        QCOMPARE(shape["root"].toString(), QString("root"));
        const QJsonArray joints = shape["joints"].toArray();
        QVERIFY(joints.size() >= 6);  // a root and five fingers at least
        QStringList names;
        for (const QJsonValue& j : joints) {
            const QJsonObject joint = j.toObject();
            names << joint["name"].toString();
            QVERIFY(joint["position"].toArray().size() == 3);
            QVERIFY(joint["type"].toString() == "hinge" || joint["type"].toString() == "ball");
            if (joint["name"] != "root")
                QVERIFY(names.contains(joint["parent"].toString()));
        }
        QVERIFY(!shape["bones"].toArray().isEmpty());
    }

    void rigRefusesBadInputAndWritesNothing() {
        const QString input =
            write("bowtie.json", "{\"outlines\": [[[0,0],[100,100],[100,0],[0,100]]]}");
        const QString glb = m_dir.filePath("bowtie.glb");
        const QString report = m_dir.filePath("bowtie-report.json");
        const Run run = inkrig({"rig", input, "-o", glb, "--report", report});
        QCOMPARE(run.exitCode, 2);
        QVERIFY(run.err.contains("crosses itself"));
        QVERIFY(!QFile::exists(glb));
        QVERIFY(!QFile::exists(report));
    }

    void rigUsageErrors_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::newRow("not glb") << QStringList{"rig", sample("egg.json"), "-o", "x.obj"};
        QTest::newRow("bad weights")
            << QStringList{"rig", sample("egg.json"), "-o", "x.glb", "--weights", "heavy"};
        QTest::newRow("bad sensitivity")
            << QStringList{"rig", sample("egg.json"), "-o", "x.glb", "--sensitivity", "0"};
    }
    void rigUsageErrors() {
        QFETCH(QStringList, arguments);
        const Run run = inkrig(arguments);
        QCOMPARE(run.exitCode, 2);
        QVERIFY(!run.err.isEmpty());
        QVERIFY(!QFile::exists("x.glb"));
    }

    // The project fuzzer's input that ran for minutes: a doll stroke with two points pulled out
    // 500 times its size, a shape of 941 000 vertices before its long inner edges were split,
    // 1 434 700 with them (the split stops at half as many points again), 942 272 since the
    // samples of rays that run side by side are merged. Its mirror test, its
    // parts' thickness and frames and its bones' paths were quadratic; now it is described in
    // 2 s here (the minute is a generous bound for a loaded machine and the sanitizer build).
    void projectWithLongSpikesIsDescribedInTime() {
        QElapsedTimer timer;
        timer.start();
        const Run info =
            inkrig({"info", QString(INKRIG_TEST_DATA_DIR) + "/project-with-spikes.inkrig"});
        const qint64 milliseconds = timer.elapsed();
        QVERIFY2(info.exitCode == 0, qPrintable(info.err));
        QVERIFY2(info.out.contains("942272"), qPrintable(info.out));
        QVERIFY2(milliseconds < 60000, qPrintable(QString::number(milliseconds)));
    }

    // The project fuzzer's input that ran out of time: the doll at spacing 4, 1.3 million
    // triangles, its limbs long chains of spine nodes. Each chain's bend search scanned the
    // whole chain per node (80 s under the sanitizers, 1.6 s without); now it bisects (5 s and
    // 0.5 s), finding the same 150 joints.
    void projectOfLongChainsIsDescribedInTime() {
        QElapsedTimer timer;
        timer.start();
        const Run info =
            inkrig({"info", QString(INKRIG_TEST_DATA_DIR) + "/project-of-long-chains.inkrig"});
        const qint64 milliseconds = timer.elapsed();
        QVERIFY2(info.exitCode == 0, qPrintable(info.err));
        QVERIFY2(info.out.contains("150 (145 hinge, 5 ball)"), qPrintable(info.out));
        QVERIFY2(milliseconds < 30000, qPrintable(QString::number(milliseconds)));
    }

    // The mutation campaign's input that ran out of time: an MPEG-7 elephant with a flipped bit
    // and repeated ten times, 4 591 joints over 240 000 vertices. Bone heat would solve a column
    // per joint (minutes, 8 GB); past its budget the shape keeps the falloff weights.
    void drawingOfThousandsOfJointsIsRiggedInTime() {
        QElapsedTimer timer;
        timer.start();
        const Run rig =
            inkrig({"rig", QString(INKRIG_TEST_DATA_DIR) + "/elephant-of-many-joints.gif", "-o",
                    m_dir.filePath("many-joints.glb")});
        const qint64 milliseconds = timer.elapsed();
        QVERIFY2(rig.exitCode == 0, qPrintable(rig.err));
        QVERIFY2(rig.out.contains("4591"), qPrintable(rig.out));
        QVERIFY2(milliseconds < 60000, qPrintable(QString::number(milliseconds)));
    }

    void projectNewInfoExport() {
        const QString project = m_dir.filePath("doll.inkrig");
        const Run made = inkrig(
            {"new", sample("doll.json"), "-o", project, "--demo-motion", "--sensitivity", "1.5"});
        QVERIFY2(made.exitCode == 0, qPrintable(made.err));
        QVERIFY(made.out.contains("joints"));
        QVERIFY(QFileInfo(project).size() > 1000);

        const Run info = inkrig({"info", project, "--json"});
        QVERIFY2(info.exitCode == 0, qPrintable(info.err));
        const QJsonObject facts = QJsonDocument::fromJson(info.out.toUtf8()).object();
        QCOMPARE(facts["formatVersion"].toInt(), 8);
        QCOMPARE(facts["strokes"].toInt(), 1);
        QVERIFY(facts["vertices"].toInt() > 1000);
        QVERIFY(facts["joints"].toInt() >= 6);  // head, arms, legs and the root
        QVERIFY(facts["animationSeconds"].toDouble() > 3.9);
        const Run text = inkrig({"info", project});
        QVERIFY(text.out.contains("format version 8"));

        const QString glb = m_dir.filePath("doll-export.glb");
        const Run exported = inkrig({"export", project, "-o", glb});
        QVERIFY2(exported.exitCode == 0, qPrintable(exported.err));
        QVERIFY(QFileInfo(glb).size() > 10000);
        const QString obj = m_dir.filePath("doll-export.obj");
        QCOMPARE(inkrig({"export", project, "-o", obj}).exitCode, 0);
        QVERIFY(QFileInfo(obj).size() > 10000);
    }

    void projectCommandsRefuseBadInput_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("words");
        const QString corrupt = write("corrupt.inkrig", "{\"format\": \"inkrig-project\", \"vers");
        const QString newer = write(
            "newer.inkrig", "{\"format\": \"inkrig-project\", \"version\": 9, \"strokes\": []}");
        const QString crossing =
            write("crossing.json", "{\"outlines\": [[[0,0],[100,100],[100,0],[0,100]]]}");
        QTest::newRow("new: self-crossing outline")
            << QStringList{"new", crossing, "-o", m_dir.filePath("x.inkrig")} << "crosses itself";
        QTest::newRow("new: not .inkrig")
            << QStringList{"new", sample("doll.json"), "-o", m_dir.filePath("x.glb")} << ".inkrig";
        QTest::newRow("info: truncated file")
            << QStringList{"info", corrupt} << "corrupt.inkrig: line 1";
        QTest::newRow("info: newer format") << QStringList{"info", newer} << "newer Inkrig";
        QTest::newRow("info: no file")
            << QStringList{"info", m_dir.filePath("none.inkrig")} << "no such file";
        QTest::newRow("export: truncated file")
            << QStringList{"export", corrupt, "-o", m_dir.filePath("x.glb")} << "corrupt.inkrig";
        QTest::newRow("export: unknown format")
            << QStringList{"export", corrupt, "-o", m_dir.filePath("x.fbx")} << ".glb, .obj";
        // A clip's timing past its bounds: refused at the field, never baked or exported.
        const QString walk = QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh";
        const QString animated = m_dir.filePath("animated.inkrig");
        const Run made = inkrig({"retarget", sample("doll.json"), walk, "-o", animated});
        QVERIFY2(made.exitCode == 0, qPrintable(made.err));
        QFile file(animated);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray text = file.readAll();
        QVERIFY(text.contains("\"framesPerSecond\": 30, \"length\": 4,"));
        const auto withTiming = [&](const char* name, const char* timing) {
            QByteArray changed = text;
            return write(name, changed.replace("\"framesPerSecond\": 30, \"length\": 4,", timing));
        };
        const QString slow =
            withTiming("slow.inkrig", "\"framesPerSecond\": 1e-300, \"length\": 4,");
        const QString longer =
            withTiming("long.inkrig", "\"framesPerSecond\": 30, \"length\": 1e300,");
        const QString million =
            withTiming("million.inkrig", "\"framesPerSecond\": 1000, \"length\": 501,");
        QTest::newRow("export: fps 1e-300")
            << QStringList{"export", slow, "-o", m_dir.filePath("x.glb")}
            << "animation.framesPerSecond: must be from 1 to 1000, found 1e-300";
        QTest::newRow("info: length 1e300")
            << QStringList{"info", longer} << "animation.length: 1e+300 s at 30 frames a second";
        QTest::newRow("info: 501 000 frames")
            << QStringList{"info", million} << "more than 500 000 frames";
        const QString negativeLimit = QString::fromUtf8(text).replace(
            QRegularExpression("\"hingeLimit\": [^,]*"), "\"hingeLimit\": -1");
        QVERIFY(negativeLimit.contains("\"hingeLimit\": -1,"));
        const QString limits = write("limit.inkrig", negativeLimit.toUtf8());
        QTest::newRow("export: hinge limit -1")
            << QStringList{"export", limits, "-o", m_dir.filePath("x.glb")}
            << "jointTypes.hingeLimit: must be an angle from 0 to π (radians), found -1";
        QTest::newRow("new: spacing 1e-300")
            << QStringList{"new",       sample("doll.json"),
                           "-o",        m_dir.filePath("x.inkrig"),
                           "--spacing", "1e-300"}
            << "spacing 1e-300 would need 2.36e+303 contour samples";
    }
    void projectCommandsRefuseBadInput() {
        QFETCH(QStringList, arguments);
        QFETCH(QString, words);
        const Run run = inkrig(arguments);
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains(words), qPrintable(run.err));
        QVERIFY(!QFile::exists(m_dir.filePath("x.inkrig")));
        QVERIFY(!QFile::exists(m_dir.filePath("x.glb")));
    }

    // The README's showcase: a bundled sketch performs a bundled clip, with no mapping file;
    // the mapping it writes, passed back, gives the same animation.
    void retargetsABundledClip() {
        const QString walk = QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh";
        const QString glb = m_dir.filePath("doll-walk.glb");
        const QString map = m_dir.filePath("walk-map.json");
        const Run run =
            inkrig({"retarget", sample("doll.json"), walk, "-o", glb, "--write-mapping", map});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QVERIFY2(run.out.contains("121 frames, 12 joints moved"), qPrintable(run.out));
        QVERIFY(run.out.contains("root             <- Hips"));
        QVERIFY(run.out.contains("within 30°"));
        QVERIFY(QFileInfo(glb).size() > 10000);
        QVERIFY(QFileInfo(map).size() > 100);
        // Into a project, with the written mapping and in 3D: the keys land on its timeline.
        const QString project = m_dir.filePath("doll-walk.inkrig");
        const Run again = inkrig({"retarget", sample("doll.json"), walk, "-o", project, "--mapping",
                                  map, "--plane", "3d"});
        QVERIFY2(again.exitCode == 0, qPrintable(again.err));
        QVERIFY(again.out.contains("plane 3d"));
        // The walk travels, so the drawing sees it from the side unless told otherwise.
        QVERIFY2(run.out.contains("body side, arms front, legs side"), qPrintable(run.out));
        const Run front = inkrig({"retarget", sample("doll.json"), walk, "-o",
                                  m_dir.filePath("front.glb"), "--view", "front"});
        QVERIFY2(front.exitCode == 0, qPrintable(front.err));
        QVERIFY(front.out.contains("body front, arms front, legs front"));
        const Run info = inkrig({"info", project, "--json"});
        const QJsonObject facts = QJsonDocument::fromJson(info.out.toUtf8()).object();
        QCOMPARE(facts["animationFrames"].toInt(), 121);
    }

    // The body plan and the legs' roles are printed: the lobster, drawn from above, walks on
    // six legs, three a side, front first.
    void retargetPrintsTheBodyPlanAndTheLegs() {
        const Run run = inkrig({"retarget", sample("lobster.json"),
                                QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh", "-o",
                                m_dir.filePath("lobster.glb")});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QVERIFY2(run.out.contains("body plan        many-legged: 6 legs reaching out across a "
                                  "body drawn from above, 3 on its left and 3 on its right"),
                 qPrintable(run.out));
        QVERIFY2(run.out.contains("  legs           left limb_12_joint_1, limb_13_joint_1, "
                                  "limb_1_joint_1; right limb_5_joint_1, limb_4_joint_1, "
                                  "limb_3_joint_1 (front first)"),
                 qPrintable(run.out));
        QVERIFY2(run.out.contains("limb_12_joint_1  <- LeftUpLeg"), qPrintable(run.out));
        QVERIFY2(run.out.contains("limb_13_joint_1  <- RightUpLeg"), qPrintable(run.out));
    }

    // A clip with no chain for a limb (a test file of three joints) retargets what it can and
    // says, limb by limb, which stay at rest.
    void retargetSaysWhichLimbsStayAtRest() {
        const QString clip =
            write("three.bvh",
                  "HIERARCHY\nROOT Base\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition "
                  "Yposition Zposition Zrotation Xrotation Yrotation\n  JOINT End\n"
                  "  {\n    OFFSET 0 0 15\n    CHANNELS 3 Zrotation Xrotation "
                  "Yrotation\n    End Site\n    {\n      OFFSET 0 0 15\n    }\n  }\n"
                  "}\nMOTION\nFrames: 2\nFrame Time: 0.033\n"
                  "0 0 0 0 0 0 0 0 0\n0 0 0 0 10 0 0 5 0\n");
        const Run run =
            inkrig({"retarget", sample("doll.json"), clip, "-o", m_dir.filePath("rest.glb")});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        for (int limb = 1; limb <= 5; ++limb)
            QVERIFY2(run.err.contains(QString("limb_%1_joint_1: stays at rest").arg(limb)),
                     qPrintable(run.err));
    }

    // The deer's pairs swapped by hand: the printed plan says so, the written mapping keeps the
    // roles, and a mapping file that gives only the roles makes the same mapping.
    void legRolesByHandReachTheMapping() {
        const QString walk = QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh";
        const QString map = m_dir.filePath("deer-roles.json");
        const QStringList roles = {
            "--leg-role", "limb_9_joint_1=hind",  "--leg-role", "limb_1_joint_1=hind",
            "--leg-role", "limb_7_joint_3=front", "--leg-role", "limb_8_joint_1=front"};
        const Run byHand =
            inkrig(QStringList{"retarget", sample("deer.json"), walk, "-o",
                               m_dir.filePath("deer-roles.glb"), "--write-mapping", map} +
                   roles);
        QVERIFY2(byHand.exitCode == 0, qPrintable(byHand.err));
        QVERIFY2(byHand.out.contains("by hand: limb_9_joint_1 hind, limb_1_joint_1 hind, "
                                     "limb_7_joint_3 front, limb_8_joint_1 front"),
                 qPrintable(byHand.out));
        // Each pair away from the head (now on the left) first.
        QVERIFY2(byHand.out.contains("legs           front limb_8_joint_1, limb_7_joint_3; hind "
                                     "limb_1_joint_1, limb_9_joint_1"),
                 qPrintable(byHand.out));
        QFile file(map);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QByteArray text = file.readAll();
        QVERIFY(text.contains("{\"joint\": \"limb_7_joint_3\", \"role\": \"front\"}"));
        // Only the roles: the entries emptied.
        const qsizetype entries = text.indexOf("\"mapping\": [");
        QVERIFY(entries > 0);
        text = text.left(entries) + "\"mapping\": []\n}\n";
        const QString rolesOnly = write("roles-only.json", text);
        const Run fromFile = inkrig({"retarget", sample("deer.json"), walk, "-o",
                                     m_dir.filePath("deer-file.glb"), "--mapping", rolesOnly});
        QVERIFY2(fromFile.exitCode == 0, qPrintable(fromFile.err));
        const auto mappingLines = [](const QString& out) {
            const qsizetype from = out.indexOf("mapping  "), to = out.indexOf("retargeted  ");
            return out.mid(from, to - from);
        };
        QCOMPARE(mappingLines(fromFile.out), mappingLines(byHand.out));
        const Run automatic =
            inkrig({"retarget", sample("deer.json"), walk, "-o", m_dir.filePath("deer-auto.glb")});
        QVERIFY(mappingLines(automatic.out) != mappingLines(byHand.out));
    }

    void retargetRefusesBadInput_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("words");
        const QString walk = QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh";
        QFile file(walk);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray text = file.readAll();
        // Cut inside the hierarchy: the reader says where it stopped.
        const QString truncated = write("truncated.bvh", text.left(text.indexOf("LeftLeg")));
        const QString badMap = write("bad-map.json",
                                     "{\"format\": \"inkrig-mapping\", "
                                     "\"version\": 1, \"mapping\": [{}]}");
        const QString out = m_dir.filePath("x.glb");
        QTest::newRow("truncated clip")
            << QStringList{"retarget", sample("doll.json"), truncated, "-o", out} << "line ";
        QTest::newRow("no clip file")
            << QStringList{"retarget", sample("doll.json"), m_dir.filePath("none.bvh"), "-o", out}
            << "none.bvh";
        QTest::newRow("not a motion file")
            << QStringList{"retarget", sample("doll.json"), sample("doll.json"), "-o", out}
            << "doll.json";
        QTest::newRow("bad mapping")
            << QStringList{"retarget", sample("doll.json"), walk, "-o", out, "--mapping", badMap}
            << "mapping[0]";
        QTest::newRow("bad plane")
            << QStringList{"retarget", sample("doll.json"), walk, "-o", out, "--plane", "sideways"}
            << "sketch or 3d";
        QTest::newRow("bad view") << QStringList{"retarget", sample("doll.json"),
                                                 walk,       "-o",
                                                 out,        "--view",
                                                 "top"}
                                  << "auto, front or side";
        QTest::newRow("bad output")
            << QStringList{"retarget", sample("doll.json"), walk, "-o", m_dir.filePath("x.obj")}
            << ".glb or .inkrig";
        QTest::newRow("one file") << QStringList{"retarget", walk, "-o", out} << "got 1";
        // The deer's retarget with these options.
        const auto deer = [&](const QStringList& options) {
            return QStringList{"retarget", sample("deer.json"), walk, "-o", out} + options;
        };
        QTest::newRow("leg role of no joint")
            << deer({"--leg-role", "limb_1_joint_1=front", "--leg-role", "limb_99_joint_1=hind"})
            << "legRoles[1]: there is no joint \"limb_99_joint_1\"";
        QTest::newRow("leg role unknown")
            << deer({"--leg-role", "limb_1_joint_1=up"}) << "joint=front|hind|left|right";
        QTest::newRow("leg roles mixed")
            << deer({"--leg-role", "limb_1_joint_1=front", "--leg-role", "limb_7_joint_3=left"})
            << "legRoles[1]: a leg is front or hind";
        QTest::newRow("leg roles twice")
            << deer({"--leg-role", "limb_1_joint_1=front", "--mapping", badMap}) << "not both";
        // Finite but absurd numbers: refused at their line, not overflowed into a crash or a
        // file of NaNs.
        const auto changed = [&](const char* name, const char* from, const char* to) {
            QByteArray copy = text;
            if (!copy.contains(from))
                qFatal("walk.bvh has no \"%s\"", from);
            return write(name, copy.replace(from, to));
        };
        const QString farOffset =
            changed("far-offset.bvh", "OFFSET 9.0000 -3.0000", "OFFSET 1e200 -3.0000");
        const QString slowFrames =
            changed("slow-frames.bvh", "Frame Time: 0.03333333333333333", "Frame Time: 1e308");
        QTest::newRow("offset 1e200")
            << QStringList{"retarget", sample("doll.json"), farOffset, "-o", out}
            << "is beyond ±10^7 file units";
        QTest::newRow("frame time 1e308")
            << QStringList{"retarget", sample("doll.json"), slowFrames, "-o", out} << "Frame Time";
    }
    void retargetRefusesBadInput() {
        QFETCH(QStringList, arguments);
        QFETCH(QString, words);
        const Run run = inkrig(arguments);
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains(words), qPrintable(run.err));
        QVERIFY(!QFile::exists(m_dir.filePath("x.glb")));
    }

    // A full disk: every kind of output fails with exit 1 and says so, and the good file it
    // would have replaced is still there, whole; no temporary file is left beside it. (The rig
    // report and the mapping file are written after a larger file, so they are tested where
    // they are written: io::write_file_atomically, document::project_file.)
    void fullDiskKeepsTheOldFile_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("output");
        const QString walk = QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh";
        const QString doll = sample("doll.json");
        for (const char* suffix : {"obj", "ply", "stl", "glb"})
            QTest::addRow("mesh .%s", suffix) << QStringList{"mesh", doll, "-o"} << suffix;
        QTest::newRow("rig .glb") << QStringList{"rig", doll, "--demo-motion", "-o"} << "glb";
        QTest::newRow("new .inkrig") << QStringList{"new", doll, "--demo-motion", "-o"} << "inkrig";
        const QString project = m_dir.filePath("full-disk-source.inkrig");
        QCOMPARE(inkrig({"new", doll, "--demo-motion", "-o", project}).exitCode, 0);
        QTest::newRow("export .glb") << QStringList{"export", project, "-o"} << "glb";
        QTest::newRow("export .obj") << QStringList{"export", project, "-o"} << "obj";
        QTest::newRow("retarget .glb") << QStringList{"retarget", doll, walk, "-o"} << "glb";
        QTest::newRow("retarget .inkrig") << QStringList{"retarget", doll, walk, "-o"} << "inkrig";
    }
    void fullDiskKeepsTheOldFile() {
        QFETCH(QStringList, arguments);
        QFETCH(QString, output);
        QTemporaryDir folder;
        const QString path = folder.filePath("good." + output);
        const QByteArray good = "a good file from before";
        {
            QFile file(path);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(good);
        }
        const Run run = inkrig(arguments + QStringList{path}, 4000);
        QVERIFY2(run.exitCode == 1, qPrintable(run.out + run.err));
        QVERIFY2(run.err.contains("cannot write") || run.err.contains("cannot save"),
                 qPrintable(run.err));
        QVERIFY2(run.err.contains("good." + output), qPrintable(run.err));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), good);
        QCOMPARE(QDir(folder.path()).entryList(QDir::Files), QStringList{"good." + output});
    }

    // A drawing of 600 pieces takes seconds: on a terminal a progress line says how far the
    // work has got and is erased when done; in a pipe nothing of it appears.
    void longWorkShowsProgressOnATerminal() {
        QByteArray pieces = "{\"outlines\": [";
        for (int i = 0; i < 600; ++i) {
            pieces += i ? ",[" : "[";
            for (int k = 0; k < 24; ++k) {
                const double a = 2.0 * M_PI * k / 24;
                pieces += QByteArray(k ? "," : "") + "[" +
                          QByteArray::number(40 * (i % 25) + 15 * std::cos(a)) + "," +
                          QByteArray::number(40 * (i / 25) + 8 * std::sin(a)) + "]";
            }
            pieces += "]";
        }
        const QString input = write("pieces.json", pieces + "]}");
        const QString output = m_dir.filePath("pieces.glb");
        // script(1) runs the command on a pseudo-terminal and copies what it shows to stdout.
        QProcess terminal;
        terminal.start(
            "script", {"-qec", QString("'%1' rig '%2' -o '%3'").arg(INKRIG_CLI_PATH, input, output),
                       "/dev/null"});
        QVERIFY2(terminal.waitForStarted(), "script(1) (util-linux) is missing");
        QVERIFY(terminal.waitForFinished(600000));  // as inkrig() waits: for the sanitizer build
        const QString shown = QString::fromUtf8(terminal.readAllStandardOutput());
        QVERIFY2(terminal.exitCode() == 0, qPrintable(shown));
        QVERIFY2(shown.contains(QRegularExpression("inkrig: meshing shape \\d+ of 600, ")),
                 qPrintable(shown));
        QVERIFY2(shown.contains(QRegularExpression("inkrig: rigging shape \\d+ of 600, .* s left")),
                 qPrintable(shown));
        // Erased at the end: after the last erase only the report follows.
        const QString last = shown.mid(shown.lastIndexOf("\033[K"));
        QVERIFY2(!last.contains("shape "), qPrintable(last));
        QVERIFY(shown.contains("wrote"));

        const Run piped = inkrig({"mesh", input, "-o", m_dir.filePath("pieces.obj")});
        QCOMPARE(piped.exitCode, 0);
        QVERIFY2(!piped.err.contains('\r') && !piped.err.contains("meshing"),
                 qPrintable(piped.err));
    }

    void helpExitsWithZero() {
        const Run run = inkrig({"mesh", "--help"});
        QCOMPARE(run.exitCode, 0);
        QVERIFY(run.out.contains("--mode"));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
