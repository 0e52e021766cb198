// The window's files: opening, importing, saving and exporting (in the background, with
// progress), the recent and example files, recovery after a crash, closing, and files dropped
// on the window (drawings and motion clips).
#include "main_window.h"

#include <cstdio>

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <QtConcurrent/QtConcurrentRun>

#include "example_files.h"
#include "inkrig/document/document_files.h"
#include "message_log.h"
#include "motion_panel.h"
#include "timeline_widget.h"
#include "version_text.h"

namespace inkrig::studio {
namespace {

constexpr int kMaxRecentFiles = 10;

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
    settings.setValue("view/weights", m_showWeights->isChecked());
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
