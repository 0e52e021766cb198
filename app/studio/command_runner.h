#pragma once

#include <chrono>
#include <exception>
#include <new>

#include <QObject>
#include <QString>

#include "inkrig/base/error.h"

namespace inkrig::studio {

/// Runs the document's commands for the views and panels, timing each one, so that the status
/// bar can say what the last rebuild took and why an edit was refused.
class CommandRunner : public QObject {
    Q_OBJECT

public:
    using QObject::QObject;

    /// Runs `command` (a call of a Document command function); true when it worked. An
    /// exception from it (memory running out on a huge drawing, a library's precondition) is
    /// a refused edit with its message, never an exception through Qt's event loop: the
    /// document keeps its state, since a command only swaps states once it has its result.
    template <class Command>
    bool run(const QString& what, Command&& command) {
        const auto start = std::chrono::steady_clock::now();
        QString refusal;
        try {
            const auto result = command();
            if (result) {
                const double milliseconds = std::chrono::duration<double, std::milli>(
                                                std::chrono::steady_clock::now() - start)
                                                .count();
                emit succeeded(what, milliseconds);
                return true;
            }
            refusal = QString::fromStdString(result.error().message);
        } catch (const std::bad_alloc&) {
            refusal = tr("there is not enough memory for it");
        } catch (const std::exception& error) {
            refusal = tr("internal error: %1").arg(QString::fromUtf8(error.what()));
        }
        m_lastError = refusal;
        emit failed(what, m_lastError);
        return false;
    }

    /// The message of the last refused command.
    QString lastError() const { return m_lastError; }

signals:
    void succeeded(const QString& what, double milliseconds);
    void failed(const QString& what, const QString& message);

private:
    QString m_lastError;
};

}  // namespace inkrig::studio
