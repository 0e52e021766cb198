#include "main_window.h"

#include <cstdio>

#include <QActionGroup>
#include <QApplication>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoView>
#include <QVBoxLayout>

#include "message_log.h"
#include "motion_panel.h"
#include "properties_panel.h"
#include "timeline_widget.h"

namespace inkrig::studio {
namespace {

constexpr auto kAutosaveInterval = std::chrono::seconds(30);

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(tr("Inkrig Studio"));
    setAcceptDrops(true);
    // Motion importers come from plugins; one that does not load is reported and skipped.
    m_plugins = std::make_unique<plugins::PluginRegistry>();
    auto* centre = new QWidget(this);
    m_messageBar = new MessageBar(centre);
    m_viewport = new ViewportWidget(m_document, m_runner, centre);
    auto* centreLayout = new QVBoxLayout(centre);
    centreLayout->setContentsMargins(0, 0, 0, 0);
    centreLayout->setSpacing(0);
    centreLayout->addWidget(m_messageBar);
    centreLayout->addWidget(m_viewport, 1);
    setCentralWidget(centre);
    createActions();
    createDocks();

    m_rebuildLabel = new QLabel(tr("Ready"));
    statusBar()->addPermanentWidget(m_rebuildLabel);
    connect(&m_runner, &CommandRunner::succeeded, this, [this](const QString& what, double ms) {
        m_rebuildLabel->setText(tr("%1: %2 ms").arg(what).arg(ms, 0, 'f', 1));
    });
    connect(&m_runner, &CommandRunner::failed, this,
            [this](const QString& what, const QString& why) {
                statusBar()->showMessage(tr("%1 refused: %2").arg(what, why), 8000);
                report(tr("%1 refused").arg(what), {why}, false);
            });
    connect(&m_document, &document::Document::editsDropped, this, [this](const QStringList& why) {
        statusBar()->showMessage(tr("Joint edits dropped: %1").arg(why.join("; ")), 10000);
        report(tr("Joint edits dropped"), why);
    });
    connect(m_viewport, &ViewportWidget::jointSelected, m_properties,
            &PropertiesPanel::setSelectedJoint);
    connect(&m_document.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(&m_document, &document::Document::filePathChanged, this, &MainWindow::updateTitle);
    connect(&m_document, &document::Document::changed, this, &MainWindow::updateActions);

    // Autosave into a recovery file of this session, locked while the session runs so that a
    // second studio does not offer it for recovery.
    QDir().mkpath(recoveryDirectory());
    const QString recovery = QDir(recoveryDirectory())
                                 .filePath(QStringLiteral("session-%1-%2.inkrig-recovery")
                                               .arg(QCoreApplication::applicationPid())
                                               .arg(QDateTime::currentMSecsSinceEpoch()));
    m_recoveryLock = std::make_unique<QLockFile>(recovery + ".lock");
    m_recoveryLock->tryLock(0);
    QSettings settings;
    const int seconds = settings.value("autosave/seconds", int(kAutosaveInterval.count())).toInt();
    m_autosaver = std::make_unique<document::Autosaver>(m_document, recovery,
                                                        std::chrono::seconds(std::max(seconds, 1)));
    connect(m_autosaver.get(), &document::Autosaver::recoveryFailed, this,
            [this](const QString& why) {
                statusBar()->showMessage(tr("Autosave failed: %1").arg(why), 10000);
                report(tr("Autosave failed"), {why});
            });

    restoreGeometry(settings.value("window/geometry").toByteArray());
    if (!restoreState(settings.value("window/state").toByteArray())) {
        // A first start: room for a dozen timeline rows, once the window has its size.
        QTimer::singleShot(0, this, [this] {
            if (auto* timeline = findChild<QDockWidget*>("timeline"))
                resizeDocks({timeline}, {std::min(m_timeline->sizeHint().height(), height() / 3)},
                            Qt::Vertical);
        });
    }
    m_showSkeleton->setChecked(settings.value("view/skeleton", true).toBool());
    m_showWeights->setChecked(settings.value("view/weights", false).toBool());
    m_follow->setChecked(settings.value("view/follow", false).toBool());
    setTool(static_cast<Tool>(settings.value("tools/current", int(Tool::Sketch)).toInt()));
    if (!m_viewport->has3D())
        statusBar()->showMessage(tr("No display: the 3D view is off; everything else works."));
    if (!m_plugins->failures().empty()) {
        QStringList failures;
        for (const auto& failure : m_plugins->failures())
            failures << failure.message;
        statusBar()->showMessage(tr("Plugins not loaded: %1").arg(failures.join("; ")), 15000);
        report(tr("Plugins not loaded"), failures);
    }
    updateTitle();
    updateActions();
}

MainWindow::~MainWindow() = default;

QString MainWindow::recoveryDirectory() {
    const QString fromEnvironment = qEnvironmentVariable("INKRIG_RECOVERY_DIR");
    return fromEnvironment.isEmpty() ? document::Autosaver::defaultRecoveryDirectory()
                                     : fromEnvironment;
}

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New"), QKeySequence::New, this, &MainWindow::newDocument);
    file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::openDialog);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    m_examplesMenu = file->addMenu(tr("Open E&xample"));
    m_examplesMenu->setObjectName("examplesMenu");
    rebuildExamplesMenu();
    file->addAction(tr("&Import Outline…"), QKeySequence(tr("Ctrl+I")), this,
                    &MainWindow::importDialog);
    file->addAction(tr("Import &Motion…"), QKeySequence(tr("Ctrl+M")), this,
                    &MainWindow::importMotionDialog);
    file->addSeparator();
    file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
    file->addAction(tr("Save &As…"), QKeySequence(tr("Ctrl+Shift+S")), this,
                    &MainWindow::saveAsDialog);
    file->addAction(tr("&Export…"), QKeySequence(tr("Ctrl+E")), this, &MainWindow::exportDialog);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    rebuildRecentMenu();

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    m_undo = m_document.undoStack().createUndoAction(this, tr("&Undo"));
    m_undo->setShortcut(QKeySequence::Undo);
    m_redo = m_document.undoStack().createRedoAction(this, tr("&Redo"));
    m_redo->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
    edit->addAction(m_undo);
    edit->addAction(m_redo);
    addAction(m_undo);  // the shortcuts work wherever the focus is in the window
    addAction(m_redo);
    edit->addSeparator();
    edit->addAction(tr("Reset &Pose"), QKeySequence(tr("Alt+R")), this, [this] {
        m_runner.run(tr("Reset Pose"), [&] { return m_document.resetPose(); });
    });
    edit->addAction(tr("Recompute S&keleton"), this, [this] {
        m_runner.run(tr("Compute Skeleton"), [&] { return m_document.computeSkeleton(); });
    });
    edit->addSeparator();
    m_liveUpdate = edit->addAction(tr("&Live Update"));
    m_liveUpdate->setCheckable(true);
    m_liveUpdate->setChecked(true);
    connect(m_liveUpdate, &QAction::toggled, this, [this](bool live) {
        m_document.setLiveUpdate(live);
        updateActions();
    });
    m_rebuild = edit->addAction(tr("Re&build Surface"), QKeySequence(tr("Ctrl+R")), this, [this] {
        m_runner.run(tr("Rebuild Surface"), [&] { return m_document.rebuildSurface(); });
    });

    QToolBar* tools = addToolBar(tr("Tools"));
    tools->setObjectName("tools");
    m_tools = new QActionGroup(this);
    auto addTool = [&](Tool tool, const QString& name, const QString& key, const QString& tip) {
        QAction* action = tools->addAction(name);
        action->setCheckable(true);
        action->setShortcut(QKeySequence(key));
        action->setToolTip(tr("%1 (%2)").arg(tip, key));
        m_tools->addAction(action);
        connect(action, &QAction::triggered, this, [this, tool] { setTool(tool); });
        m_toolActions[tool] = action;
    };
    addTool(Tool::Sketch, tr("Sketch"), "S", tr("Draw closed outline strokes"));
    addTool(Tool::Erase, tr("Erase"), "E",
            tr("Remove the stroke under the pointer (or use the pen's eraser)"));
    addTool(Tool::Pose, tr("Pose"), "P", tr("Drag a joint to turn its part"));
    addTool(Tool::EditJoints, tr("Edit Joints"), "J",
            tr("Drag joints along the spine, click the spine to add one, Delete to remove"));

    QMenu* view = m_viewMenu = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Front"), QKeySequence(tr("1")), this,
                    [this] { m_viewport->setView(viewport::ViewPreset::Front); });
    view->addAction(tr("&Side"), QKeySequence(tr("3")), this,
                    [this] { m_viewport->setView(viewport::ViewPreset::Side); });
    view->addAction(tr("&Top"), QKeySequence(tr("7")), this,
                    [this] { m_viewport->setView(viewport::ViewPreset::Top); });
    view->addAction(tr("Frame &All"), QKeySequence(tr("Home")), this,
                    [this] { m_viewport->frameAll(); });
    m_orthographic = view->addAction(tr("&Orthographic"));
    m_orthographic->setShortcut(QKeySequence(tr("5")));
    m_orthographic->setCheckable(true);
    connect(m_orthographic, &QAction::toggled, this, [this](bool on) {
        m_viewport->camera().orthographic = on;
        m_viewport->update();
        m_viewport->frameAll();
    });
    m_follow = view->addAction(tr("F&ollow the Character"));
    m_follow->setShortcut(QKeySequence(tr("F")));
    m_follow->setCheckable(true);
    m_follow->setToolTip(tr("The view moves with the character while it plays"));
    connect(m_follow, &QAction::toggled, m_viewport, &ViewportWidget::setFollow);
    m_showSkeleton = view->addAction(tr("Show S&keleton"));
    m_showSkeleton->setCheckable(true);
    connect(m_showSkeleton, &QAction::toggled, m_viewport, &ViewportWidget::setSkeletonVisible);
    m_showWeights = view->addAction(tr("Show &Weights"));
    m_showWeights->setShortcut(QKeySequence(tr("Shift+W")));
    m_showWeights->setCheckable(true);
    m_showWeights->setToolTip(
        tr("Colour the skin by the selected joint's weights, blue 0 to red 1"));
    connect(m_showWeights, &QAction::toggled, m_viewport, &ViewportWidget::setWeightsVisible);
    for (QAction* action : view->actions())
        addAction(action);
    view->addSeparator();
}

Result<void> MainWindow::showWeightsOf(const QString& joint) {
    const std::string name = joint.toStdString();
    std::string names;
    const auto& rigs = m_document.rigs();
    for (size_t s = 0; s < rigs.size(); ++s)
        for (size_t j = 0; j < rigs[s].skeleton.joints.size(); ++j) {
            const std::string& candidate = rigs[s].skeleton.joints[j].name;
            if (candidate == name) {
                m_viewport->selectJoint({int(s), int(j)});
                m_showWeights->setChecked(true);
                return {};
            }
            if (names.size() < 400)
                names += (names.empty() ? "" : ", ") + candidate;
        }
    return fail(ErrorCode::InvalidParameter,
                "no joint named \"" + name + "\" in the drawing" +
                    (names.empty() ? std::string(" (it has no skeleton)")
                                   : " (its joints: " + names + ")"));
}

void MainWindow::createDocks() {
    auto* properties = new QDockWidget(tr("Properties"), this);
    properties->setObjectName("properties");
    m_properties = new PropertiesPanel(m_document, m_runner, properties);
    // Scrolled, so that the window fits a laptop's screen whatever the panels hold.
    auto* propertiesScroll = new QScrollArea(properties);
    propertiesScroll->setWidget(m_properties);
    propertiesScroll->setWidgetResizable(true);
    propertiesScroll->setFrameShape(QFrame::NoFrame);
    propertiesScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    properties->setWidget(propertiesScroll);
    addDockWidget(Qt::RightDockWidgetArea, properties);

    auto* history = new QDockWidget(tr("History"), this);
    history->setObjectName("history");
    auto* undoView = new QUndoView(&m_document.undoStack(), history);
    undoView->setEmptyLabel(tr("<empty document>"));
    history->setWidget(undoView);
    addDockWidget(Qt::RightDockWidgetArea, history);

    auto* timeline = new QDockWidget(tr("Timeline"), this);
    timeline->setObjectName("timeline");
    m_timeline = new TimelineWidget(m_document, m_runner, timeline);
    timeline->setWidget(m_timeline);
    addDockWidget(Qt::BottomDockWidgetArea, timeline);
    // Keying and playing work wherever the focus is in the window (pose in the view, press I,
    // as in Blender); a text field that is being typed in keeps its letters.
    QMenu* animation = menuBar()->addMenu(tr("&Animation"));
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Inkrig Studio"), this, [this] {
        const std::unique_ptr<QMessageBox> box(createAboutBox());
        box->exec();
    });
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
    QAction* insertKey = animation->addAction(tr("&Insert Key"), QKeySequence(tr("I")), this,
                                              [this] { m_timeline->keys().insertKeys(); });
    insertKey->setObjectName("insertKey");
    QAction* play =
        animation->addAction(tr("&Play / Pause"), QKeySequence(Qt::Key_Space), this,
                             [this] { m_timeline->setPlaying(!m_timeline->playing()); });
    play->setObjectName("playPause");
    addAction(insertKey);
    addAction(play);
    // The viewport shows the animation at the timeline's time, when there is one.
    auto showAnimation = [this] {
        if (m_document.animation().rotations.empty() || m_document.rigs().empty())
            m_viewport->setDisplayedPose(std::nullopt);
        else
            m_viewport->setDisplayedPose(
                m_document.animationPose(m_timeline->keys().currentTime()));
    };
    connect(m_timeline, &TimelineWidget::currentTimeChanged, this, showAnimation);
    connect(&m_document, &document::Document::changed, this,
            [showAnimation](document::Changes what) {
                if (what & (document::Change::Animation | document::Change::Skeleton))
                    showAnimation();
            });
    connect(m_viewport, &ViewportWidget::jointSelected, this, [this](JointRef joint) {
        m_timeline->keys().setSelectedJoint(joint.shape == 0 ? joint.joint : -1);
    });
    connect(&m_timeline->keys(), &KeyArea::jointPicked, this, [this](int joint) {
        m_viewport->selectJoint({0, joint});
    });
    // Posing happens at the timeline's time: on the animation's pose, keyed with auto-key.
    m_viewport->setPoseTimeSource([this]() -> std::optional<document::PoseTime> {
        return document::PoseTime{m_timeline->keys().currentTime(), m_timeline->autoKey()};
    });

    auto* motion = new QDockWidget(tr("Motion"), this);
    motion->setObjectName("motion");
    m_motion = new MotionPanel(m_document, m_runner, *m_plugins, motion);
    motion->setWidget(m_motion);
    addDockWidget(Qt::RightDockWidgetArea, motion);
    // One column of tabs, each with the window's full height: on a laptop's screen the
    // parameters, the mapping table and the history all stay usable.
    tabifyDockWidget(properties, motion);
    tabifyDockWidget(properties, history);
    properties->raise();
    connect(m_motion, &MotionPanel::statusMessage, this, [this](const QString& text) {
        statusBar()->showMessage(text, 10000);
        report(tr("Motion"), {text}, false);
    });
    connect(m_motion, &MotionPanel::previewChanged, this, &MainWindow::updateMotionPreview);
    connect(m_timeline, &TimelineWidget::currentTimeChanged, this,
            &MainWindow::updateMotionPreview);

    auto* messages = new QDockWidget(tr("Messages"), this);
    messages->setObjectName("messages");
    m_messages = new MessageLog(messages);
    messages->setWidget(m_messages);
    addDockWidget(Qt::RightDockWidgetArea, messages);
    tabifyDockWidget(properties, messages);
    properties->raise();
    connect(m_messageBar, &MessageBar::showAllRequested, this, [messages] {
        messages->show();
        messages->raise();
    });

    m_viewMenu->addAction(properties->toggleViewAction());
    m_viewMenu->addAction(messages->toggleViewAction());
    m_viewMenu->addAction(motion->toggleViewAction());
    m_viewMenu->addAction(history->toggleViewAction());
    m_viewMenu->addAction(timeline->toggleViewAction());
}

void MainWindow::setTool(Tool tool) {
    m_viewport->setTool(tool);
    if (auto it = m_toolActions.find(tool); it != m_toolActions.end())
        it->second->setChecked(true);
    QSettings().setValue("tools/current", int(tool));
}

void MainWindow::updateTitle() {
    const QString path = m_document.filePath();
    const QString name = path.isEmpty() ? tr("Untitled") : QFileInfo(path).fileName();
    setWindowTitle(tr("%1[*] — Inkrig Studio").arg(name));
    setWindowModified(!m_document.undoStack().isClean());
}

void MainWindow::updateActions() {
    m_rebuild->setEnabled(m_document.staleStage() != document::Stage::Current);
}

}  // namespace inkrig::studio
