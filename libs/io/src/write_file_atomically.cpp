#include "inkrig/io/write_file_atomically.h"

#include <QSaveFile>

namespace inkrig::io {

Result<void> writeFileAtomically(const QString& path, QByteArrayView bytes,
                                 const AtomicWriteOptions& options) {
    auto failed = [&](const QString& why) {
        return fail(ErrorCode::WriteFailed, "cannot " + std::string(options.verb) + " '" +
                                                path.toStdString() + "': " + why.toStdString());
    };
    // QSaveFile removes its temporary file unless it is committed.
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return failed(file.errorString());
    // A full disk shows as a short write with no error set (Qt reports an error only when
    // nothing at all could be written), so the count is what tells.
    if (file.write(bytes.data(), bytes.size()) != bytes.size() || !file.flush())
        return failed(file.error() == QFileDevice::NoError
                          ? QStringLiteral("the disk is full or the file too large")
                          : file.errorString());
    if (options.beforeReplace)
        if (Result<void> ready = options.beforeReplace(); !ready)
            return ready;
    if (!file.commit())
        return failed(file.errorString());
    return {};
}

}  // namespace inkrig::io
