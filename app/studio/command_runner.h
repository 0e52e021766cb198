#pragma once

#include <chrono>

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

    /// Runs `command` (a call of a Document command function); true when it worked.
    template <class Command>
    bool run(const QString& what, Command&& command) {
        const auto start = std::chrono::steady_clock::now();
        const auto result = command();
        const double milliseconds =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        if (!result) {
            m_lastError = QString::fromStdString(result.error().message);
            emit failed(what, m_lastError);
            return false;
        }
        emit succeeded(what, milliseconds);
        return true;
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
