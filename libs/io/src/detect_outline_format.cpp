#include "detect_outline_format.h"

#include <QFileInfo>

namespace inkrig::io {

OutlineFormat detectOutlineFormat(const QByteArray& data) {
    if (data.startsWith("\x89PNG\r\n\x1a\n"))
        return OutlineFormat::Png;
    if (data.startsWith("GIF87a") || data.startsWith("GIF89a"))
        return OutlineFormat::Gif;
    if (data.startsWith("\xff\xd8\xff"))
        return OutlineFormat::Jpeg;

    QByteArray head = data.left(4096);
    if (head.startsWith("\xef\xbb\xbf"))
        head.remove(0, 3);  // UTF-8 byte order mark
    head = head.trimmed();
    if (head.startsWith('{'))
        return OutlineFormat::Json;
    // XML: a declaration, a comment or a doctype may come before the <svg> element.
    if (head.startsWith('<')) {
        if (head.startsWith("<svg") || head.contains("<svg"))
            return OutlineFormat::Svg;
    }
    return OutlineFormat::Unknown;
}

OutlineFormat outlineFormatFromExtension(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == "json")
        return OutlineFormat::Json;
    if (suffix == "svg")
        return OutlineFormat::Svg;
    if (suffix == "png")
        return OutlineFormat::Png;
    if (suffix == "gif")
        return OutlineFormat::Gif;
    if (suffix == "jpg" || suffix == "jpeg")
        return OutlineFormat::Jpeg;
    return OutlineFormat::Unknown;
}

const char* outlineFormatName(OutlineFormat format) {
    switch (format) {
        case OutlineFormat::Json:
            return "outline file";
        case OutlineFormat::Svg:
            return "SVG drawing";
        case OutlineFormat::Png:
            return "PNG image";
        case OutlineFormat::Gif:
            return "GIF image";
        case OutlineFormat::Jpeg:
            return "JPEG image";
        case OutlineFormat::Unknown:
            break;
    }
    return "unknown file";
}

}  // namespace inkrig::io
