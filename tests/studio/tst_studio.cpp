#include <cmath>
#include <numbers>
#include <stdexcept>

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QMouseEvent>
#include <QPointingDevice>
#include <QPushButton>
#include <QStatusBar>
#include <QTableWidget>
#include <QTabletEvent>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUrl>
#include <QWheelEvent>

#include "document_fingerprint.h"
#include "figure_strokes.h"
#include "inkrig/base/version.h"
#include "inkrig/document/project_file.h"
#include "main_window.h"
#include "message_log.h"
#include "motion_panel.h"
#include "timeline_widget.h"

using namespace inkrig;
using studio::MainWindow;
using studio::Tool;

namespace {

QString sample(const QString& name) {
    return QString(INKRIG_RESOURCES_DIR) + "/sketches/" + name + ".json";
}

// A five-armed star around the viewport's centre, in screen pixels: a shape with joints.
std::vector<QPointF> starPath(const QWidget& view, double radius = 160) {
    std::vector<QPointF> points;
    const QPointF centre(view.width() / 2.0, view.height() / 2.0);
    for (int i = 0; i <= 200; ++i) {
        const double t = 2 * std::numbers::pi * i / 200;
        const double r = radius * (0.55 + 0.45 * std::cos(5 * t));
        points.push_back(centre + QPointF(r * std::sin(t), -r * std::cos(t)));
    }
    return points;
}

void mouseMove(QWidget* widget, const QPointF& at, Qt::MouseButtons buttons,
               Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QMouseEvent event(QEvent::MouseMove, at, widget->mapToGlobal(at), Qt::NoButton, buttons,
                      modifiers);
    QApplication::sendEvent(widget, &event);
}

// Draws a stroke with the mouse: press, moves with the button held, release.
void mouseStroke(QWidget* widget, const std::vector<QPointF>& path) {
    QTest::mousePress(widget, Qt::LeftButton, Qt::NoModifier, path.front().toPoint());
    for (size_t i = 1; i < path.size(); ++i)
        mouseMove(widget, path[i], Qt::LeftButton);
    QTest::mouseRelease(widget, Qt::LeftButton, Qt::NoModifier, path.back().toPoint());
}

void tablet(QWidget* widget, const QPointingDevice* device, QEvent::Type type, const QPointF& at,
            double pressure) {
    const Qt::MouseButton button = type == QEvent::TabletMove ? Qt::NoButton : Qt::LeftButton;
    const Qt::MouseButtons buttons = type == QEvent::TabletRelease ? Qt::NoButton : Qt::LeftButton;
    QTabletEvent event(type, device, at, widget->mapToGlobal(at), pressure, 0, 0, 0, 0, 0,
                       Qt::NoModifier, button, buttons);
    QApplication::sendEvent(widget, &event);
}

}  // namespace

class StudioTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    std::unique_ptr<MainWindow> m_window;
    MainWindow& window() { return *m_window; }
    studio::ViewportWidget& view() { return m_window->viewport(); }
    document::Document& doc() { return m_window->document(); }

private slots:
    void init() {
        m_window = std::make_unique<MainWindow>();
        m_window->resize(1100, 750);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        m_window->activateWindow();
        QApplication::setActiveWindow(m_window.get());
        view().setView(viewport::ViewPreset::Front);
        view().frameAll();
    }
    void cleanup() {
        doc().undoStack().setClean();  // no save prompt on the way out
        m_window.reset();
    }

    void mouseStrokeGivesAMeshAndASkeleton() {
        view().setTool(Tool::Sketch);
        mouseStroke(&view(), starPath(view()));
        QCOMPARE(doc().strokes().size(), size_t(1));
        QVERIFY(doc().strokes()[0].outline.pressure.empty());  // a mouse has no pressure
        QCOMPARE(doc().model().shapes.size(), size_t(1));
        QVERIFY(doc().model().shapes[0].surface.positions.size() > 500);
        QCOMPARE(doc().rigs().size(), size_t(1));
        QVERIFY2(doc().rigs()[0].skeleton.joints.size() >= 6,
                 qPrintable(QString::number(doc().rigs()[0].skeleton.joints.size())));
        QCOMPARE(doc().undoStack().undoText(), QString("Add Stroke"));
        // The stroke is where it was drawn: its first point maps back to the first pixel (the
        // mouse is at whole pixels).
        const QPointF first = view().toScreen(geometry::Vec3(
            doc().strokes()[0].outline.points[0].x(), doc().strokes()[0].outline.points[0].y(), 0));
        QVERIFY((first - QPointF(starPath(view()).front().toPoint())).manhattanLength() < 1.0);
    }

    void strokeClosesWhenItsEndComesNearItsStart() {
        view().setTool(Tool::Sketch);
        std::vector<QPointF> path = starPath(view());
        // The pen goes on past the start: everything after the close is not part of it.
        for (int i = 1; i <= 30; ++i)
            path.push_back(path.front() + QPointF(3.0 * i, 2.0 * i));
        mouseStroke(&view(), path);
        QCOMPARE(doc().strokes().size(), size_t(1));
        QVERIFY(doc().strokes()[0].outline.points.size() < 200);
    }

    void invalidStrokeIsShownAndExplained() {
        view().setTool(Tool::Sketch);
        const QPointF c(view().width() / 2.0, view().height() / 2.0);
        std::vector<QPointF> figureEight;
        for (int i = 0; i <= 120; ++i) {
            // From the right end of a lobe, so the crossing is far from the start.
            const double t = std::numbers::pi / 2 + 2 * std::numbers::pi * i / 120;
            figureEight.push_back(c + QPointF(150 * std::sin(t), 90 * std::sin(2 * t)));
        }
        mouseStroke(&view(), figureEight);
        QVERIFY(doc().strokes().empty());
        QCOMPARE(doc().undoStack().count(), 0);
        QVERIFY2(window().statusBar()->currentMessage().contains("crosses itself"),
                 qPrintable(window().statusBar()->currentMessage()));
    }

    void tabletStrokeKeepsPressureAndTheEraserRemovesIt() {
        view().setTool(Tool::Sketch);
        const QPointingDevice pen(
            "test pen", 101, QInputDevice::DeviceType::Stylus, QPointingDevice::PointerType::Pen,
            QInputDevice::Capability::Position | QInputDevice::Capability::Pressure, 1, 3);
        const QPointingDevice eraser(
            "test pen eraser", 101, QInputDevice::DeviceType::Stylus,
            QPointingDevice::PointerType::Eraser,
            QInputDevice::Capability::Position | QInputDevice::Capability::Pressure, 1, 3);
        const auto path = starPath(view());
        tablet(&view(), &pen, QEvent::TabletPress, path.front(), 0.2);
        for (size_t i = 1; i < path.size(); ++i)
            tablet(&view(), &pen, QEvent::TabletMove, path[i], 0.2 + 0.6 * i / path.size());
        tablet(&view(), &pen, QEvent::TabletRelease, path.back(), 0.0);
        QCOMPARE(doc().strokes().size(), size_t(1));
        const auto& pressure = doc().strokes()[0].outline.pressure;
        QCOMPARE(pressure.size(), doc().strokes()[0].outline.points.size());
        QVERIFY(pressure.front() < 0.3 && pressure.back() > 0.6);
        QVERIFY(!doc().rigs().empty());

        // The pen turned round: its eraser end removes the stroke under it, whatever the tool.
        const QPointF centre(view().width() / 2.0, view().height() / 2.0);
        tablet(&view(), &eraser, QEvent::TabletPress, centre, 0.5);
        tablet(&view(), &eraser, QEvent::TabletRelease, centre, 0.0);
        QVERIFY(doc().strokes().empty());
        QCOMPARE(doc().undoStack().undoText(), QString("Erase Stroke"));
    }

    void eraseToolRemovesTheStrokeUnderThePointer() {
        QVERIFY(window().openFile(sample("doll")));
        view().setTool(Tool::Erase);
        const auto& p = doc().strokes()[0].outline.points[0];
        const QPointF on = view().toScreen(geometry::Vec3(p.x(), p.y(), 0));
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier, on.toPoint());
        QVERIFY(doc().strokes().empty());
    }

    void undoAndRedoByShortcut() {
        QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
        view().setTool(Tool::Sketch);
        mouseStroke(&view(), starPath(view()));
        QCOMPARE(doc().strokes().size(), size_t(1));
        QTest::keyClick(m_window.get(), Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(doc().strokes().empty());
        QTest::keyClick(m_window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(doc().strokes().size(), size_t(1));
    }

    void openAndSave() {
        QVERIFY(window().openFile(sample("doll")));
        QCOMPARE(doc().strokes().size(), size_t(1));
        QVERIFY(!doc().undoStack().isClean());  // an imported outline is not saved yet
        QVERIFY(window().isWindowModified());
        const QString path = m_dir.filePath("doll.inkrig");
        QVERIFY(window().saveTo(path));
        QVERIFY(doc().undoStack().isClean());
        QVERIFY(!window().isWindowModified());
        QVERIFY(window().windowTitle().startsWith("doll.inkrig"));
        QCOMPARE(window().recentFiles().front(), QFileInfo(path).absoluteFilePath());

        MainWindow other;
        QVERIFY(other.openFile(path));
        QCOMPARE(test::fingerprint(other.document().state()), test::fingerprint(doc().state()));
        QVERIFY(other.document().undoStack().isClean());

        // A bad file is refused with the reason and the open drawing stays.
        const QString bad = m_dir.filePath("bad.inkrig");
        QFile file(bad);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("{\"format\": \"inkrig-project\", \"version\": 99, \"strokes\": []}");
        file.close();
        const auto refused = other.openFile(bad);
        QVERIFY(!refused);
        QCOMPARE(refused.error().code, ErrorCode::NewerVersion);
        QCOMPARE(other.document().strokes().size(), size_t(1));
        other.document().undoStack().setClean();
    }

    // What reading a file changed reaches the user: in the bar above the view until
    // dismissed, and in the Messages panel. Outlines that overlap are united (the model's
    // warning); a project's pose for a joint the skeleton lacks is dropped (the load's).
    void openingShowsWhatTheFileLost() {
        const QString overlapping = m_dir.filePath("overlap.json");
        {
            QFile file(overlapping);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(
                "{\"outlines\": [[[0,0],[100,0],[100,100],[0,100]],"
                "[[50,50],[150,50],[150,150],[50,150]]]}");
        }
        MainWindow other;
        QVERIFY(other.openFile(overlapping));
        const auto& bar = other.messageBar();
        QVERIFY(!bar.isHidden());
        QVERIFY2(bar.text().contains("outlines 1 and 2 overlap and were united"),
                 qPrintable(bar.text()));
        QVERIFY(other.messages().entries().join("\n").contains("Opened overlap.json"));
        auto* close = bar.findChild<QAbstractButton*>("messageBarClose");
        QVERIFY(close);
        close->click();
        QVERIFY(bar.isHidden());

        QVERIFY(window().openFile(sample("doll")));
        document::Project project = doc().project();
        project.jointNames[0].back() = "limb_99_joint_9";
        const QString path = m_dir.filePath("renamed.inkrig");
        QVERIFY(document::saveProjectFile(project, path));
        QVERIFY(other.openFile(path));
        QVERIFY(!bar.isHidden());
        QVERIFY2(bar.text().contains("limb_99_joint_9"), qPrintable(bar.text()));
        QCOMPARE(other.messages().entries().filter("limb_99_joint_9").size(), qsizetype(1));
        other.document().undoStack().setClean();
    }

    // I keys and Space plays wherever the focus is: pose in the view, press I (Blender's
    // habit), without a click on the timeline first.
    void keyingShortcutsWorkOverTheView() {
        QVERIFY(window().openFile(sample("doll")));
        QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
        view().setFocus();
        QVERIFY(QTest::qWaitFor([&] { return view().hasFocus(); }));
        const auto& skeleton = doc().rigs()[0].skeleton;
        const int joint = int(skeleton.joints.size()) - 1;
        QVERIFY(doc().poseJoint(
            0, joint, Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()))));
        window().timeline().keys().setCurrentTime(0.0);
        QTest::keyClick(&view(), Qt::Key_I);
        QCOMPARE(doc().undoStack().undoText(), QString("Insert Keyframe"));
        QVERIFY(!doc().animation().rotations.empty());
        QVERIFY(view().hasFocus());
        QVERIFY(!window().timeline().playing());
        QTest::keyClick(&view(), Qt::Key_Space);
        QVERIFY(window().timeline().playing());
        QTest::keyClick(&view(), Qt::Key_Space);
        QVERIFY(!window().timeline().playing());
        doc().undoStack().setClean();
    }

    // No exception leaves a slot: a command that throws is a refused edit with its message,
    // and the document keeps its state.
    void exceptionsInCommandsAreRefusals() {
        QVERIFY(window().openFile(sample("doll")));
        const QByteArray before = test::fingerprint(doc().state());
        QStringList refusals;
        const auto connection =
            connect(&window().runner(), &studio::CommandRunner::failed, this,
                    [&](const QString&, const QString& why) { refusals << why; });
        const bool ran =
            window().runner().run("Huge import", []() -> Result<void> { throw std::bad_alloc(); });
        QVERIFY(!ran);
        QVERIFY(!window().runner().run("Broken call", []() -> Result<void> {
            throw std::logic_error("a precondition failed");
        }));
        disconnect(connection);
        QCOMPARE(refusals, (QStringList{"there is not enough memory for it",
                                        "internal error: a precondition failed"}));
        QCOMPARE(test::fingerprint(doc().state()), before);
        QVERIFY(window().messages().entries().filter("Huge import refused").size() == 1);
    }

    // The last resort keeps unsaved work in the recovery file, which the next start offers.
    void rescueKeepsTheUnsavedWork() {
        QVERIFY(window().openFile(sample("doll")));
        QVERIFY(!doc().undoStack().isClean());
        const QString kept = window().rescue("internal error: a test");
        QVERIFY(!kept.isEmpty());
        QVERIFY(QFile::exists(kept));
        document::Document restored;
        QVERIFY(restored.restoreRecovery(kept));
        QCOMPARE(test::fingerprint(restored.state()), test::fingerprint(doc().state()));
        doc().undoStack().setClean();
        QVERIFY(window().rescue("nothing to keep").isEmpty());
    }

    // The first hinge joint of the doll.
    int hingeJoint() {
        const auto& skeleton = doc().rigs()[0].skeleton;
        for (int j = 1; j < static_cast<int>(skeleton.joints.size()); ++j)
            if (skeleton.joints[j].type == rig::JointType::Hinge)
                return j;
        return -1;
    }

    // Drags a joint round itself by 40° with the Pose tool, from a point a little way along
    // its bone, in small steps.
    void dragJointRound(int joint) {
        view().setTool(Tool::Pose);
        const auto& skeleton = doc().rigs()[0].skeleton;
        const QPointF centre = *view().jointOnScreen({0, joint});
        const geometry::Vec3 along = skeleton.joints[joint].orientation * geometry::Vec3::UnitX();
        const QPointF direction =
            view().toScreen(skeleton.joints[joint].position + 20 * along) - centre;
        const QPointF start = centre + direction / std::hypot(direction.x(), direction.y()) * 8.0;
        QTest::mousePress(&view(), Qt::LeftButton, Qt::NoModifier, start.toPoint());
        QCOMPARE(view().selectedJoint(), (studio::JointRef{0, joint}));
        // Round the joint by 40°, in small steps.
        const QPointF arm = start - centre;
        for (int k = 1; k <= 20; ++k) {
            const double a = 2.0 * k * std::numbers::pi / 180.0;
            const QPointF turned(arm.x() * std::cos(a) - arm.y() * std::sin(a),
                                 arm.x() * std::sin(a) + arm.y() * std::cos(a));
            mouseMove(&view(), centre + turned * 3.0, Qt::LeftButton);
        }
        QTest::mouseRelease(&view(), Qt::LeftButton, Qt::NoModifier,
                            (centre + arm * 3.0).toPoint());
    }

    void posingDragTurnsTheJointInOneUndoStep() {
        QVERIFY(window().openFile(sample("doll")));
        const int joint = hingeJoint();
        QVERIFY(joint > 0);
        const int steps = doc().undoStack().count();
        dragJointRound(joint);
        if (QTest::currentTestFailed())
            return;
        const Eigen::Quaterniond rotation = doc().poses()[0].rotations[joint];
        QVERIFY2(
            rotation.angularDistance(Eigen::Quaterniond::Identity()) > 0.3,
            qPrintable(QString::number(rotation.angularDistance(Eigen::Quaterniond::Identity()))));
        QCOMPARE(doc().undoStack().count(), steps + 1);
        QVERIFY(doc().undoStack().undoText().startsWith("Pose Joint"));
        doc().undoStack().undo();
        QVERIFY(doc().poses()[0].rotations[joint].angularDistance(Eigen::Quaterniond::Identity()) <
                1e-12);
    }

    void editJointsAddsAndRemovesAJoint() {
        QVERIFY(window().openFile(sample("doll")));
        view().setTool(Tool::EditJoints);
        const auto& skeleton = doc().rigs()[0].skeleton;
        const size_t joints = skeleton.joints.size();
        // A click half way along a long bone adds a joint there.
        const rig::Bone* longest = &skeleton.bones[0];
        for (const auto& bone : skeleton.bones)
            if (bone.length > longest->length)
                longest = &bone;
        const QPointF middle =
            view().toScreen(longest->frames[longest->frames.size() / 2].position);
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier, middle.toPoint());
        QCOMPARE(doc().rigs()[0].skeleton.joints.size(), joints + 1);
        QCOMPARE(doc().undoStack().undoText(), QString("Add Joint"));
        // Select it and press Delete.
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier, middle.toPoint());
        QVERIFY(view().selectedJoint().valid());
        QTest::keyClick(&view(), Qt::Key_Delete);
        QCOMPARE(doc().rigs()[0].skeleton.joints.size(), joints);
    }

    void orbitPanAndZoomMoveTheCamera() {
        const auto before = view().camera();
        const QPointF c(view().width() / 2.0, view().height() / 2.0);
        QTest::mousePress(&view(), Qt::MiddleButton, Qt::NoModifier, c.toPoint());
        mouseMove(&view(), c + QPointF(60, 20), Qt::MiddleButton);
        QTest::mouseRelease(&view(), Qt::MiddleButton, Qt::NoModifier,
                            (c + QPointF(60, 20)).toPoint());
        QVERIFY(std::abs(view().camera().yaw - before.yaw) > 0.1);
        QTest::mousePress(&view(), Qt::MiddleButton, Qt::ShiftModifier, c.toPoint());
        mouseMove(&view(), c + QPointF(40, 0), Qt::MiddleButton, Qt::ShiftModifier);
        QTest::mouseRelease(&view(), Qt::MiddleButton, Qt::ShiftModifier,
                            (c + QPointF(40, 0)).toPoint());
        QVERIFY((view().camera().target - before.target).norm() > 1.0);
        const double distance = view().camera().distance;
        QWheelEvent wheel(c, view().mapToGlobal(c), {}, {0, 120}, Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(&view(), &wheel);
        QVERIFY(view().camera().distance < distance);
    }

    void offersToRecoverWorkAfterACrash() {
        // A recovery file left by a session that crashed: nobody holds its lock.
        document::Project project;
        project.strokes.push_back({1, test::figureStrokes().front()});
        const QString recovery =
            QDir(MainWindow::recoveryDirectory()).filePath("session-1-1.inkrig-recovery");
        QVERIFY(document::saveProjectFile(project, recovery, false, "/somewhere/figure.inkrig"));
        MainWindow restarted;
        QTimer::singleShot(100, [] {
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            if (box)
                box->button(QMessageBox::Yes)->click();
        });
        restarted.offerRecovery();
        QCOMPARE(restarted.document().strokes().size(), size_t(1));
        QCOMPARE(restarted.document().filePath(), QString("/somewhere/figure.inkrig"));
        QVERIFY(!restarted.document().undoStack().isClean());
        QVERIFY(!QFile::exists(recovery));
        restarted.document().undoStack().setClean();
    }

    void timelineKeysDragUndoAndPlayback() {
        QVERIFY(window().openFile(sample("doll")));
        studio::TimelineWidget& timeline = window().timeline();
        studio::KeyArea& keys = timeline.keys();
        // A limb joint whose part has a joint further on, so turning it moves that one.
        const auto& skeleton = doc().rigs()[0].skeleton;
        int joint = -1;
        for (int j = 1; j < static_cast<int>(skeleton.joints.size()) && joint < 0; ++j)
            for (const auto& other : skeleton.joints)
                if (other.parent == j)
                    joint = j;
        QVERIFY(joint > 0);
        view().selectJoint({0, joint});
        const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
        QVERIFY(doc().poseJoint(0, joint, turn));
        keys.setCurrentTime(0.0);
        QTest::keyClick(&keys, Qt::Key_I);  // Blender's key
        QCOMPARE(doc().undoStack().undoText(), QString("Insert Keyframe"));
        QCOMPARE(doc().animation().rotations[joint].size(), size_t(1));
        QVERIFY(doc().resetPose());
        keys.setCurrentTime(1.0);
        QTest::keyClick(&keys, Qt::Key_I);
        QCOMPARE(doc().animation().rotations[joint].size(), size_t(2));

        // Drag the second key half a second later: one undo step, snapped to a frame.
        const int steps = doc().undoStack().count();
        const QPointF from = keys.keyPosition({joint, 1});
        const double dx = keys.xAt(1.5) - keys.xAt(1.0);
        QTest::mousePress(&keys, Qt::LeftButton, Qt::NoModifier, from.toPoint());
        for (int k = 1; k <= 5; ++k)
            mouseMove(&keys, from + QPointF(dx * k / 5.0, 0), Qt::LeftButton);
        QTest::mouseRelease(&keys, Qt::LeftButton, Qt::NoModifier,
                            (from + QPointF(dx, 0)).toPoint());
        QCOMPARE(doc().undoStack().count(), steps + 1);
        QCOMPARE(doc().undoStack().undoText(), QString("Move Keys"));
        const double moved = doc().animation().rotations[joint].keys()[1].time;
        QVERIFY2(std::abs(moved - 1.5) < 0.05, qPrintable(QString::number(moved)));
        QVERIFY(std::abs(moved * 30 - std::round(moved * 30)) < 1e-9);
        doc().undoStack().undo();
        QCOMPARE(doc().animation().rotations[joint].keys()[1].time, 1.0);

        // Play a few frames: the time runs and the picture's pose follows the keys.
        keys.setCurrentTime(0.0);
        const auto start = view().posedJointPositions(0);
        timeline.setPlaying(true);
        QTest::qWait(400);
        timeline.setPlaying(false);
        QVERIFY2(keys.currentTime() > 0.15, qPrintable(QString::number(keys.currentTime())));
        const auto now = view().posedJointPositions(0);
        double change = 0.0;
        for (size_t j = 0; j < now.size(); ++j)
            change = std::max(change, (now[j] - start[j]).norm());
        QVERIFY2(change > 0.5, qPrintable(QString::number(change)));

        // Select a key and delete it.
        QTest::mouseClick(&keys, Qt::LeftButton, Qt::NoModifier,
                          keys.keyPosition({joint, 0}).toPoint());
        QCOMPARE(keys.selection().size(), size_t(1));
        QTest::keyClick(&keys, Qt::Key_Delete);
        QCOMPARE(doc().animation().rotations[joint].size(), size_t(1));
    }

    void timelineBoxSelectCopyPasteAndInterpolation() {
        QVERIFY(window().openFile(sample("doll")));
        studio::KeyArea& keys = window().timeline().keys();
        keys.resize(900, 40 * studio::KeyArea::kRow);
        const size_t joints = doc().rigs()[0].skeleton.joints.size();
        // No joint picked: I keys every joint and the root's translation.
        keys.setSelectedJoint(-1);
        keys.setCurrentTime(0.0);
        QTest::keyClick(&keys, Qt::Key_I);
        keys.setCurrentTime(1.0);
        QTest::keyClick(&keys, Qt::Key_I);
        QCOMPARE(doc().animation().rotations[1].size(), size_t(2));

        // A box from empty space round the keys at 0 s (and none at 1 s) takes them all.
        const QPointF first = keys.keyPosition({-1, 0});
        const QPointF last = keys.keyPosition({int(joints) - 1, 0});
        const QPointF from(first.x() - 8, studio::KeyArea::kRuler + 2);
        const QPointF to(last.x() + 8, last.y() + 8);
        QTest::mousePress(&keys, Qt::LeftButton, Qt::NoModifier, from.toPoint());
        mouseMove(&keys, (from + to) / 2, Qt::LeftButton);
        mouseMove(&keys, to, Qt::LeftButton);
        QTest::mouseRelease(&keys, Qt::LeftButton, Qt::NoModifier, to.toPoint());
        QCOMPARE(keys.selection().size(), joints + 1);
        for (const auto& key : keys.selection())
            QCOMPARE(key.index, size_t(0));

        // Copy, and paste at 2 s: one step; every track has a third key at 2 s.
        QTest::keyClick(&keys, Qt::Key_C, Qt::ControlModifier);
        keys.setCurrentTime(2.0);
        const int steps = doc().undoStack().count();
        QTest::keyClick(&keys, Qt::Key_V, Qt::ControlModifier);
        QCOMPARE(doc().undoStack().count(), steps + 1);
        QCOMPARE(doc().undoStack().undoText(), QString("Paste Keys"));
        QCOMPARE(doc().animation().rotations[1].size(), size_t(3));
        QCOMPARE(doc().animation().rotations[1].keys()[2].time, 2.0);
        QCOMPARE(doc().animation().rootTranslation.size(), size_t(3));

        // The Keys menu (what a pen uses instead of the context menu) sets the interpolation.
        QMenu menu;
        keys.fillKeyMenu(menu);
        QAction* constant = nullptr;
        for (QAction* action : menu.actions())
            if (action->text() == "Interpolation: Constant")
                constant = action;
        QVERIFY(constant && constant->isEnabled());
        constant->trigger();
        for (size_t j = 0; j < joints; ++j) {
            QCOMPARE(doc().animation().rotations[j].keys()[0].interpolation,
                     anim::Interpolation::Constant);
            QCOMPARE(doc().animation().rotations[j].keys()[1].interpolation,
                     anim::Interpolation::Smooth);
        }
        doc().undoStack().undo();
        QCOMPARE(doc().animation().rotations[1].keys()[0].interpolation,
                 anim::Interpolation::Smooth);
    }

    void timelineWorksWithAPen() {
        QVERIFY(window().openFile(sample("doll")));
        studio::KeyArea& keys = window().timeline().keys();
        keys.resize(900, 30 * studio::KeyArea::kRow);
        const QPointingDevice pen(
            "test pen", 102, QInputDevice::DeviceType::Stylus, QPointingDevice::PointerType::Pen,
            QInputDevice::Capability::Position | QInputDevice::Capability::Pressure, 1, 3);
        const int joint = 1;
        const int joints[] = {joint};
        QVERIFY(doc().insertKeys(joints, false, 0.0));
        QVERIFY(doc().insertKeys(joints, false, 1.0));
        // Scrub on the ruler.
        tablet(&keys, &pen, QEvent::TabletPress, QPointF(keys.xAt(0.2), 8), 0.5);
        tablet(&keys, &pen, QEvent::TabletMove, QPointF(keys.xAt(0.6), 8), 0.5);
        tablet(&keys, &pen, QEvent::TabletRelease, QPointF(keys.xAt(0.6), 8), 0.0);
        QVERIFY(std::abs(keys.currentTime() - 0.6) < 0.02);
        // Drag the key at 1 s to 1.5 s: one step.
        const int steps = doc().undoStack().count();
        const QPointF from = keys.keyPosition({joint, 1});
        const QPointF to = from + QPointF(keys.xAt(1.5) - keys.xAt(1.0), 0);
        tablet(&keys, &pen, QEvent::TabletPress, from, 0.5);
        for (int k = 1; k <= 4; ++k)
            tablet(&keys, &pen, QEvent::TabletMove, from + (to - from) * k / 4.0, 0.5);
        tablet(&keys, &pen, QEvent::TabletRelease, to, 0.0);
        QCOMPARE(doc().undoStack().count(), steps + 1);
        QVERIFY(std::abs(doc().animation().rotations[joint].keys()[1].time - 1.5) < 0.05);
        // A box from empty space takes both keys.
        const QPointF a =
            keys.keyPosition({joint, 0}) + QPointF(-7, -8);  // the names end 8 px left
        const QPointF b = keys.keyPosition({joint, 1}) + QPointF(10, 8);
        tablet(&keys, &pen, QEvent::TabletPress, a, 0.5);
        tablet(&keys, &pen, QEvent::TabletMove, b, 0.5);
        tablet(&keys, &pen, QEvent::TabletRelease, b, 0.0);
        QCOMPARE(keys.selection().size(), size_t(2));
    }

    void timelineLimbsFoldAndScrollUnderAFixedRuler() {
        QVERIFY(window().openFile(sample("doll")));
        studio::KeyArea& keys = window().timeline().keys();
        keys.resize(900, studio::KeyArea::kRuler + 4 * studio::KeyArea::kRow);
        QVERIFY(keys.limbCount() >= 4);
        // The joints of limb 1, and a key on each at 0 s and 1 s.
        std::vector<int> limb;
        for (int j = 0; j < int(keys.limbOfJoint().size()); ++j)
            if (keys.limbOfJoint()[j] == 1)
                limb.push_back(j);
        QVERIFY(!limb.empty());
        for (double time : {0.0, 1.0}) {
            QVERIFY(doc().insertKeys(limb, false, time));
        }
        const double rowY = keys.keyPosition({limb.back(), 0}).y();
        // Press the limb's header: it folds, and its keys show on the header row.
        QTest::mouseClick(&keys, Qt::LeftButton, Qt::NoModifier,
                          keys.limbHeaderPosition(1).toPoint());
        QVERIFY(keys.limbCollapsed(1));
        const QPointF header = keys.keyPosition({limb.front(), 1});
        QCOMPARE(header.y(), keys.limbHeaderPosition(1).y());
        QVERIFY(limb.size() == 1 || keys.keyPosition({limb.back(), 0}).y() < rowY);
        // Dragging the header's mark at 1 s moves every key of the limb there, in one step.
        const int steps = doc().undoStack().count();
        const double dx = keys.xAt(1.5) - keys.xAt(1.0);
        QTest::mousePress(&keys, Qt::LeftButton, Qt::NoModifier, header.toPoint());
        QCOMPARE(keys.selection().size(), limb.size());
        for (int k = 1; k <= 4; ++k)
            mouseMove(&keys, header + QPointF(dx * k / 4.0, 0), Qt::LeftButton);
        QTest::mouseRelease(&keys, Qt::LeftButton, Qt::NoModifier,
                            (header + QPointF(dx, 0)).toPoint());
        QCOMPARE(doc().undoStack().count(), steps + 1);
        for (int j : limb)
            QVERIFY(std::abs(doc().animation().rotations[j].keys()[1].time - 1.5) < 0.05);
        QTest::mouseClick(&keys, Qt::LeftButton, Qt::NoModifier,
                          keys.limbHeaderPosition(1).toPoint());
        QVERIFY(!keys.limbCollapsed(1));

        // Scrolled, the rows move up and the ruler does not: pressing it still scrubs.
        QVERIFY(keys.contentHeight() > keys.height());
        const double before = keys.keyPosition({limb.front(), 0}).y();
        keys.setScrollOffset(2 * studio::KeyArea::kRow);
        QCOMPARE(keys.scrollOffset(), 2 * studio::KeyArea::kRow);
        QCOMPARE(keys.keyPosition({limb.front(), 0}).y(), before - 2 * studio::KeyArea::kRow);
        QTest::mouseClick(&keys, Qt::LeftButton, Qt::NoModifier,
                          QPointF(keys.xAt(0.5), 8).toPoint());
        QVERIFY(std::abs(keys.currentTime() - 0.5) < 0.02);
    }

    void timelineZoomsAndPansTime() {
        QVERIFY(window().openFile(sample("doll")));
        studio::KeyArea& keys = window().timeline().keys();
        keys.resize(900, 20 * studio::KeyArea::kRow);
        const int joints[] = {1};
        for (double t : {0.0, 1.0, 3.0})
            QVERIFY(doc().insertKeys(joints, false, t));
        const double wide = keys.xAt(1.0) - keys.xAt(0.0);
        // Ctrl + wheel over 1 s zooms in about it: 1 s stays where it was.
        const QPointF at(keys.xAt(1.0), studio::KeyArea::kRuler + 30);
        QWheelEvent wheel(at, keys.mapToGlobal(at), QPoint(), QPoint(0, 240), Qt::NoButton,
                          Qt::ControlModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(&keys, &wheel);
        QVERIFY(keys.xAt(1.0) - keys.xAt(0.0) > 1.5 * wide);
        QVERIFY(std::abs(keys.xAt(1.0) - at.x()) < 1.0);
        QVERIFY(keys.visibleLength() < 3.0);
        // The key at 3 s is out of view; a key in view is still found where it is drawn.
        QVERIFY(keys.keyPosition({1, 2}).x() > keys.width());
        QTest::mouseClick(&keys, Qt::LeftButton, Qt::NoModifier,
                          keys.keyPosition({1, 1}).toPoint());
        QCOMPARE(keys.selection(), (std::vector<document::KeyRef>{{1, 1}}));
        // Shift + wheel pans; moving the cursor past the view pages along; Home shows all.
        const double start = keys.viewStart();
        QWheelEvent pan(at, keys.mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton,
                        Qt::ShiftModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(&keys, &pan);
        QVERIFY(keys.viewStart() > start);
        keys.setCurrentTime(2.9);
        QVERIFY(keys.viewStart() <= 2.9 && 2.9 <= keys.viewStart() + keys.visibleLength());
        QTest::keyClick(&keys, Qt::Key_Home);
        QCOMPARE(keys.viewStart(), 0.0);
        QVERIFY(std::abs(keys.xAt(1.0) - keys.xAt(0.0) - wide) < 1e-9);
    }

    void autoKeyKeysAPosedJointAtTheCurrentTime() {
        QVERIFY(window().openFile(sample("doll")));
        const int joint = hingeJoint();
        QVERIFY(joint > 0);
        studio::TimelineWidget& timeline = window().timeline();
        timeline.setAutoKey(true);
        timeline.keys().setCurrentTime(0.5);
        const int steps = doc().undoStack().count();
        dragJointRound(joint);
        if (QTest::currentTestFailed())
            return;
        // One step poses and keys the joint at 0.5 s.
        QCOMPARE(doc().undoStack().count(), steps + 1);
        const auto& track = doc().animation().rotations[joint];
        QCOMPARE(track.size(), size_t(1));
        QCOMPARE(track.keys()[0].time, 0.5);
        QVERIFY(track.keys()[0].value.angularDistance(Eigen::Quaterniond::Identity()) > 0.3);
        // Off: posing changes the pose and no key.
        timeline.setAutoKey(false);
        timeline.keys().setCurrentTime(1.0);
        dragJointRound(joint);
        QCOMPARE(doc().animation().rotations[joint].size(), size_t(1));
    }

    // The Motion tab says how the drawing stands and which leg is which.
    void motionTabShowsTheLegsRoles() {
        QVERIFY(window().openFile(sample("lobster")));
        const auto imported =
            window().importMotion(QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh");
        QVERIFY2(imported, imported ? "" : imported.error().message.c_str());
        const auto* info = window().motionPanel().findChild<QLabel*>("motionInfo");
        QVERIFY(info);
        QVERIFY2(info->text().contains("Body plan: <b>many-legged</b> (6 legs reaching out"),
                 qPrintable(info->text()));
        QVERIFY2(info->text().contains("<br>Legs: left limb_12_joint_1, limb_13_joint_1, "
                                       "limb_1_joint_1; right limb_5_joint_1, limb_4_joint_1, "
                                       "limb_3_joint_1 (front first)"),
                 qPrintable(info->text()));
    }

    void motionImportMapRetargetAndPlay() {
        QVERIFY(window().openFile(sample("doll")));
        studio::MotionPanel& motion = window().motionPanel();
        // A file no plugin reads is refused and the panel keeps nothing.
        const auto refused = window().importMotion(sample("doll"));
        QVERIFY(!refused);
        QVERIFY(!motion.hasMotion());
        const QString walk = QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh";
        const auto imported = window().importMotion(walk);
        QVERIFY2(imported, imported ? "" : imported.error().message.c_str());
        QVERIFY(motion.hasMotion());
        const auto* info = motion.findChild<QLabel*>("motionInfo");
        QVERIFY(info);
        QVERIFY2(info->text().contains("Body plan: <b>biped</b> (2 feet on the ground)"),
                 qPrintable(info->text()));
        // A biped takes the human templates: no leg roles to list.
        QVERIFY2(!info->text().contains("Legs:"), qPrintable(info->text()));
        // The table has a row per joint; the automatic mapping drives the limbs and the root.
        const auto& skeleton = doc().rigs()[0].skeleton;
        QCOMPARE(motion.table().rowCount(), int(skeleton.joints.size()));
        QVERIFY(motion.mapping().joints.size() >= 5);
        QVERIFY(motion.mapping().find("root"));
        // The stick figure stands beside the character and moves with the time.
        QVERIFY(!view().motionPreview().empty());
        const auto before = view().motionPreview();
        window().timeline().keys().setCurrentTime(0.5);
        QVERIFY(view().motionPreview() != before);

        // A joint set to stay at rest in the table is not driven.
        const std::string limb = skeleton.joints[1].name;
        auto* follows = qobject_cast<QComboBox*>(motion.table().cellWidget(1, 1));
        QVERIFY(follows);
        follows->setCurrentIndex(0);  // (rest)
        QVERIFY(!motion.mapping().find(limb));

        const int steps = doc().undoStack().count();
        QVERIFY(motion.retarget());
        QCOMPARE(doc().undoStack().count(), steps + 1);
        QCOMPARE(doc().undoStack().undoText(), QString("Retarget walk.bvh"));
        QCOMPARE(doc().animation().rotations[1].size(), motion.motion().frameCount());
        for (const auto& key : doc().animation().rotations[1].keys())
            QVERIFY(key.value.angularDistance(Eigen::Quaterniond::Identity()) < 1e-9);
        QVERIFY(!doc().motionSource().mapping.find(limb));

        // Play: the character moves.
        studio::TimelineWidget& timeline = window().timeline();
        timeline.keys().setCurrentTime(0.0);
        const auto start = view().posedJointPositions(0);
        timeline.setPlaying(true);
        QTest::qWait(300);
        timeline.setPlaying(false);
        const auto now = view().posedJointPositions(0);
        double change = 0.0;
        for (size_t j = 0; j < now.size(); ++j)
            change = std::max(change, (now[j] - start[j]).norm());
        QVERIFY2(change > 1.0, qPrintable(QString::number(change)));

        // Undo takes the whole retarget back.
        doc().undoStack().undo();
        QVERIFY(doc().motionSource().empty());
        QVERIFY(doc().animation().rotations.empty() || doc().animation().rotations[1].empty());
    }

    // The Motion box and the groups' view boxes say what they choose by value, not by place:
    // the choice goes into the retarget's parameters, and a project brings it back.
    void motionChoicesRoundTripByValue() {
        QVERIFY(window().openFile(sample("doll")));
        QVERIFY(window().importMotion(QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh"));
        studio::MotionPanel& motion = window().motionPanel();
        auto* plane = motion.findChild<QComboBox*>("motionPlane");
        auto* arms = motion.findChild<QComboBox*>("view-arms");
        QVERIFY(plane && arms);
        QCOMPARE(plane->count(), 4);
        const struct {
            studio::MotionPlaneChoice choice;
            anim::RetargetPlane plane;
            anim::SketchView view;
        } cases[] = {
            {studio::MotionPlaneChoice::SketchSide, anim::RetargetPlane::Sketch,
             anim::SketchView::Side},
            {studio::MotionPlaneChoice::Full3D, anim::RetargetPlane::Full3D,
             anim::SketchView::Auto},
            {studio::MotionPlaneChoice::SketchFront, anim::RetargetPlane::Sketch,
             anim::SketchView::Front},
        };
        for (const auto& c : cases) {
            plane->setCurrentIndex(plane->findData(int(c.choice)));
            QCOMPARE(motion.params().plane, c.plane);
            QCOMPARE(motion.params().view, c.view);
        }
        arms->setCurrentIndex(arms->findData(int(anim::SketchView::Side)));
        QCOMPARE(motion.mapping().views[anim::LimbGroup::Arms], anim::SketchView::Side);
        QVERIFY(motion.retarget());
        QCOMPARE(doc().motionSource().params.view, anim::SketchView::Front);
        QCOMPARE(doc().motionSource().mapping.views[anim::LimbGroup::Arms], anim::SketchView::Side);
        // Saved and opened again: the boxes show the same choices.
        QTemporaryDir dir;
        const QString path = dir.filePath("walk.inkrig");
        QVERIFY(window().saveTo(path));
        QVERIFY(window().openFile(sample("doll")));
        QVERIFY(window().openFile(path));
        QCOMPARE(studio::MotionPlaneChoice(plane->currentData().toInt()),
                 studio::MotionPlaneChoice::SketchFront);
        QCOMPARE(anim::SketchView(arms->currentData().toInt()), anim::SketchView::Side);
    }

    // Leg roles in the Motion tab: a role set on a leg's row makes the mapping again with it,
    // the body plan says so, the retarget and the project keep it; roles that do not go
    // together are refused with a message and the box goes back.
    // View ▸ Show Weights by a joint's name (what --weights does): the joint is selected and
    // the weights shown; a name the drawing lacks changes nothing and lists the joints.
    void weightsOfAJointAreShownByName() {
        QVERIFY(window().openFile(sample("doll")));
        studio::ViewportWidget& view = window().viewport();
        view.setWeightsVisible(false);
        QVERIFY(window().showWeightsOf("limb_2_joint_1"));
        QVERIFY(view.weightsVisible());
        const studio::JointRef selected = view.selectedJoint();
        QCOMPARE(selected.shape, 0);
        QCOMPARE(window().document().rigs()[0].skeleton.joints[size_t(selected.joint)].name,
                 std::string("limb_2_joint_1"));
        // Its weights: one a vertex, in [0, 1], over half on its upper arm (bone heat blends
        // the doll's short upper arm with the joints around it: 0.85 at most).
        const std::vector<float> weights = window().document().rigs()[0].weights.of(selected.joint);
        QCOMPARE(weights.size(), window().document().model().shapes[0].surface.positions.size());
        qInfo("largest weight %.3f", double(*std::max_element(weights.begin(), weights.end())));
        QVERIFY(*std::max_element(weights.begin(), weights.end()) > 0.5f);
        QVERIFY(*std::min_element(weights.begin(), weights.end()) >= 0.0f);
        const auto refused = window().showWeightsOf("no_such_joint");
        QVERIFY(!refused);
        QVERIFY2(refused.error().message.find("limb_2_joint_1") != std::string::npos,
                 refused.error().message.c_str());
        QVERIFY(view.selectedJoint() == selected);
        view.setWeightsVisible(false);
    }

    void legRolesAreEditedInTheMotionTab() {
        QVERIFY(window().openFile(sample("deer")));
        QVERIFY(window().importMotion(QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh"));
        // The window's panel (the test opens a second window).
        const auto panel = [&]() -> studio::MotionPanel& { return window().motionPanel(); };
        const auto roleBox = [&](const QString& joint) -> QComboBox* {
            for (int row = 0; row < panel().table().rowCount(); ++row)
                if (panel().table().item(row, 0)->text() == joint)
                    return qobject_cast<QComboBox*>(panel().table().cellWidget(row, 5));
            return nullptr;
        };
        const auto setRole = [&](const QString& joint, int role) {
            QComboBox* box = roleBox(joint);
            QVERIFY(box);
            box->setCurrentIndex(box->findData(role));
            QCoreApplication::processEvents();  // the change is applied queued
        };
        QVERIFY(roleBox("root") && !roleBox("root")->isEnabled());
        const auto before = panel().mapping().joints;
        for (const char* joint : {"limb_9_joint_1", "limb_1_joint_1"})
            setRole(joint, int(anim::LegRole::Hind));
        for (const char* joint : {"limb_7_joint_3", "limb_8_joint_1"})
            setRole(joint, int(anim::LegRole::Front));
        QCOMPARE(panel().mapping().legRoles.size(), size_t(4));
        QVERIFY(panel().mapping().joints != before);
        QCOMPARE(panel().bodyPlan().headDirection.x(), -1.0);
        const QLabel* info = panel().findChild<QLabel*>("motionInfo");
        QVERIFY2(info->text().contains("by hand"), qPrintable(info->text()));
        QVERIFY2(info->text().contains("Legs: front limb_8_joint_1, limb_7_joint_3"),
                 qPrintable(info->text()));
        // The boxes show the roles after the table is made again.
        QCOMPARE(roleBox("limb_7_joint_3")->currentData().toInt(), int(anim::LegRole::Front));
        // Left among front and hind: refused, nothing changed, the box as it was.
        const auto roles = panel().mapping().legRoles;
        setRole("limb_2_joint_1", int(anim::LegRole::Left));
        QCOMPARE(panel().mapping().legRoles, roles);
        QCOMPARE(roleBox("limb_2_joint_1")->currentData().toInt(), -1);
        // Retargeted, saved and opened again: the roles are the project's.
        QVERIFY(panel().retarget());
        QCOMPARE(doc().motionSource().mapping.legRoles, roles);
        QTemporaryDir dir;
        QVERIFY(window().saveTo(dir.filePath("deer.inkrig")));
        // In a window that never saw them, as when the studio starts with the project.
        m_window = std::make_unique<MainWindow>();
        m_window->show();
        QVERIFY(window().openFile(dir.filePath("deer.inkrig")));
        QCOMPARE(panel().mapping().legRoles, roles);
        info = panel().findChild<QLabel*>("motionInfo");
        QCOMPARE(roleBox("limb_9_joint_1")->currentData().toInt(), int(anim::LegRole::Hind));
        QVERIFY2(info->text().contains("by hand"), qPrintable(info->text()));
        // Back to as found: the plan's own roles again.
        for (const anim::LegRoleEdit& role : roles)
            setRole(QString::fromStdString(role.joint), -1);
        QVERIFY(panel().mapping().legRoles.empty());
        QVERIFY(!info->text().contains("by hand"));
    }

    // View > Follow the Character: while the walk travels, the camera's target moves with the
    // root; off, the camera stays where it was.
    void followMovesTheViewWithTheCharacter() {
        QVERIFY(window().openFile(sample("doll")));
        QVERIFY(window().importMotion(QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh"));
        QVERIFY(window().motionPanel().retarget());
        QAction* follow = nullptr;
        for (QAction* action : window().findChildren<QAction*>())
            if (action->text() == "F&ollow the Character")
                follow = action;
        QVERIFY(follow);
        QVERIFY(follow->isCheckable());
        auto& keys = window().timeline().keys();
        const double end = doc().animation().length;
        for (const bool on : {false, true}) {
            follow->setChecked(on);
            QCOMPARE(view().following(), on);
            keys.setCurrentTime(0.0);
            const Eigen::Vector3d target = view().camera().target;
            const geometry::Vec3 root = view().posedJointPositions(0)[0];
            keys.setCurrentTime(end);
            const geometry::Vec3 travelled = view().posedJointPositions(0)[0] - root;
            const Eigen::Vector3d moved = view().camera().target - target;
            qInfo("follow %s: the root travels %.1f, the camera's target %.1f", on ? "on" : "off",
                  travelled.norm(), moved.norm());
            QVERIFY2(travelled.norm() > 20.0, "the walk does not travel");
            if (on)
                QVERIFY((moved - travelled).norm() < 1e-6 * travelled.norm() + 1e-9);
            else
                QCOMPARE(moved.norm(), 0.0);
        }
        follow->setChecked(false);
    }

    void droppingAMotionFileImportsItAndKeepsTheDrawing() {
        QVERIFY(window().openFile(sample("doll")));
        const QByteArray before = test::fingerprint(doc().state());
        QMimeData data;
        data.setUrls({QUrl::fromLocalFile(QString(INKRIG_RESOURCES_DIR) + "/motions/jump.bvh")});
        QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &data, Qt::LeftButton,
                              Qt::NoModifier);
        QApplication::sendEvent(&window(), &enter);
        QVERIFY(enter.isAccepted());
        QApplication::sendEvent(&window(), &drop);
        QVERIFY(window().motionPanel().hasMotion());
        QCOMPARE(QFileInfo(window().motionPanel().motionPath()).fileName(), QString("jump.bvh"));
        // The drawing is still the one open: a motion file is not opened as a project.
        QCOMPARE(test::fingerprint(doc().state()), before);
        QVERIFY(!view().motionPreview().empty());
    }

    void parametersPanelChangesAreUndoable() {
        QVERIFY(window().openFile(sample("doll")));
        auto* amount = window().findChild<QDoubleSpinBox*>("inflationAmount");
        QVERIFY(amount);
        amount->setValue(0.6);
        QCOMPARE(doc().inflationParams().amount, 0.6);
        QCOMPARE(doc().undoStack().undoText(), QString("Change Inflation"));
        doc().undoStack().undo();
        QCOMPARE(amount->value(), 1.0);  // the field follows the document
    }

    // Help > About: the version, every library's version, the plugins and the examples.
    // $INKRIG_UI_PICTURES names a folder to keep pictures of the box and the menu in.
    void aboutBoxStatesTheVersions() {
        const std::unique_ptr<QMessageBox> box(window().createAboutBox());
        const QString text = box->text();
        for (const QString& expected :
             {QString("Inkrig Studio ") + inkrig::kVersion, QString("Qt 6."), QString("VTK 9."),
              QString("CGAL 5."), QString("Eigen 3."), QString("Clipper 6."),
              QString("libinkrig_bvh_plugin.so"), QString(INKRIG_RESOURCES_DIR)})
            QVERIFY2(text.contains(expected), qPrintable(expected + " not in " + text));
        bool found = false;
        for (QAction* menu : window().menuBar()->actions())
            if (menu->text() == "&Help")
                for (QAction* action : menu->menu()->actions())
                    found |= action->text() == "&About Inkrig Studio";
        QVERIFY(found);
        box->show();
        QVERIFY(QTest::qWaitForWindowExposed(box.get()));
        if (const QString folder = qEnvironmentVariable("INKRIG_UI_PICTURES"); !folder.isEmpty())
            QVERIFY(box->grab().save(folder + "/about.png"));
    }

    // File > Open Example: the bundled sketches open as new, unsaved projects and the clips go
    // to the Motion panel.
    void openExampleListsTheSketchesAndClips() {
        QMenu& examples = window().examplesMenu();
        QVERIFY(examples.isEnabled());
        QStringList titles;
        QAction* doll = nullptr;
        QAction* walk = nullptr;
        for (QAction* action : examples.actions()) {
            titles << action->text();
            if (action->text() == "Doll")
                doll = action;
            if (action->text() == "Walk (motion clip)")
                walk = action;
        }
        for (const QString title :
             {"Sketches", "Sea Star", "Desk Lamp", "Motion Clips", "Jump (motion clip)"})
            QVERIFY2(titles.contains(title), qPrintable(titles.join(", ")));
        QVERIFY(doll && walk);
        if (const QString folder = qEnvironmentVariable("INKRIG_UI_PICTURES"); !folder.isEmpty()) {
            examples.popup(window().mapToGlobal(QPoint(40, 40)));
            QVERIFY(QTest::qWaitForWindowExposed(&examples));
            QVERIFY(examples.grab().save(folder + "/open-example.png"));
            examples.hide();
        }
        doll->trigger();
        QCOMPARE(doc().strokes().size(), size_t(1));
        QVERIFY(!doc().rigs().empty());
        QVERIFY(doc().filePath().isEmpty());  // the installed file is never saved over
        walk->trigger();
        QVERIFY(window().motionPanel().hasMotion());
    }
};

int main(int argc, char** argv) {
    QTemporaryDir home;
    qputenv("XDG_CONFIG_HOME", home.filePath("config").toLocal8Bit());
    qputenv("XDG_DATA_HOME", home.filePath("data").toLocal8Bit());
    qputenv("INKRIG_RECOVERY_DIR", home.filePath("recovery").toLocal8Bit());
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Inkrig");
    QApplication::setApplicationName("Inkrig Studio Test");
    StudioTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_studio.moc"
