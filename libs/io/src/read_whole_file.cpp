#include "inkrig/io/read_whole_file.h"

#include <QFile>
#include <QFileInfo>

namespace inkrig::io {

Result<QByteArray> readWholeFile(const QString& path, const std::string& name) {
    const QFileInfo info(path);
    if (path.isEmpty() || !info.exists())
        return fail(ErrorCode::FileNotFound, name + ": no such file");
    if (info.isDir())
        return fail(ErrorCode::FileUnreadable, name + ": is a folder, not a file");
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return fail(ErrorCode::FileUnreadable,
                    name + ": cannot be read (" + file.errorString().toStdString() + ")");
    QByteArray data = file.readAll();
    if (file.error() != QFileDevice::NoError)
        return fail(ErrorCode::FileUnreadable,
                    name + ": reading failed (" + file.errorString().toStdString() + ")");
    return data;
}

}  // namespace inkrig::io
