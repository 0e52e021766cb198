#pragma once

#include <QString>

#include "inkrig/base/error.h"
#include "inkrig/io/outline_file.h"

namespace inkrig::io {

/// Reads the outlines in a file: an outline file (.json, see readOutlineJson()), an SVG
/// drawing (.svg, see readSvg()) or an image (.png, .gif, .jpg, .jpeg, see traceImage()).
/// The type is taken from the content when it is recognisable (a PNG named .json reads as a
/// PNG), else from the extension. Error messages start with the path.
///
/// Fails with FileNotFound, FileUnreadable (a folder, no permission, an I/O error),
/// EmptyInput (an empty file), UnsupportedFormat (neither content nor extension is one of
/// the supported types; the message lists them), or whatever the format's reader returns
/// (ParseError for malformed content, NoForeground, ...).
Result<OutlineFile> readOutlines(const QString& path, const ReadOptions& options = {});

/// readOutlines() on a file's content already in memory: `fileName`'s extension decides the
/// type when the content does not, and the name starts error messages. Fails as
/// readOutlines() does, except for the errors of reading the file.
Result<OutlineFile> readOutlineData(const QByteArray& data, const QString& fileName,
                                    const ReadOptions& options = {});

/// The file types readOutlines() reads, for messages and file dialogs:
/// "outline files (.json), SVG drawings (.svg) and images (.png, .gif, .jpg, .jpeg)".
const char* supportedOutlineFormats();

}  // namespace inkrig::io
