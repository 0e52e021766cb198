#pragma once

#include <string>

#include <QByteArray>
#include <QString>

#include "inkrig/base/error.h"

namespace inkrig::io {

/// The whole content of the file at `path`. Messages start with `name` (the path, or only
/// the file name, as the caller shows files to the user).
///
/// Fails with FileNotFound ("<name>: no such file"), FileUnreadable (a folder, no permission,
/// an I/O error while reading).
Result<QByteArray> readWholeFile(const QString& path, const std::string& name);

}  // namespace inkrig::io
