#include "inkrig/io/read_svg.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <QGuiApplication>
#include <QPainter>
#include <QSvgRenderer>
#include <QXmlStreamReader>
#include <QXmlStreamWriter>

#include "inkrig/io/trace_image.h"

namespace inkrig::io {
namespace {

// Text needs Qt's font database, which exists only inside a QGuiApplication: without one Qt
// aborts the whole process, so look for text before handing the drawing to Qt.
std::optional<qint64> findTextElement(const QByteArray& data) {
    QXmlStreamReader xml(data);
    xml.setNamespaceProcessing(false);  // as Qt's renderer reads it
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        const auto name = xml.name();
        if (name == u"text" || name == u"textArea" || name == u"tspan" || name == u"tbreak")
            return xml.lineNumber();
    }
    // Where the XML breaks off the renderer may still have gone on: any text element's tag
    // anywhere counts (rendering text without fonts aborts the process).
    if (xml.hasError())
        for (const char* tag : {"<text", "<tspan", "<tbreak"})
            if (const qsizetype at = data.indexOf(tag); at >= 0)
                return qint64(data.left(at).count('\n')) + 1;
    return std::nullopt;
}

// Where an <image> takes its picture from: SVG 2's href or SVG 1.1's xlink:href.
QString imageSource(const QXmlStreamAttributes& attributes) {
    if (attributes.hasAttribute("href"))
        return attributes.value("href").toString();
    if (attributes.hasAttribute("http://www.w3.org/1999/xlink", "href"))
        return attributes.value("http://www.w3.org/1999/xlink", "href").toString();
    return attributes.value("xlink:href").toString();
}

bool isLinkedImage(const QXmlStreamReader& xml) {
    return xml.name() == u"image" && !imageSource(xml.attributes()).trimmed().startsWith(u"data:");
}

// The SVG without its <image> elements that refer to a file rather than carrying their
// picture as a `data:` URL: Qt would read any file they name (absolute paths too), which a
// drawing from someone else must not make us do. Each one dropped is a warning with its line.
QByteArray withoutLinkedImages(const QByteArray& data, Warnings& warnings) {
    QXmlStreamReader probe(data);
    probe.setNamespaceProcessing(false);  // as Qt's renderer reads it
    bool linked = false;
    while (!probe.atEnd() && !linked)
        linked = probe.readNext() == QXmlStreamReader::StartElement && isLinkedImage(probe);
    if (!linked)
        return data;
    // Copied token by token without them (the renderer reports any error in what follows).
    QByteArray kept;
    QXmlStreamWriter writer(&kept);
    QXmlStreamReader xml(data);
    xml.setNamespaceProcessing(false);
    while (!xml.atEnd()) {
        if (xml.readNext() == QXmlStreamReader::Invalid)
            return data;
        if (xml.tokenType() != QXmlStreamReader::StartElement || !isLinkedImage(xml)) {
            writer.writeCurrentToken(xml);
            continue;
        }
        warnings.push_back({WarningCode::LinkedFileIgnored,
                            "line " + std::to_string(xml.lineNumber()) + ": the <image> of \"" +
                                imageSource(xml.attributes()).left(200).toStdString() +
                                "\" was left out: Inkrig reads no file an SVG refers to (embed "
                                "the picture as a data: URL to trace it)"});
        xml.skipCurrentElement();
    }
    return kept;
}

// How many numbers a path's `d` or a polygon's `points` holds: each starts where a digit or a
// point follows something that is not part of a number, or at a sign that is not an exponent's.
qint64 countNumbers(QStringView text) {
    qint64 count = 0;
    QChar previous = u' ';
    bool inNumber = false;
    for (const QChar c : text) {
        const bool digit = c.isDigit() || c == u'.';
        const bool sign = c == u'-' || c == u'+';
        const bool exponent = inNumber && (c == u'e' || c == u'E');
        if ((digit && !inNumber) || (sign && previous != u'e' && previous != u'E')) {
            ++count;
            inNumber = true;
        } else if (!digit && !exponent && !(sign && inNumber)) {
            inNumber = false;
        }
        previous = c;
    }
    return count;
}

// The rasteriser's work grows with the path data: past kMaxSvgPathNumbers it would take
// minutes. The line where the count passes the bound, or nothing.
std::optional<qint64> findTooMuchPathData(const QByteArray& data) {
    QXmlStreamReader xml(data);
    xml.setNamespaceProcessing(false);  // as Qt's renderer reads it
    qint64 numbers = 0;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        const auto attributes = xml.attributes();
        numbers += countNumbers(attributes.value("d")) + countNumbers(attributes.value("points"));
        if (numbers > kMaxSvgPathNumbers)
            return xml.lineNumber();
    }
    return std::nullopt;
}

bool fontsAvailable() {
    return qobject_cast<QGuiApplication*>(QCoreApplication::instance()) != nullptr;
}

}  // namespace

Result<OutlineFile> readSvg(const QByteArray& data, const ReadOptions& options) {
    if (auto valid = options.validate(); !valid)
        return std::unexpected(valid.error());
    if (data.trimmed().isEmpty())
        return fail(ErrorCode::EmptyInput, "the SVG file is empty");

    if (data.startsWith("\x1f\x8b"))
        return fail(ErrorCode::UnsupportedFormat,
                    "compressed SVG (.svgz) is not supported; save the drawing as plain SVG");
    if (!fontsAvailable()) {
        if (const auto line = findTextElement(data))
            return fail(ErrorCode::UnsupportedFormat,
                        "line " + std::to_string(*line) +
                            ": the drawing contains text, which cannot be rendered here (fonts "
                            "need a graphical application); convert the text to paths first");
    }

    if (const auto line = findTooMuchPathData(data))
        return fail(ErrorCode::TooLarge,
                    "line " + std::to_string(*line) + ": the drawing's path data has more than " +
                        std::to_string(kMaxSvgPathNumbers) +
                        " numbers (about 20 000 line segments), the most Inkrig reads: simplify "
                        "the paths");
    Warnings warnings;
    QSvgRenderer renderer;
    if (!renderer.load(withoutLinkedImages(data, warnings)) || !renderer.isValid())
        return fail(ErrorCode::ParseError,
                    "not a valid SVG drawing (the XML is malformed or has no <svg> element)");
    QRectF viewBox = renderer.viewBoxF();
    if (viewBox.isEmpty())
        viewBox = QRectF(QPointF(0, 0), QSizeF(renderer.defaultSize()));
    if (viewBox.isEmpty() || !std::isfinite(viewBox.width()) || !std::isfinite(viewBox.height()))
        return fail(ErrorCode::ParseError,
                    "the SVG drawing has no size: give the <svg> element a viewBox or a width "
                    "and height");

    // Whole pixels on both sides; the viewBox is stretched onto them exactly (the aspect
    // changes by under a pixel), so a full-canvas background square covers every pixel.
    const double longSide = std::max(viewBox.width(), viewBox.height());
    const int width =
        std::max(1, static_cast<int>(std::lround(options.rasterSize * viewBox.width() / longSide)));
    const int height = std::max(
        1, static_cast<int>(std::lround(options.rasterSize * viewBox.height() / longSide)));
    QImage image(width, height, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        renderer.render(&painter, QRectF(0, 0, width, height));
    }

    auto traced = traceImage(image, options);
    if (!traced) {
        if (traced.error().code == ErrorCode::NoForeground)
            return fail(ErrorCode::NoForeground,
                        "the SVG drawing has no figure: it draws nothing, or only one colour "
                        "over the whole canvas");
        return traced;
    }
    const double scaleX = viewBox.width() / width;
    const double scaleY = viewBox.height() / height;
    for (geometry::Outline& outline : traced->outlines)
        for (geometry::Vec2& p : outline.points)
            p = {viewBox.left() + p.x() * scaleX, viewBox.top() + p.y() * scaleY};
    traced->warnings.insert(traced->warnings.begin(), warnings.begin(), warnings.end());
    return traced;
}

}  // namespace inkrig::io
