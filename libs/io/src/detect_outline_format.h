#pragma once

#include <QByteArray>
#include <QString>

namespace inkrig::io {

enum class OutlineFormat { Unknown, Json, Svg, Png, Gif, Jpeg };

/// The format of a file's content, from its first bytes; Unknown when they match none.
OutlineFormat detectOutlineFormat(const QByteArray& data);

/// The format a file name's extension promises (case-insensitive); Unknown for others.
OutlineFormat outlineFormatFromExtension(const QString& path);

/// "PNG image", "SVG drawing", ...
const char* outlineFormatName(OutlineFormat format);

}  // namespace inkrig::io
