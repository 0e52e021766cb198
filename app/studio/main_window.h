#pragma once

#include <memory>

#include <QLockFile>
#include <QMainWindow>

#include "command_runner.h"
#include "inkrig/document/autosave.h"
#include "inkrig/document/document.h"
#include "inkrig/plugins/plugin_registry.h"
#include "viewport_widget.h"

class QAction;
class QActionGroup;
class QLabel;
class QMenu;
class QMessageBox;

namespace inkrig::studio {

class MessageBar;
class MessageLog;
class MotionPanel;
class PropertiesPanel;
class TimelineWidget;

/// Inkrig Studio's main window: the viewport, the tool bar, the properties and history panels,
/// the menus with the usual shortcuts, recent files, settings kept between runs, autosave with
/// recovery after a crash, and a status bar saying what the last rebuild took.
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    document::Document& document() { return m_document; }
    ViewportWidget& viewport() { return *m_viewport; }
    CommandRunner& runner() { return m_runner; }
    TimelineWidget& timeline() { return *m_timeline; }
    MotionPanel& motionPanel() { return *m_motion; }
    const plugins::PluginRegistry& plugins() const { return *m_plugins; }
    const MessageLog& messages() const { return *m_messages; }
    const MessageBar& messageBar() const { return *m_messageBar; }
    /// Tells the user `lines` under `about`: in the Messages panel, and in the bar above the
    /// view until dismissed when `inBar`.
    void report(const QString& about, const QStringList& lines, bool inBar = true);
    /// Imports a motion-capture file into the Motion panel (through the plugins) and shows it.
    Result<void> importMotion(const QString& path);

    /// Opens a project (.inkrig) or imports an outline file, SVG or image as a new project.
    /// The work runs on a worker thread with a progress dialog; the window stays responsive.
    /// Returns when it is done. On failure the open document is untouched. What the file's
    /// reading changed (edits that no longer apply, specks dropped, outlines merged) is
    /// reported.
    Result<void> openFile(const QString& path);
    /// Selects the joint named `joint` (in the first shape that has one) and shows its weights
    /// on the skin (View ▸ Show Weights); refused, naming the drawing's joints, when there is
    /// no such joint.
    Result<void> showWeightsOf(const QString& joint);
    /// Saves the project (atomic, with a backup) and adds it to the recent files.
    Result<void> saveTo(const QString& path);
    /// Exports .glb (rigged, with the animation) or .obj/.ply/.stl, on a worker thread.
    Result<void> exportTo(const QString& path);
    /// Asks whether to restore recovery files left by a crash (once, at start).
    void offerRecovery();
    /// The last resort when something went wrong that nothing else caught (`why`): writes the
    /// recovery file now, when there is unsaved work, and waits for it, so that the next start
    /// offers it. Returns the file written, or an empty string when there was nothing to save.
    QString rescue(const QString& why);
    /// The folder recovery files go to: $INKRIG_RECOVERY_DIR, or the per-user data folder.
    static QString recoveryDirectory();
    QStringList recentFiles() const;
    /// The About box's text (rich text): the version, the libraries' versions, the motion
    /// plugins loaded and where the examples are.
    QString aboutText() const;
    /// The About box (Help ▸ About Inkrig Studio), not yet shown; the caller owns it.
    QMessageBox* createAboutBox();
    /// File ▸ Open Example: the installed sample sketches, then the motion clips.
    QMenu& examplesMenu() { return *m_examplesMenu; }

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    void createDocks();
    void updateTitle();
    void updateActions();
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void rebuildExamplesMenu();
    void openExample(const QString& path);
    bool maybeSave();
    void newDocument();
    void openDialog();
    void importDialog();
    bool save();
    bool saveAsDialog();
    void exportDialog();
    void importMotionDialog();
    void updateMotionPreview();
    void setTool(Tool tool);
    template <class Work>
    auto runInBackground(const QString& label, Work work);

    document::Document m_document;
    CommandRunner m_runner;
    std::unique_ptr<plugins::PluginRegistry> m_plugins;
    MotionPanel* m_motion = nullptr;
    ViewportWidget* m_viewport = nullptr;
    PropertiesPanel* m_properties = nullptr;
    TimelineWidget* m_timeline = nullptr;
    MessageLog* m_messages = nullptr;
    MessageBar* m_messageBar = nullptr;
    std::unique_ptr<document::Autosaver> m_autosaver;
    std::unique_ptr<QLockFile> m_recoveryLock;
    QLabel* m_rebuildLabel = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_examplesMenu = nullptr;
    QMenu* m_viewMenu = nullptr;
    QActionGroup* m_tools = nullptr;
    QAction* m_undo = nullptr;
    QAction* m_redo = nullptr;
    QAction* m_liveUpdate = nullptr;
    QAction* m_rebuild = nullptr;
    QAction* m_showSkeleton = nullptr;
    QAction* m_showWeights = nullptr;
    QAction* m_follow = nullptr;
    QAction* m_orthographic = nullptr;
    std::map<Tool, QAction*> m_toolActions;
};

}  // namespace inkrig::studio
