#include "main_window.h"

#include <cstdio>

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoView>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "example_files.h"
#include "inkrig/document/document_files.h"
#include "inkrig/document/project_file.h"
#include "inkrig/document/write_mesh_file.h"
#include "inkrig/document/write_rigged_gltf.h"
#include "inkrig/io/read_outlines.h"
#include "inkrig/viewport/scene_renderer.h"
#include "message_log.h"
#include "motion_panel.h"
#include "properties_panel.h"
#include "timeline_widget.h"
#include "version_text.h"

namespace inkrig::studio {
namespace {

constexpr int kMaxRecentFiles = 10;
constexpr auto kAutosaveInterval = std::chrono::seconds(30);

QString errorText(const Error& error) {
    return QString::fromStdString(error.message);
}

QStringList warningTexts(const std::vector<std::string>& warnings) {
    QStringList texts;
    for (const std::string& warning : warnings)
        texts << QString::fromStdString(warning);
    return texts;
}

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
    for (QAction* action : view->actions())
        addAction(action);
    view->addSeparator();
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

// ---- Files

template <class Work>
auto MainWindow::runInBackground(const QString& label, Work work) {
    using ResultType = std::invoke_result_t<Work>;
    QFutureWatcher<ResultType> watcher;
    QEventLoop loop;
    connect(&watcher, &QFutureWatcherBase::finished, &loop, &QEventLoop::quit);
    QProgressDialog progress(label, QString(), 0, 0, this);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(400);  // quick work shows no dialog at all
    progress.setCancelButton(nullptr);
    watcher.setFuture(QtConcurrent::run(std::move(work)));
    if (!watcher.isFinished())
        loop.exec();
    progress.reset();
    return watcher.result();
}

Result<void> MainWindow::openFile(const QString& path) {
    const bool project = QFileInfo(path).suffix().toLower() == "inkrig";
    const QString label = tr("Opening %1…").arg(QFileInfo(path).fileName());
    auto state = runInBackground(label, [path, project] {
        return project ? document::loadProject(path) : document::importOutlines(path);
    });
    if (!state)
        return std::unexpected(state.error());
    m_document.resetToState(std::move(state->state));
    if (project) {
        m_document.setFilePath(path);
        addRecentFile(path);
    } else {
        m_document.setFilePath(QString());
        m_document.undoStack().resetClean();  // an import is a new, unsaved project
    }
    m_viewport->setView(viewport::ViewPreset::Front);
    m_viewport->frameAll();
    // A retargeted project shows its mapping (and its clip beside the character).
    if (!m_document.motionSource().empty())
        if (auto* dock = findChild<QDockWidget*>("motion"))
            dock->raise();
    statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 5000);
    report(tr("Opened %1").arg(QFileInfo(path).fileName()), warningTexts(state->warnings));
    return {};
}

void MainWindow::report(const QString& about, const QStringList& lines, bool inBar) {
    if (lines.isEmpty())
        return;
    m_messages->add(about, lines);
    if (inBar)
        m_messageBar->showMessages(about, lines);
}

Result<void> MainWindow::saveTo(const QString& path) {
    if (auto saved = m_document.save(path); !saved)
        return saved;
    addRecentFile(path);
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 5000);
    return {};
}

Result<void> MainWindow::exportTo(const QString& path) {
    // The state's parts are immutable: the worker reads them while the user goes on.
    const document::DocumentState state = m_document.state();
    return runInBackground(tr("Exporting %1…").arg(QFileInfo(path).fileName()),
                           [state, path] { return document::exportState(state, path); });
}

QStringList MainWindow::recentFiles() const {
    return QSettings().value("files/recent").toStringList();
}

void MainWindow::addRecentFile(const QString& path) {
    QStringList files = recentFiles();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    QSettings().setValue("files/recent", files);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    m_recentMenu->clear();
    const QStringList files = recentFiles();
    for (const QString& path : files) {
        m_recentMenu
            ->addAction(QFileInfo(path).fileName(), this,
                        [this, path] {
                            if (!maybeSave())
                                return;
                            if (auto opened = openFile(path); !opened)
                                QMessageBox::warning(this, tr("Open Recent"),
                                                     errorText(opened.error()));
                        })
            ->setToolTip(path);
    }
    m_recentMenu->setEnabled(!files.isEmpty());
}

bool MainWindow::maybeSave() {
    if (m_document.undoStack().isClean())
        return true;
    const auto answer = QMessageBox::question(
        this, tr("Unsaved changes"), tr("Save the changes to the drawing first?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel)
        return false;
    return answer == QMessageBox::Discard || save();
}

void MainWindow::newDocument() {
    if (!maybeSave())
        return;
    m_document.resetToState(document::DocumentState::empty());
    m_document.setFilePath(QString());
    m_viewport->frameAll();
}

namespace {

// "sea_star" → "Sea Star".
QString exampleTitle(const QString& path) {
    QStringList words = QFileInfo(path).completeBaseName().split('_', Qt::SkipEmptyParts);
    for (QString& word : words)
        word[0] = word[0].toUpper();
    return words.join(' ');
}

}  // namespace

void MainWindow::rebuildExamplesMenu() {
    m_examplesMenu->clear();
    const QStringList sketches = exampleSketches(), motions = exampleMotions();
    if (!sketches.isEmpty())
        m_examplesMenu->addSection(tr("Sketches"));
    for (const QString& path : sketches)
        m_examplesMenu->addAction(exampleTitle(path), this, [this, path] { openExample(path); })
            ->setStatusTip(path);
    if (!motions.isEmpty())
        m_examplesMenu->addSection(tr("Motion Clips"));
    for (const QString& path : motions)
        m_examplesMenu
            ->addAction(tr("%1 (motion clip)").arg(exampleTitle(path)), this,
                        [this, path] { openExample(path); })
            ->setStatusTip(path);
    m_examplesMenu->setEnabled(!sketches.isEmpty() || !motions.isEmpty());
    if (!m_examplesMenu->isEnabled())
        m_examplesMenu->setToolTip(tr("No examples are installed (share/inkrig)"));
}

// A sketch opens as a new, unsaved project (the installed file is never written); a clip goes
// to the Motion panel, ready to retarget onto the drawing.
void MainWindow::openExample(const QString& path) {
    const bool motion = QFileInfo(path).suffix().toLower() == "bvh";
    if (motion) {
        if (auto imported = importMotion(path); !imported)
            QMessageBox::warning(this, tr("Open Example"), errorText(imported.error()));
        return;
    }
    if (!maybeSave())
        return;
    if (auto opened = openFile(path); !opened)
        QMessageBox::warning(this, tr("Open Example"), errorText(opened.error()));
}

QString MainWindow::aboutText() const {
    QStringList plugins;
    for (const QString& file : m_plugins->loadedFiles())
        plugins << file.toHtmlEscaped();
    const QString examples = findResourceDirectory();
    return tr("<h3>Inkrig Studio %1</h3>"
              "<p>Sketch an outline; get a rigged, animated 3D character.</p>"
              "<p><b>Libraries:</b> %2, VTK %3.</p>"
              "<p><b>Motion plugins:</b> %4</p>"
              "<p><b>Examples:</b> %5</p>")
        .arg(QString::fromLatin1(kVersion), coreLibraryVersions().toHtmlEscaped(),
             QString::fromStdString(viewport::SceneRenderer::vtkLibraryVersion()),
             plugins.isEmpty() ? tr("none found") : plugins.join("<br>"),
             examples.isEmpty() ? tr("none installed") : examples.toHtmlEscaped());
}

QMessageBox* MainWindow::createAboutBox() {
    auto* box = new QMessageBox(this);
    box->setWindowTitle(tr("About Inkrig Studio"));
    box->setTextFormat(Qt::RichText);
    box->setText(aboutText());
    const QIcon icon = QApplication::windowIcon();
    if (!icon.isNull())
        box->setIconPixmap(icon.pixmap(96, 96));
    box->setStandardButtons(QMessageBox::Ok);
    return box;
}

void MainWindow::openDialog() {
    if (!maybeSave())
        return;
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open"), QString(),
                                     tr("Projects and outlines (*.inkrig *.json *.svg *.png *.gif "
                                        "*.jpg *.jpeg);;All files (*)"));
    if (path.isEmpty())
        return;
    if (auto opened = openFile(path); !opened)
        QMessageBox::warning(this, tr("Open"), errorText(opened.error()));
}

void MainWindow::importDialog() {
    if (!maybeSave())
        return;
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Import Outline"), QString(),
                                     tr("Outlines (*.json *.svg *.png *.gif *.jpg *.jpeg)"));
    if (path.isEmpty())
        return;
    if (auto opened = openFile(path); !opened)
        QMessageBox::warning(this, tr("Import Outline"), errorText(opened.error()));
}

bool MainWindow::save() {
    if (m_document.filePath().isEmpty())
        return saveAsDialog();
    if (auto saved = saveTo(m_document.filePath()); !saved) {
        QMessageBox::warning(this, tr("Save"), errorText(saved.error()));
        return false;
    }
    return true;
}

bool MainWindow::saveAsDialog() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save As"), m_document.filePath(),
                                                tr("Inkrig projects (*.inkrig)"));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += ".inkrig";
    if (auto saved = saveTo(path); !saved) {
        QMessageBox::warning(this, tr("Save As"), errorText(saved.error()));
        return false;
    }
    return true;
}

void MainWindow::exportDialog() {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export"), QString(),
                                     tr("glTF binary, rigged (*.glb);;Wavefront OBJ "
                                        "(*.obj);;Stanford PLY (*.ply);;STL (*.stl)"));
    if (path.isEmpty())
        return;
    if (auto exported = exportTo(path); !exported)
        QMessageBox::warning(this, tr("Export"), errorText(exported.error()));
    else
        statusBar()->showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()), 5000);
}

void MainWindow::offerRecovery() {
    for (const QString& file : document::Autosaver::findRecoveryFiles(recoveryDirectory())) {
        if (file == m_autosaver->recoveryPath())
            continue;
        QLockFile lock(file + ".lock");
        if (!lock.tryLock(0))
            continue;  // another studio is running with it
        const QString when =
            QFileInfo(file).lastModified().toString(QLocale().dateTimeFormat(QLocale::ShortFormat));
        const auto answer = QMessageBox::question(
            this, tr("Recover unsaved work"),
            tr("Inkrig did not close properly. Restore the unsaved drawing autosaved at %1?")
                .arg(when),
            QMessageBox::Yes | QMessageBox::Discard | QMessageBox::Ignore, QMessageBox::Yes);
        if (answer == QMessageBox::Ignore)
            continue;
        if (answer == QMessageBox::Yes) {
            auto restored = m_document.restoreRecovery(file);
            if (!restored) {
                QMessageBox::warning(this, tr("Recover"), errorText(restored.error()));
                continue;
            }
            report(tr("Recovered unsaved work"), warningTexts(*restored));
            m_viewport->frameAll();
        }
        QFile::remove(file);
        lock.unlock();
        QFile::remove(file + ".lock");
        if (answer == QMessageBox::Yes)
            break;
    }
}

QString MainWindow::rescue(const QString& why) {
    std::fprintf(stderr, "inkrig-studio: %s\n", qPrintable(why));
    if (m_document.undoStack().isClean())
        return {};
    m_autosaver->writeNow();
    m_autosaver->waitForWrites();
    if (!QFileInfo::exists(m_autosaver->recoveryPath()))
        return {};
    std::fprintf(stderr,
                 "inkrig-studio: unsaved work kept in %s; it is offered at the next start\n",
                 qPrintable(m_autosaver->recoveryPath()));
    return m_autosaver->recoveryPath();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    settings.setValue("view/skeleton", m_showSkeleton->isChecked());
    settings.setValue("view/follow", m_follow->isChecked());
    m_autosaver->discard();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::updateMotionPreview() {
    m_viewport->setMotionPreview(m_motion->previewBones(m_timeline->keys().currentTime()));
}

Result<void> MainWindow::importMotion(const QString& path) {
    if (auto loaded = m_motion->loadMotion(path); !loaded)
        return loaded;
    if (auto* dock = findChild<QDockWidget*>("motion")) {
        dock->show();
        dock->raise();
    }
    statusBar()->showMessage(
        tr("Imported %1: check the mapping, then Retarget").arg(QFileInfo(path).fileName()), 8000);
    return {};
}

void MainWindow::importMotionDialog() {
    if (m_plugins->motionImporters().empty()) {
        QMessageBox::warning(this, tr("Import Motion"),
                             tr("No motion plugin is loaded (looked in %1).")
                                 .arg(m_plugins->searchPaths().join(", ")));
        return;
    }
    QSettings settings;
    const QString path = QFileDialog::getOpenFileName(this, tr("Import Motion"),
                                                      settings.value("paths/motion").toString(),
                                                      m_plugins->motionFileFilter());
    if (path.isEmpty())
        return;
    settings.setValue("paths/motion", QFileInfo(path).absolutePath());
    if (auto imported = importMotion(path); !imported)
        QMessageBox::warning(this, tr("Import Motion"), errorText(imported.error()));
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.front().isLocalFile())
        return;
    // A motion file goes to the Motion panel; anything else is opened as a drawing.
    const QString dropped = urls.front().toLocalFile();
    if (m_plugins->findMotionImporter(dropped)) {
        if (auto imported = importMotion(dropped); !imported)
            QMessageBox::warning(this, tr("Import Motion"), errorText(imported.error()));
        event->acceptProposedAction();
        return;
    }
    if (!maybeSave())
        return;
    if (auto opened = openFile(urls.front().toLocalFile()); !opened)
        QMessageBox::warning(this, tr("Open"), errorText(opened.error()));
    event->acceptProposedAction();
}

}  // namespace inkrig::studio
