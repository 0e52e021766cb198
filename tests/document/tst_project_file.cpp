#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

#include "document_fingerprint.h"
#include "figure_strokes.h"
#include "file_size_limit.h"
#include "inkrig/anim/make_procedural_motion.h"
#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/document/document.h"
#include "inkrig/document/project_file.h"
#include "inkrig/rig/make_demo_motion.h"
#include "synthetic_shapes.h"

using namespace inkrig;
using document::Document;
using geometry::Vec2;

namespace {

// Opening dropped nothing: the only warnings are the model's own (the figure's strokes overlap
// and are united into one shape).
bool onlyModelWarnings(const std::vector<std::string>& warnings) {
    return std::ranges::all_of(warnings, [](const std::string& w) {
        return w.find("overlap and were united into one shape") != std::string::npos;
    });
}

QString fixture(const QString& name) {
    return QString(INKRIG_TEST_DATA_DIR) + "/" + name;
}

QByteArray readAll(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(path));
    return file.readAll();
}

void writeAll(const QString& path, const QByteArray& data) {
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(data) != data.size())
        qFatal("cannot write %s", qPrintable(path));
}

// A document with everything a project holds: strokes (one with pen pressure), changed
// parameters, joint edits of every kind, a pose and an animation.
void makeRichDocument(Document& doc) {
    auto strokes = test::figureStrokes();
    for (size_t i = 0; i < strokes[1].points.size(); ++i)
        strokes[1].pressure.push_back(0.25 + 0.5 * i / strokes[1].points.size());
    for (const auto& stroke : strokes)
        if (!doc.addStroke(stroke))
            qFatal("figure stroke refused");
    geometry::InflationParams inflation;
    inflation.amount = 0.8;
    if (!doc.setInflationParams(inflation) || !doc.setJointSensitivity(1.5))
        qFatal("parameters refused");
    const auto& skeleton = doc.rigs()[0].skeleton;
    int limb = 1;
    while (skeleton.joints[limb].parent != 0)
        ++limb;
    const Vec2 along =
        skeleton.bones[1].frames[skeleton.bones[1].frames.size() / 2].position.head<2>();
    if (!doc.setJointType(0, limb, rig::JointType::Hinge, {-0.6, 0.9, 0, 0}))
        qFatal("type edit refused");
    if (!doc.addJoint(along))
        qFatal("joint edit refused");
    const int last = static_cast<int>(doc.rigs()[0].skeleton.joints.size()) - 1;
    if (!doc.removeJoint(0, last))
        qFatal("remove refused");
    if (!doc.poseJoint(0, limb,
                       Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()))) ||
        !doc.setRootTranslation(0, geometry::Vec3(1.5, -2, 0.25)))
        qFatal("pose refused");
    if (!doc.setAnimation(
            anim::keyEveryFrame(rig::makeDemoMotion(doc.rigs()[0].skeleton, 0.5, 12.0))))
        qFatal("animation refused");
}

// A short walk retargeted onto the figure, with one mapping entry changed by hand: what a
// project with a motion source holds.
document::MotionSource walkSource(const Document& doc, const anim::MotionClip& walk) {
    auto mapping = anim::mapMotionToSkeleton(walk, doc.rigs()[0].skeleton);
    if (!mapping || mapping->joints.size() < 2)
        qFatal("no mapping");
    mapping->joints.back().mirrored = !mapping->joints.back().mirrored;
    document::MotionSource source;
    source.clipPath = "motions/walk \"slow\".bvh";
    source.mapping = std::move(*mapping);
    source.params.plane = anim::RetargetPlane::Full3D;
    source.params.flatThreshold = 0.25;
    // Version 4's fields, not at their defaults.
    source.mapping.views[anim::LimbGroup::Arms] = anim::SketchView::Side;
    source.params.respectGuessedLimits = true;
    // Version 6's field, not at its default (older files read as false too).
    source.params.plantFeet = false;
    return source;
}

anim::MotionClip shortWalk() {
    anim::ProceduralMotionParams params;
    params.framesPerSecond = 12.0;
    params.cycles = 1;
    return anim::makeProceduralMotion(params);
}

// `weights`: files before version 7 hold the falloff weights, the default then.
void makeRetargetedDocument(Document& doc, rig::WeightMethod weights = rig::WeightMethod::Heat) {
    makeRichDocument(doc);
    if (weights != doc.rigParams().weights.method) {
        rig::WeightParams params = doc.rigParams().weights;
        params.method = weights;
        if (!doc.bindSkin(params))
            qFatal("bind skin refused");
    }
    const anim::MotionClip walk = shortWalk();
    if (!doc.retargetMotion(walk, walkSource(doc, walk)))
        qFatal("retarget refused");
}

// The first line where two files differ, for a readable failure.
QByteArray firstDifference(const QByteArray& a, const QByteArray& b) {
    const QList<QByteArray> left = a.split('\n'), right = b.split('\n');
    for (qsizetype i = 0; i < std::min(left.size(), right.size()); ++i)
        if (left[i] != right[i])
            return "line " + QByteArray::number(i + 1) + ":\n  " + left[i].left(300) + "\n  " +
                   right[i].left(300);
    return left.size() == right.size() ? QByteArray() : "different line counts";
}

#define COMPARE_FILES(actual, expected)                      \
    do {                                                     \
        const QByteArray a = (actual), e = (expected);       \
        QVERIFY2(a == e, firstDifference(a, e).constData()); \
    } while (false)

}  // namespace

class ProjectFileTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString path(const QString& name) const { return m_dir.filePath(name); }

    // The fixture of `version` opens with no warning but the model's, holds `weights`, is the
    // document made afresh with them, and, when it is the current version, saves again to the
    // same bytes.
    void fixtureIsAFreshDocument(int version, rig::WeightMethod weights) {
        const QString name = QString("project-v%1.inkrig").arg(version);
        Document doc;
        const auto opened = doc.open(fixture(name));
        QVERIFY2(opened, opened ? "" : opened.error().message.c_str());
        QVERIFY(onlyModelWarnings(*opened));
        QCOMPARE(doc.rigParams().weights.method, weights);
        Document made;
        makeRetargetedDocument(made, weights);
        QCOMPARE(doc.motionSource(), made.motionSource());
        QCOMPARE(test::fingerprint(doc.state()), test::fingerprint(made.state()));
        if (document::kProjectFormatVersion == version) {
            const QString again = path(QString("again%1.inkrig").arg(version));
            QVERIFY(doc.save(again));
            COMPARE_FILES(readAll(again), readAll(fixture(name)));
        }
    }

    // Opening `data` must fail with `code` and a message containing `words`, and leave the
    // open document exactly as it was.
    void checkRefused(const QByteArray& data, ErrorCode code, const QString& words) {
        writeAll(path("bad.inkrig"), data);
        checkRefusedPath(path("bad.inkrig"), code, words);
    }
    void checkRefusedPath(const QString& file, ErrorCode code, const QString& words) {
        Document doc;
        makeRichDocument(doc);
        QVERIFY(doc.save(path("open.inkrig")));
        const QByteArray before = test::fingerprint(doc.state());
        const int steps = doc.undoStack().count();
        QVERIFY(doc.poseJoint(
            0, 0, Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))));
        const QByteArray modified = test::fingerprint(doc.state());
        QVERIFY(modified != before);
        const auto opened = doc.open(file);
        QVERIFY(!opened);
        QCOMPARE(int(opened.error().code), int(code));
        const QString text = QString::fromStdString(opened.error().message);
        QVERIFY2(text.contains(words), qPrintable(text));
        QVERIFY2(text.startsWith(QFileInfo(file).fileName()), qPrintable(text));
        QCOMPARE(test::fingerprint(doc.state()), modified);
        QCOMPARE(doc.undoStack().count(), steps + 1);
        QVERIFY(!doc.undoStack().isClean());
        QCOMPARE(doc.filePath(), path("open.inkrig"));
    }

    static QByteArray currentVersion() {
        return "\"version\": " + QByteArray::number(document::kProjectFormatVersion) + ",";
    }

    QByteArray validProject() {
        Document doc;
        makeRichDocument(doc);
        return document::writeProject(doc.project());
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        if (qEnvironmentVariableIsSet("INKRIG_REGENERATE_FIXTURES")) {
            Document doc;
            makeRetargetedDocument(doc);
            // The current version's file; older ones stay as they were saved.
            writeAll(fixture(QString("project-v%1.inkrig").arg(document::kProjectFormatVersion)),
                     document::writeProject(doc.project()));
        }
    }

    void saveLoadSaveIsByteIdentical() {
        Document doc;
        makeRichDocument(doc);
        QVERIFY(doc.save(path("a.inkrig")));
        QVERIFY(doc.undoStack().isClean());
        Document loaded;
        const auto opened = loaded.open(path("a.inkrig"));
        QVERIFY2(opened, opened ? "" : opened.error().message.c_str());
        QVERIFY(onlyModelWarnings(*opened));
        QCOMPARE(loaded.filePath(), path("a.inkrig"));
        QVERIFY(loaded.save(path("b.inkrig")));
        COMPARE_FILES(readAll(path("b.inkrig")), readAll(path("a.inkrig")));
        // Derived data recomputed on load is the same to the bit.
        QCOMPARE(test::fingerprint(loaded.state()), test::fingerprint(doc.state()));
        QCOMPARE(loaded.undoStack().count(), 0);
    }

    // Every enum value is written with its own name and read back as itself: the names are the
    // file's vocabulary, listed here by hand, so that reordering an enum (or a table) in the code
    // cannot change what an old file means.
    void everyEnumValueKeepsItsNameInTheFile() {
        const auto written = [](const document::Project& project) {
            return document::writeProject(project);
        };
        const auto readBack = [](const QByteArray& text) {
            auto read = document::readProject(text);
            return read ? read->project : document::Project{};
        };
        for (const auto& [mode, name] : {std::pair{geometry::InflationMode::Smooth, "smooth"},
                                         std::pair{geometry::InflationMode::Teddy, "teddy"}}) {
            document::Project project;
            project.inflation.mode = mode;
            const QByteArray text = written(project);
            QVERIFY2(text.contains(QByteArray("\"mode\": \"") + name + "\""), name);
            QCOMPARE(readBack(text).inflation.mode, mode);
        }
        for (const auto& [role, name] :
             {std::pair{anim::LegRole::Front, "front"}, std::pair{anim::LegRole::Hind, "hind"},
              std::pair{anim::LegRole::Left, "left"}, std::pair{anim::LegRole::Right, "right"}}) {
            anim::MotionMapping mapping;
            mapping.legRoles = {{"limb_1_joint_1", role}};
            const QByteArray text = document::writeMotionMapping(mapping);
            QVERIFY2(text.contains(QByteArray("\"role\": \"") + name + "\""), name);
            QCOMPARE(document::readMotionMapping(text)->legRoles.front().role, role);
        }
        for (const auto& [method, name] : {std::pair{rig::WeightMethod::Smooth, "smooth"},
                                           std::pair{rig::WeightMethod::Paper, "paper"}}) {
            document::Project project;
            project.rig.weights.method = method;
            const QByteArray text = written(project);
            QVERIFY2(text.contains(QByteArray("\"method\": \"") + name + "\""), name);
            QCOMPARE(readBack(text).rig.weights.method, method);
        }
        for (const auto& [kind, name] : {std::pair{rig::JointEditKind::Add, "add"},
                                         std::pair{rig::JointEditKind::Remove, "remove"},
                                         std::pair{rig::JointEditKind::SetType, "setType"}}) {
            for (const auto& [type, typeName] : {std::pair{rig::JointType::Hinge, "hinge"},
                                                 std::pair{rig::JointType::Ball, "ball"}}) {
                document::Project project;
                rig::JointEdit edit = rig::JointEdit::add(Vec2(1, 2));
                edit.kind = kind;
                edit.type = type;
                project.jointEdits.push_back(edit);
                const QByteArray text = written(project);
                QVERIFY2(text.contains(QByteArray("\"kind\": \"") + name + "\""), name);
                if (kind == rig::JointEditKind::SetType)
                    QVERIFY2(text.contains(QByteArray("\"type\": \"") + typeName + "\""), typeName);
                const document::Project read = readBack(text);
                QCOMPARE(read.jointEdits.size(), size_t(1));
                QCOMPARE(read.jointEdits[0].kind, kind);
                if (kind == rig::JointEditKind::SetType)
                    QCOMPARE(read.jointEdits[0].type, type);
            }
        }
        for (const auto& [interpolation, name] :
             {std::pair{anim::Interpolation::Constant, "constant"},
              std::pair{anim::Interpolation::Linear, "linear"},
              std::pair{anim::Interpolation::Smooth, "smooth"}}) {
            document::Project project;
            project.animation = anim::Clip::forJoints(1, 30.0, 1.0);
            project.animation.rotations[0].setKey(0.5, Eigen::Quaterniond::Identity(),
                                                  interpolation);
            project.animation.rootTranslation.setKey(0.25, Eigen::Vector3d::Zero(), interpolation);
            const QByteArray text = written(project);
            QVERIFY2(text.contains(QByteArray("[0.5, 0, 0, 0, 1, \"") + name + "\"]"), name);
            QVERIFY2(text.contains(QByteArray("[0.25, 0, 0, 0, \"") + name + "\"]"), name);
            const document::Project read = readBack(text);
            QCOMPARE(read.animation.rotations.size(), size_t(1));
            QCOMPARE(read.animation.rotations[0].keys()[0].interpolation, interpolation);
            QCOMPARE(read.animation.rootTranslation.keys()[0].interpolation, interpolation);
        }
        for (const auto& [plane, name] : {std::pair{anim::RetargetPlane::Sketch, "sketch"},
                                          std::pair{anim::RetargetPlane::Full3D, "3d"}}) {
            for (const auto& [view, viewName] : {std::pair{anim::SketchView::Auto, "auto"},
                                                 std::pair{anim::SketchView::Front, "front"},
                                                 std::pair{anim::SketchView::Side, "side"}}) {
                document::Project project;
                project.motion.clipPath = "walk.bvh";
                project.motion.params.plane = plane;
                project.motion.params.view = view;
                project.motion.mapping.views[anim::LimbGroup::Arms] = view;
                const QByteArray text = written(project);
                QVERIFY2(text.contains(QByteArray("\"plane\": \"") + name + "\""), name);
                QVERIFY2(text.contains(QByteArray("\"view\": \"") + viewName + "\""), viewName);
                QVERIFY(text.contains(QByteArray("{\"group\": \"arms\", \"view\": \"") + viewName +
                                      "\"}"));
                QVERIFY(text.contains("{\"group\": \"body\", \"view\": \"auto\"}"));
                QVERIFY(text.contains("{\"group\": \"legs\", \"view\": \"auto\"}"));
                const document::Project read = readBack(text);
                QCOMPARE(read.motion.params.plane, plane);
                QCOMPARE(read.motion.params.view, view);
                QCOMPARE(read.motion.mapping.views[anim::LimbGroup::Arms], view);
            }
        }
    }

    void numbersSurviveExactly() {
        Document doc;
        geometry::Outline outline = test::circle(1.0 / 3.0, 40);
        outline.points[3] = Vec2(0.1 + 0.2, -1e-300);
        outline.points[3] = Vec2(0.30000000000000004, std::nextafter(0.3, 1.0));
        QVERIFY(doc.addStroke(outline));
        const auto file = document::readProject(document::writeProject(doc.project()));
        QVERIFY(file);
        QCOMPARE(file->project.strokes[0].outline.points, outline.points);
    }

    void savingKeepsThePreviousVersionAsABackup() {
        Document doc;
        QVERIFY(doc.addStroke(test::circle(40)));
        QVERIFY(doc.save(path("backup.inkrig")));
        const QByteArray first = readAll(path("backup.inkrig"));
        QVERIFY(!QFile::exists(document::projectBackupPath(path("backup.inkrig"))));
        QVERIFY(doc.addStroke(test::circle(20, 60, Vec2(200, 0))));
        QVERIFY(doc.save(path("backup.inkrig")));
        QCOMPARE(readAll(document::projectBackupPath(path("backup.inkrig"))), first);
        QVERIFY(readAll(path("backup.inkrig")) != first);
    }

    void aFailedSaveLeavesTheOldFile() {
        Document doc;
        QVERIFY(doc.addStroke(test::circle(40)));
        QVERIFY(doc.save(path("kept.inkrig")));
        const QByteArray old = readAll(path("kept.inkrig"));
        QVERIFY(doc.addStroke(test::circle(20, 60, Vec2(200, 0))));
        const auto saved = doc.save(path("no such folder/kept.inkrig"));
        QVERIFY(!saved);
        QCOMPARE(saved.error().code, ErrorCode::WriteFailed);
        QVERIFY(!doc.undoStack().isClean());
        QCOMPARE(doc.filePath(), path("kept.inkrig"));
        QCOMPARE(readAll(path("kept.inkrig")), old);
        // No temporary file is left next to it.
        QCOMPARE(QDir(m_dir.path()).entryList({"kept.inkrig*"}, QDir::Files).size(), 1);
    }

    // A full disk: a project save and a mapping save fail with WriteFailed, say so, and keep
    // the file they would have replaced (and the project its backup) whole.
    void fullDiskFailsAndKeepsTheOldFiles() {
        Document doc;
        makeRichDocument(doc);
        QVERIFY(doc.save(path("full.inkrig")));
        const QByteArray old = readAll(path("full.inkrig"));
        const anim::MotionMapping mapping = walkSource(doc, shortWalk()).mapping;
        QVERIFY(document::saveMotionMappingFile(mapping, path("full-map.json")));
        const QByteArray oldMapping = readAll(path("full-map.json"));
        QVERIFY(doc.addStroke(test::circle(20, 60, Vec2(200, 0))));
        {
            const test::FileSizeLimit limit(64);
            const auto saved = doc.save(path("full.inkrig"));
            QVERIFY(!saved);
            QCOMPARE(saved.error().code, ErrorCode::WriteFailed);
            QVERIFY2(saved.error().message.starts_with("cannot save"),
                     saved.error().message.c_str());
            const auto mapped = document::saveMotionMappingFile(mapping, path("full-map.json"));
            QVERIFY(!mapped);
            QCOMPARE(mapped.error().code, ErrorCode::WriteFailed);
        }
        QVERIFY(!doc.undoStack().isClean());
        QCOMPARE(readAll(path("full.inkrig")), old);
        QCOMPARE(readAll(path("full-map.json")), oldMapping);
        QCOMPARE(QDir(m_dir.path()).entryList({"full*"}, QDir::Files | QDir::Hidden),
                 (QStringList{"full-map.json", "full.inkrig"}));
    }

    void versionOneFileKeepsLoading() {
        Document doc;
        const auto opened = doc.open(fixture("project-v1.inkrig"));
        QVERIFY2(opened, opened ? "" : opened.error().message.c_str());
        QVERIFY(onlyModelWarnings(*opened));
        QCOMPARE(doc.strokes().size(), size_t(6));
        QVERIFY(!doc.strokes()[1].outline.pressure.empty());
        QCOMPARE(doc.inflationParams().amount, 0.8);
        QCOMPARE(doc.rigParams().joints.sensitivity, 1.5);
        QCOMPARE(doc.jointEdits().size(), size_t(3));
        // Version 1 kept a pose per frame: now a linear key per frame.
        QCOMPARE(doc.animation().rotations.size(), doc.rigs()[0].skeleton.joints.size());
        QCOMPARE(doc.animation().rotations[1].size(), size_t(7));
        QCOMPARE(doc.animation().framesPerSecond, 12.0);
        QCOMPARE(doc.poses()[0].rootTranslation, geometry::Vec3(1.5, -2, 0.25));
        // While version 1 is the current format, re-saving gives the same file.
        if (document::kProjectFormatVersion == 1) {
            QVERIFY(doc.save(path("again.inkrig")));
            COMPARE_FILES(readAll(path("again.inkrig")), readAll(fixture("project-v1.inkrig")));
        }
    }

    void versionTwoFileKeepsLoading() {
        Document doc;
        const auto opened = doc.open(fixture("project-v2.inkrig"));
        QVERIFY2(opened, opened ? "" : opened.error().message.c_str());
        QVERIFY(onlyModelWarnings(*opened));
        QCOMPARE(doc.strokes().size(), size_t(6));
        QCOMPARE(doc.jointEdits().size(), size_t(3));
        QCOMPARE(doc.animation().rotations[1].size(), size_t(7));
        QCOMPARE(doc.animation().length, 0.5);
        // Version 1 and 2 files of the same document give the same document.
        Document one;
        QVERIFY(one.open(fixture("project-v1.inkrig")));
        QCOMPARE(test::fingerprint(one.state()), test::fingerprint(doc.state()));
        if (document::kProjectFormatVersion == 2) {
            QVERIFY(doc.save(path("again2.inkrig")));
            COMPARE_FILES(readAll(path("again2.inkrig")), readAll(fixture("project-v2.inkrig")));
        }
        QVERIFY(doc.motionSource().empty());
    }

    void versionThreeFileKeepsLoading() {
        Document doc;
        const auto opened = doc.open(fixture("project-v3.inkrig"));
        QVERIFY2(opened, opened ? "" : opened.error().message.c_str());
        QVERIFY(onlyModelWarnings(*opened));
        // The motion source: file, parameters and the mapping with its hand-changed entry;
        // version 3 had no per-group views and held the guessed limits' defaults of then.
        Document made;
        makeRetargetedDocument(made);
        document::MotionSource expected = made.motionSource();
        expected.mapping.views = {};
        expected.params.respectGuessedLimits = false;
        QCOMPARE(doc.motionSource(), expected);
        QCOMPARE(doc.motionSource().clipPath, std::string("motions/walk \"slow\".bvh"));
        QCOMPARE(doc.motionSource().params.plane, anim::RetargetPlane::Full3D);
        // Its keys are the ones it holds (retargeting has changed since).
        QCOMPARE(doc.animation().rotations.size(), made.animation().rotations.size());
        QCOMPARE(doc.animation().length, made.animation().length);
        QCOMPARE(doc.strokes().size(), made.strokes().size());
    }

    void versionFourFileKeepsLoading() {
        Document doc;
        const auto opened = doc.open(fixture("project-v4.inkrig"));
        QVERIFY2(opened, opened ? "" : opened.error().message.c_str());
        QVERIFY(onlyModelWarnings(*opened));
        Document made;
        makeRetargetedDocument(made, rig::WeightMethod::Smooth);
        QCOMPARE(doc.motionSource(), made.motionSource());
        QCOMPARE(doc.motionSource().mapping.views[anim::LimbGroup::Arms], anim::SketchView::Side);
        QVERIFY(doc.motionSource().params.respectGuessedLimits);
        QCOMPARE(test::fingerprint(doc.state()), test::fingerprint(made.state()));
        if (document::kProjectFormatVersion == 4) {
            QVERIFY(doc.save(path("again4.inkrig")));
            COMPARE_FILES(readAll(path("again4.inkrig")), readAll(fixture("project-v4.inkrig")));
        }
        // Version 4 had no nextStrokeId: the next stroke is one above the largest.
        document::StrokeId largest = 0;
        for (const auto& stroke : doc.strokes())
            largest = std::max(largest, stroke.id);
        QCOMPARE(doc.project().nextStrokeId, largest + 1);
    }

    void versionFiveFileKeepsLoading() {
        Document doc;
        const auto opened = doc.open(fixture("project-v5.inkrig"));
        QVERIFY2(opened, opened ? "" : opened.error().message.c_str());
        QVERIFY(onlyModelWarnings(*opened));
        Document made;
        makeRetargetedDocument(made, rig::WeightMethod::Smooth);
        QCOMPARE(doc.motionSource(), made.motionSource());
        QCOMPARE(test::fingerprint(doc.state()), test::fingerprint(made.state()));
        QCOMPARE(doc.project().nextStrokeId, made.project().nextStrokeId);
        if (document::kProjectFormatVersion == 5) {
            QVERIFY(doc.save(path("again5.inkrig")));
            COMPARE_FILES(readAll(path("again5.inkrig")), readAll(fixture("project-v5.inkrig")));
        }
    }

    // Version 6 held the falloff weights, the default then.
    void versionSixFileKeepsLoading() {
        fixtureIsAFreshDocument(6, rig::WeightMethod::Smooth);
        Document doc;
        QVERIFY(doc.open(fixture("project-v6.inkrig")));
        QVERIFY(!doc.motionSource().params.plantFeet);
    }

    // Version 7 held bone heat, and no leg roles.
    void versionSevenFileKeepsLoading() {
        fixtureIsAFreshDocument(7, rig::WeightMethod::Heat);
        Document doc;
        QVERIFY(doc.open(fixture("project-v7.inkrig")));
        QVERIFY(doc.motionSource().mapping.legRoles.empty());
    }

    // A file of the current version: saved again, the same bytes. When retargeting changes its
    // arithmetic, INKRIG_WRITE_FIXTURES=1 writes the fixture anew (look at its diff first).
    void versionEightFileKeepsLoading() {
        if (qEnvironmentVariableIsSet("INKRIG_WRITE_FIXTURES")) {
            Document made;
            makeRetargetedDocument(made);
            QVERIFY(made.save(fixture("project-v8.inkrig")));
            QFile::remove(document::projectBackupPath(fixture("project-v8.inkrig")));
        }
        fixtureIsAFreshDocument(8, rig::WeightMethod::Heat);
    }

    // A motion source of a file before version 6 lets feet slide, as its keys were made.
    void olderMotionSourcesLetFeetSlide() {
        Document doc;
        QVERIFY(doc.open(fixture("project-v5.inkrig")));
        QVERIFY(!doc.motionSource().empty());
        QVERIFY(!doc.motionSource().params.plantFeet);
        QByteArray text = readAll(fixture("project-v5.inkrig"));
        QVERIFY(text.contains("\"version\": 5"));
        text.replace("\"version\": 5", "\"version\": 6");
        writeAll(path("v6-without-field.inkrig"), text);
        Document newer;
        QVERIFY(newer.open(path("v6-without-field.inkrig")));
        QVERIFY(newer.motionSource().params.plantFeet);
    }

    // A file that leaves out the weight method takes the default of its version: the falloff
    // before version 7, bone heat since.
    void leftOutWeightMethodTakesItsVersionsDefault() {
        QByteArray text = readAll(fixture("project-v6.inkrig"));
        QVERIFY(text.contains("\"method\": \"smooth\", "));
        text.replace("\"method\": \"smooth\", ", "");
        writeAll(path("v6-no-method.inkrig"), text);
        Document six;
        QVERIFY(six.open(path("v6-no-method.inkrig")));
        QCOMPARE(six.rigParams().weights.method, rig::WeightMethod::Smooth);
        text.replace("\"version\": 6", "\"version\": 7");
        writeAll(path("v7-no-method.inkrig"), text);
        Document seven;
        QVERIFY(seven.open(path("v7-no-method.inkrig")));
        QCOMPARE(seven.rigParams().weights.method, rig::WeightMethod::Heat);
    }

    // An erased stroke's id is never given again, across undo, save and load.
    void strokeIdsAreNeverReused() {
        Document doc;
        makeRichDocument(doc);
        const auto drawn = doc.addStroke(test::circle(30, 100, Vec2(900, 900)));
        QVERIFY(drawn);
        QVERIFY(doc.eraseStroke(*drawn));
        const auto again = doc.addStroke(test::circle(30, 100, Vec2(900, 900)));
        QVERIFY(again);
        QCOMPARE(*again, *drawn + 1);
        QVERIFY(doc.eraseStroke(*again));
        QVERIFY(doc.save(path("erased.inkrig")));
        Document loaded;
        QVERIFY(loaded.open(path("erased.inkrig")));
        const auto third = loaded.addStroke(test::circle(30, 100, Vec2(900, 900)));
        QVERIFY(third);
        QCOMPARE(*third, *drawn + 2);
        // A file whose next id is not above its strokes' is refused at the field.
        QByteArray low = readAll(path("erased.inkrig"));
        QVERIFY(low.contains("\"nextStrokeId\": "));
        const qsizetype at = low.indexOf("\"nextStrokeId\": ") + 16;
        low.replace(at, low.indexOf(',', at) - at, "1");
        checkRefused(low, ErrorCode::ParseError, "nextStrokeId: 1 is not above stroke id");
        low.replace(at, 1, "0");
        checkRefused(low, ErrorCode::ParseError, "nextStrokeId: must be 1 or more, found 0");
    }

    void retargetingIsOneUndoStepAndSaved() {
        Document doc;
        makeRichDocument(doc);
        const anim::MotionClip walk = shortWalk();
        const auto before = doc.state();
        const int steps = doc.undoStack().count();
        const auto tally = doc.retargetMotion(walk, walkSource(doc, walk));
        QVERIFY2(tally, tally ? "" : tally.error().message.c_str());
        QCOMPARE(tally->frames, walk.frameCount());
        QVERIFY(tally->mappedJoints > 3);
        QCOMPARE(doc.undoStack().count(), steps + 1);
        QCOMPARE(doc.undoStack().undoText(), QString("Retarget walk \"slow\".bvh"));
        QCOMPARE(doc.animation().rotations[1].size(), walk.frameCount());
        QVERIFY(doc.save(path("retargeted.inkrig")));
        Document loaded;
        QVERIFY(loaded.open(path("retargeted.inkrig")));
        QCOMPARE(loaded.motionSource(), doc.motionSource());
        QCOMPARE(test::fingerprint(loaded.state()), test::fingerprint(doc.state()));
        doc.undoStack().undo();
        QCOMPARE(doc.state().animation, before.animation);
        QVERIFY(doc.motionSource().empty());
        // A clip with no frames is refused and pushes nothing.
        anim::MotionClip empty = walk;
        empty.rotations.clear();
        empty.translations.clear();
        QVERIFY(!doc.retargetMotion(empty, walkSource(doc, walk)));
        QCOMPARE(doc.undoStack().count(), steps + 1);  // the undone step, still there to redo
        QVERIFY(doc.undoStack().canRedo());
    }

    void mappingFileRoundTripsAndBadOnesAreRefused() {
        Document doc;
        makeRichDocument(doc);
        const anim::MotionMapping mapping = walkSource(doc, shortWalk()).mapping;
        const QByteArray data = document::writeMotionMapping(mapping);
        const auto read = document::readMotionMapping(data);
        QVERIFY2(read, read ? "" : read.error().message.c_str());
        QCOMPARE(*read, mapping);
        QCOMPARE(document::writeMotionMapping(*read), data);
        QCOMPARE(document::readMotionMapping("").error().code, ErrorCode::EmptyInput);
        QCOMPARE(document::readMotionMapping("{\"format\": \"inkrig-project\"}").error().code,
                 ErrorCode::ParseError);
        QCOMPARE(document::readMotionMapping(
                     "{\"format\": \"inkrig-mapping\", \"version\": 7, \"mapping\": []}")
                     .error()
                     .code,
                 ErrorCode::NewerVersion);
        const auto twice = document::readMotionMapping(
            "{\"format\": \"inkrig-mapping\", \"version\": 1, \"mapping\": ["
            "{\"joint\": \"root\", \"source\": \"Hips\"}, "
            "{\"joint\": \"root\", \"source\": \"Chest\"}]}");
        QCOMPARE(twice.error().code, ErrorCode::ParseError);
        QVERIFY2(QString::fromStdString(twice.error().message).contains("mapping[1]"),
                 twice.error().message.c_str());
        // Per-group views: read back, and an unknown view or group refused with its index.
        anim::MotionMapping viewed = mapping;
        viewed.views[anim::LimbGroup::Legs] = anim::SketchView::Side;
        QCOMPARE(*document::readMotionMapping(document::writeMotionMapping(viewed)), viewed);
        QVERIFY(document::writeMotionMapping(viewed).contains(
            "{\"group\": \"legs\", \"view\": \"side\"}"));
        for (const char* bad :
             {R"([{"group": "arms", "view": "front"}, {"group": "legs", "view": "top"}])",
              R"([{"group": "arms", "view": "front"}, {"group": "tail", "view": "side"}])",
              R"([{"group": "arms", "view": "front"}, {"group": "arms", "view": "side"}])",
              R"([{"group": "arms", "view": "front"}, {"view": "side"}])"}) {
            const auto refused = document::readMotionMapping(
                "{\"format\": \"inkrig-mapping\", \"version\": 2, \"views\": " + QByteArray(bad) +
                ", \"mapping\": []}");
            QVERIFY(!refused);
            QCOMPARE(refused.error().code, ErrorCode::ParseError);
            QVERIFY2(QString::fromStdString(refused.error().message).contains("views[1]"),
                     refused.error().message.c_str());
        }
        // Leg roles by hand: read back, and a bad one refused with its index.
        anim::MotionMapping roled = mapping;
        roled.legRoles = {{"limb_1_joint_1", anim::LegRole::Front},
                          {"limb_2_joint_1", anim::LegRole::Hind}};
        QCOMPARE(*document::readMotionMapping(document::writeMotionMapping(roled)), roled);
        QVERIFY(document::writeMotionMapping(roled).contains(
            "{\"joint\": \"limb_2_joint_1\", \"role\": \"hind\"}"));
        for (const char* bad :
             {R"([{"joint": "a", "role": "front"}, {"joint": "b", "role": "up"}])",
              R"([{"joint": "a", "role": "front"}, {"joint": "a", "role": "hind"}])",
              R"([{"joint": "a", "role": "front"}, {"role": "hind"}])",
              R"([{"joint": "a", "role": "front"}, {"joint": "", "role": "hind"}])"}) {
            const auto refused = document::readMotionMapping(
                "{\"format\": \"inkrig-mapping\", \"version\": 3, \"legRoles\": " +
                QByteArray(bad) + ", \"mapping\": []}");
            QVERIFY(!refused);
            QCOMPARE(refused.error().code, ErrorCode::ParseError);
            QVERIFY2(QString::fromStdString(refused.error().message).contains("legRoles[1]"),
                     refused.error().message.c_str());
        }
        // A version 2 file (no roles) still loads, with none.
        const auto two = document::readMotionMapping(
            "{\"format\": \"inkrig-mapping\", \"version\": 2, \"mapping\": []}");
        QVERIFY(two && two->legRoles.empty());
        // A version 1 mapping file (no views) still loads.
        QVERIFY(document::readMotionMapping(
            "{\"format\": \"inkrig-mapping\", \"version\": 1, \"mapping\": []}"));
        const auto wrongType = document::readMotionMapping(
            "{\"format\": \"inkrig-mapping\", \"version\": 1, \"mapping\": ["
            "{\"joint\": \"root\", \"source\": 3}]}");
        QVERIFY2(QString::fromStdString(wrongType.error().message).contains("mapping[0].source"),
                 wrongType.error().message.c_str());
    }

    void badMotionSectionIsRefused() {
        QByteArray data = validProject();
        data.replace("\"motion\": null",
                     "\"motion\": {\"clip\": \"a.bvh\", \"plane\": \"sideways\", "
                     "\"mapping\": []}");
        checkRefused(data, ErrorCode::ParseError, "motion.plane");
    }

    void posesGoToJointsByName() {
        Document doc;
        makeRichDocument(doc);
        document::Project project = doc.project();
        // The file lists the joints in another order, and one the skeleton does not have.
        auto& names = project.jointNames[0];
        auto& pose = project.poses[0];
        std::swap(names[1], names[2]);
        std::swap(pose.rotations[1], pose.rotations[2]);
        names.back() = "limb_99_joint_9";
        Document loaded;
        const auto warnings = loaded.resetTo(project);
        QVERIFY(warnings);
        QCOMPARE(warnings->size(), size_t(2));  // the pose and the animation's first frame
        QVERIFY(QString::fromStdString(warnings->front()).contains("limb_99_joint_9"));
        QVERIFY(loaded.poses()[0].rotations[1].isApprox(doc.poses()[0].rotations[1]));
        QVERIFY(loaded.poses()[0].rotations[2].isApprox(doc.poses()[0].rotations[2]));
        QVERIFY(loaded.poses()[0].rotations.back().isApprox(Eigen::Quaterniond::Identity()));
    }

    // Every bad file in its own block.

    void emptyFile() { checkRefused("", ErrorCode::EmptyInput, "empty"); }

    void truncatedFile() {
        const QByteArray valid = validProject();
        checkRefused(valid.left(valid.size() / 2), ErrorCode::ParseError, "line ");
    }

    void notJson() {
        checkRefused(QByteArray("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), ErrorCode::ParseError,
                     "line 1, column 1");
    }

    void outlineFileInsteadOfProject() {
        checkRefused(R"({"version": 1, "outlines": [[[0, 0], [1, 0], [0, 1]]]})",
                     ErrorCode::ParseError, "not an Inkrig project");
    }

    void topLevelArray() {
        checkRefused("[1, 2, 3]", ErrorCode::ParseError, "not an Inkrig project");
    }

    // A hinge's limits that leave out its rest, or a ball's negative swing, make a skeleton
    // nothing can export: refused at the field, as the studio refuses them.
    void jointEditLimitsOutOfRange() {
        const QByteArray data = validProject();
        QVERIFY(data.contains("\"type\": \"hinge\", \"limits\": {\"min\": "));
        QByteArray hinge = data;
        const qsizetype at = hinge.indexOf("\"type\": \"hinge\", \"limits\": {\"min\": ");
        const qsizetype value = hinge.indexOf("\"min\": ", at) + 7;
        hinge.replace(value, hinge.indexOf(',', value) - value, "0.001");
        checkRefused(hinge, ErrorCode::ParseError,
                     "limits.min: must be an angle from -π to 0 (radians), found 0.001");
    }

    void newerVersion() {
        QByteArray data = validProject();
        const QByteArray newer = QByteArray::number(document::kProjectFormatVersion + 1);
        data.replace(currentVersion(), "\"version\": " + newer + ",");
        checkRefused(data, ErrorCode::NewerVersion,
                     qPrintable("newer Inkrig (project format " + newer + ")"));
    }

    void versionIsNotANumber() {
        QByteArray data = validProject();
        data.replace(currentVersion(), "\"version\": \"one\",");
        checkRefused(data, ErrorCode::ParseError, "version: expected a whole number");
    }

    void missingStrokes() {
        checkRefused(R"({"format": "inkrig-project", "version": 1})", ErrorCode::ParseError,
                     "has no \"strokes\"");
    }

    void pointOfTheWrongType() {
        QByteArray data = validProject();
        const qsizetype at = data.indexOf("\"points\": [[") + 11;
        data.insert(at, "\"x\", ");
        checkRefused(data, ErrorCode::ParseError, "strokes[0].points[0]: expected [x, y]");
    }

    void strokeWithoutId() {
        QByteArray data = validProject();
        data.replace("{\"id\": 2, ", "{");
        checkRefused(data, ErrorCode::ParseError, "strokes[1] has no \"id\"");
    }

    void repeatedStrokeId() {
        QByteArray data = validProject();
        data.replace("{\"id\": 2, ", "{\"id\": 1, ");
        checkRefused(data, ErrorCode::ParseError, "stroke id 1 is 0 or repeated");
    }

    void selfCrossingStroke() {
        checkRefused(R"({"format": "inkrig-project", "version": 1, "strokes": [
            {"id": 1, "points": [[0, 0], [100, 100], [100, 0], [0, 100]]}]})",
                     ErrorCode::SelfIntersection, "crosses itself");
    }

    // A version-1 project keeps a pose per frame at its frame rate: 0 would sample at NaN
    // times and export NaN keys, so it is refused at the field.
    void versionOneFramesAtZeroFramesASecond() {
        QByteArray data = readAll(fixture("project-v1.inkrig"));
        QVERIFY(data.contains("\"framesPerSecond\": 12,"));
        data.replace("\"framesPerSecond\": 12,", "\"framesPerSecond\": 0,");
        checkRefused(data, ErrorCode::ParseError,
                     "animation.framesPerSecond: must be from 1 to 1000, found 0");
    }

    void parameterOutOfRange() {
        QByteArray data = validProject();
        data.replace("\"amount\": 0.8", "\"amount\": -3");
        checkRefused(data, ErrorCode::InvalidParameter, "inflation amount");
    }

    void unknownInflationMode() {
        QByteArray data = validProject();
        data.replace("\"mode\": \"smooth\"", "\"mode\": \"puffy\"");
        checkRefused(data, ErrorCode::ParseError, "inflation.mode: expected one of \"smooth\"");
    }

    void quaternionOfThreeNumbers() {
        QByteArray data = validProject();
        const qsizetype at = data.indexOf("\"rotations\": [[") + 15;
        const qsizetype end = data.indexOf("]", at);
        data.replace(at, end - at, "1, 0, 0");
        checkRefused(data, ErrorCode::ParseError, "poses[0].rotations[0]: expected a quaternion");
    }

    void poseWithTooFewRotations() {
        QByteArray data = validProject();
        const qsizetype at = data.indexOf("\"rotations\": [[") + 14;
        const qsizetype end = data.indexOf("], ", at) + 3;
        data.remove(at, end - at);
        checkRefused(data, ErrorCode::ParseError, "the pose of shape 1 has");
    }

    void animationWithoutFrameRate() {
        QByteArray data = validProject();
        data.replace("\"framesPerSecond\": 12,", "");
        checkRefused(data, ErrorCode::ParseError, "animation has no \"framesPerSecond\"");
    }

    void animationKeyOfTheWrongShape() {
        QByteArray data = validProject();
        const qsizetype at = data.indexOf("\"tracks\": [\n      [[") + 19;
        data.insert(at, "\"soon\", ");
        checkRefused(data, ErrorCode::ParseError, "animation.tracks[0][0]: expected a key");
    }

    void animationKeyAfterTheEnd() {
        QByteArray data = validProject();
        data.replace("\"length\": 0.5", "\"length\": 0.25");
        checkRefused(data, ErrorCode::ParseError, "after the end of the clip");
    }

    void jointEditOfUnknownKind() {
        QByteArray data = validProject();
        data.replace("\"kind\": \"add\"", "\"kind\": \"explode\"");
        checkRefused(data, ErrorCode::ParseError, "jointEdits[1].kind: expected one of");
    }

    void missingFile() {
        checkRefusedPath(path("nowhere.inkrig"), ErrorCode::FileNotFound, "no such file");
    }

    void folderInsteadOfFile() {
        QDir(m_dir.path()).mkpath("folder.inkrig");
        checkRefusedPath(path("folder.inkrig"), ErrorCode::FileUnreadable, "is a folder");
    }
};

QTEST_GUILESS_MAIN(ProjectFileTest)
#include "tst_project_file.moc"
