#include "inkrig/io/read_outlines.h"

#include <QBuffer>
#include <QDir>
#include <QImageReader>

#include "detect_outline_format.h"
#include "inkrig/io/read_outline_json.h"
#include "inkrig/io/read_whole_file.h"
#include "inkrig/io/read_svg.h"
#include "inkrig/io/trace_image.h"

namespace inkrig::io {
namespace {

const char* qtImageFormat(OutlineFormat format) {
    switch (format) {
        case OutlineFormat::Png:
            return "PNG";
        case OutlineFormat::Gif:
            return "GIF";
        case OutlineFormat::Jpeg:
            return "JPEG";
        default:
            return "";
    }
}

Result<OutlineFile> readImage(const QByteArray& data, OutlineFormat format,
                              const ReadOptions& options) {
    QBuffer buffer;
    buffer.setData(data);
    buffer.open(QIODevice::ReadOnly);
    QImageReader reader(&buffer, qtImageFormat(format));
    reader.setAutoTransform(true);  // a photo's EXIF orientation
    const QImage image = reader.read();
    if (image.isNull())
        return fail(ErrorCode::ParseError, std::string("not a readable ") +
                                               outlineFormatName(format) + " (" +
                                               reader.errorString().toStdString() +
                                               "; the file may be damaged or truncated)");
    return traceImage(image, options);
}

}  // namespace

const char* supportedOutlineFormats() {
    return "outline files (.json), SVG drawings (.svg) and images (.png, .gif, .jpg, .jpeg)";
}

Result<OutlineFile> readOutlines(const QString& path, const ReadOptions& options) {
    const std::string name = QDir::toNativeSeparators(path).toStdString();
    const Result<QByteArray> read = readWholeFile(path, name);
    if (!read)
        return std::unexpected(read.error());
    return readOutlineData(*read, path, options);
}

Result<OutlineFile> readOutlineData(const QByteArray& data, const QString& fileName,
                                    const ReadOptions& options) {
    const std::string name = QDir::toNativeSeparators(fileName).toStdString();
    if (data.isEmpty())
        return fail(ErrorCode::EmptyInput, name + ": the file is empty");

    OutlineFormat format = detectOutlineFormat(data);
    if (format == OutlineFormat::Unknown)
        format = outlineFormatFromExtension(fileName);
    Result<OutlineFile> result;
    switch (format) {
        case OutlineFormat::Json:
            result = readOutlineJson(data);
            break;
        case OutlineFormat::Svg:
            result = readSvg(data, options);
            break;
        case OutlineFormat::Png:
        case OutlineFormat::Gif:
        case OutlineFormat::Jpeg:
            result = readImage(data, format, options);
            break;
        case OutlineFormat::Unknown:
            return fail(ErrorCode::UnsupportedFormat,
                        name +
                            ": not a file type Inkrig reads (neither its content nor its "
                            "name says which); Inkrig reads " +
                            supportedOutlineFormats());
    }
    if (!result)
        result.error().message = name + ": " + result.error().message;
    return result;
}

}  // namespace inkrig::io
