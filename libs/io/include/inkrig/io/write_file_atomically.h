#pragma once

#include <functional>
#include <string_view>

#include <QByteArrayView>
#include <QString>

#include "inkrig/base/error.h"

namespace inkrig::io {

/// How writeFileAtomically() reports and what it does before it replaces the old file.
struct AtomicWriteOptions {
    /// The verb of the failure message: "cannot <verb> '<path>': <why>" ("save" for projects).
    std::string_view verb = "write";
    /// When set, runs after the bytes are safely written and before the old file is replaced
    /// (a project save keeps its backup there); its failure is returned as it is and leaves the
    /// old file in place.
    std::function<Result<void>()> beforeReplace = nullptr;
};

/// Writes `bytes` to `path` so that the file is always either the old one or the complete new
/// one: the bytes go to a temporary file beside it, which replaces `path` only once every byte
/// has been written and flushed. A short write (a full disk, a file size limit, a quota) is a
/// failure, not a truncated file.
///
/// Fails with WriteFailed, "cannot write '<path>': <why>" (the folder does not exist or is
/// not writable, the disk is full, …). On any failure the old file is untouched and no
/// temporary file is left behind.
Result<void> writeFileAtomically(const QString& path, QByteArrayView bytes,
                                 const AtomicWriteOptions& options = {});

}  // namespace inkrig::io
