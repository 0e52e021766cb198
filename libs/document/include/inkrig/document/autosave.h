#pragma once

#include <chrono>

#include <QObject>
#include <QString>
#include <QStringList>
#include <QThreadPool>
#include <QTimer>

namespace inkrig::document {

class Document;

/// Keeps a recovery file of a document with unsaved changes, written in the background.
///
/// After a change that leaves the document modified, the autosaver waits `interval` (changes in
/// between are collected into one write), then writes the document's state to the recovery
/// file on a worker thread: a project file (atomic, no backup) whose "recoveryOf" names the
/// document's own file. When the document becomes clean again (saved, or undone to where it
/// was saved) and when it is discarded, the recovery file is removed. A crash leaves it
/// behind; the next start finds it with findRecoveryFiles() and offers
/// Document::restoreRecovery().
class Autosaver : public QObject {
    Q_OBJECT

public:
    Autosaver(Document& document, QString recoveryPath, std::chrono::milliseconds interval,
              QObject* parent = nullptr);
    /// Waits for a write in flight; leaves the recovery file (only discard() removes it, so
    /// that a document closed without saving can still be recovered if the caller wants).
    ~Autosaver() override;

    QString recoveryPath() const { return m_path; }
    std::chrono::milliseconds interval() const { return m_interval; }
    void setInterval(std::chrono::milliseconds interval);

    /// Blocks until the writes started so far have finished.
    void waitForWrites();
    /// Writes the recovery file now when the document has unsaved changes (still in the
    /// background), instead of when the interval ends.
    void writeNow();
    /// The document was closed on purpose: stop, and remove the recovery file.
    void discard();

    /// Where the studio keeps recovery files: the per-user application data folder.
    static QString defaultRecoveryDirectory();
    /// The recovery files (*.inkrig-recovery) left in `directory`, newest first.
    static QStringList findRecoveryFiles(const QString& directory);

signals:
    void recoveryWritten(const QString& path);
    void recoveryFailed(const QString& message);

private:
    void documentChanged();
    void removeRecovery();

    Document& m_document;
    QString m_path;
    std::chrono::milliseconds m_interval;
    QTimer m_timer;
    QThreadPool m_writer;
    bool m_discarded = false;
};

}  // namespace inkrig::document
