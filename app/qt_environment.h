#pragma once

#include <QDir>
#include <QFile>

// What both programs do before Qt starts.
namespace inkrig {

/// Qt's offscreen platform (the command line always, the studio without a display) wants a
/// private runtime folder and complains on stderr without one: make one when there is none.
inline void ensureRuntimeDirectory() {
    if (!qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR"))
        return;
    const QString runtime =
        QDir::tempPath() + "/inkrig-runtime-" + qEnvironmentVariable("USER", "user");
    if (QDir().mkpath(runtime) &&
        QFile::setPermissions(runtime, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner))
        qputenv("XDG_RUNTIME_DIR", runtime.toLocal8Bit());
}

}  // namespace inkrig
