#include "inkrig/io/read_outline_json.h"

#include <cmath>
#include <string>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>

#include "inkrig/io/json_values.h"

namespace inkrig::io {
namespace {

Result<void> checkVersion(const QJsonObject& root) {
    if (!root.contains("version"))
        return {};
    const QJsonValue version = root.value("version");
    const double number = version.toDouble(-1.0);
    if (!version.isDouble() || number < 1.0 || number != std::floor(number))
        return jsonTypeError("version", "a whole number of at least 1", version);
    if (number > kOutlineJsonVersion)
        return fail(ErrorCode::UnsupportedFormat,
                    "version " + jsonNumberText(number) +
                        " outline file: this Inkrig reads up to version " +
                        std::to_string(kOutlineJsonVersion) + "; update Inkrig to open it");
    return {};
}

}  // namespace

Result<OutlineFile> readOutlineJson(const QByteArray& data) {
    if (data.trimmed().isEmpty())
        return fail(ErrorCode::EmptyInput, "the outline file is empty");
    auto parsed = parseJson(data);
    if (!parsed)
        return std::unexpected(parsed.error());
    const QJsonDocument& document = *parsed;
    if (!document.isObject())
        return fail(
            ErrorCode::ParseError,
            "expected an object {\"outlines\": [...]} at the top level, found " +
                jsonTypeName(document.isArray() ? QJsonValue(document.array()) : QJsonValue()));
    const QJsonObject root = document.object();
    if (auto version = checkVersion(root); !version)
        return std::unexpected(version.error());
    if (!root.contains("outlines"))
        return fail(ErrorCode::ParseError,
                    "the file has no \"outlines\": expected "
                    "{\"outlines\": [[[x, y], ...], ...]}");
    const QJsonValue outlinesValue = root.value("outlines");
    if (!outlinesValue.isArray())
        return jsonTypeError("outlines", "an array of outlines", outlinesValue);
    const QJsonArray outlines = outlinesValue.toArray();
    if (outlines.isEmpty())
        return fail(ErrorCode::EmptyInput,
                    "outlines: the file has no outlines (the array is empty)");

    OutlineFile file;
    file.outlines.reserve(outlines.size());
    for (qsizetype i = 0; i < outlines.size(); ++i) {
        auto outline = readOutlineValue(outlines[i], jsonIndexPath("outlines", i));
        if (!outline)
            return std::unexpected(outline.error());
        file.outlines.push_back(std::move(*outline));
    }
    return file;
}

}  // namespace inkrig::io
