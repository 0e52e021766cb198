#include "inkrig/document/autosave.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QPointer>
#include <QStandardPaths>

#include "inkrig/document/document.h"
#include "inkrig/document/project_file.h"

namespace inkrig::document {

Autosaver::Autosaver(Document& document, QString recoveryPath, std::chrono::milliseconds interval,
                     QObject* parent)
    : QObject(parent), m_document(document), m_path(std::move(recoveryPath)), m_interval(interval) {
    m_timer.setSingleShot(true);
    m_writer.setMaxThreadCount(1);  // writes land in the order they were started
    connect(&m_timer, &QTimer::timeout, this, &Autosaver::writeNow);
    connect(&document.undoStack(), &QUndoStack::indexChanged, this, &Autosaver::documentChanged);
    connect(&document.undoStack(), &QUndoStack::cleanChanged, this, &Autosaver::documentChanged);
}

Autosaver::~Autosaver() {
    m_timer.stop();
    m_writer.waitForDone();
}

void Autosaver::setInterval(std::chrono::milliseconds interval) {
    m_interval = interval;
    if (m_timer.isActive())
        m_timer.start(m_interval);
}

void Autosaver::documentChanged() {
    if (m_discarded)
        return;
    if (m_document.undoStack().isClean()) {
        m_timer.stop();
        removeRecovery();
    } else if (!m_timer.isActive()) {
        m_timer.start(m_interval);
    }
}

void Autosaver::writeNow() {
    m_timer.stop();
    if (m_discarded || m_document.undoStack().isClean())
        return;
    // The state's parts are immutable and shared: the worker reads them while the document
    // goes on changing.
    const DocumentState state = m_document.state();
    const QString recoveryOf =
        m_document.filePath().isNull() ? QStringLiteral("") : m_document.filePath();
    const QString path = m_path;
    QPointer<Autosaver> self(this);
    m_writer.start([state, recoveryOf, path, self] {
        QDir().mkpath(QFileInfo(path).absolutePath());
        const auto saved = saveProjectFile(projectOf(state), path, false, recoveryOf);
        const QString message = saved ? QString() : QString::fromStdString(saved.error().message);
        QMetaObject::invokeMethod(
            self,
            [self, saved = bool(saved), path, message] {
                if (!self)
                    return;
                if (saved)
                    emit self->recoveryWritten(path);
                else
                    emit self->recoveryFailed(message);
            },
            Qt::QueuedConnection);
    });
}

void Autosaver::waitForWrites() {
    m_writer.waitForDone();
}

void Autosaver::removeRecovery() {
    m_writer.waitForDone();
    QFile::remove(m_path);
}

void Autosaver::discard() {
    m_discarded = true;
    m_timer.stop();
    removeRecovery();
}

QString Autosaver::defaultRecoveryDirectory() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/recovery");
}

QStringList Autosaver::findRecoveryFiles(const QString& directory) {
    QStringList files;
    const QFileInfoList entries = QDir(directory).entryInfoList(
        {QStringLiteral("*.inkrig-recovery")}, QDir::Files, QDir::Time);
    for (const QFileInfo& entry : entries)
        files << entry.absoluteFilePath();
    return files;
}

}  // namespace inkrig::document
