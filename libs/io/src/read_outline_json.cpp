#include "inkrig/io/read_outline_json.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

#include <QChar>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QJsonValue>

namespace inkrig::io {
namespace {

// Qt reports a byte offset; people look for a line and a column (counted in characters, so a
// UTF-8 sequence counts once).
std::string lineColumnText(const QByteArray& data, qsizetype offset) {
    offset = std::clamp<qsizetype>(offset, 0, data.size());
    int line = 1;
    int column = 1;
    for (qsizetype i = 0; i < offset; ++i) {
        const auto byte = static_cast<unsigned char>(data[i]);
        if (byte == '\n') {
            ++line;
            column = 1;
        } else if ((byte & 0xC0) != 0x80) {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Qt's offset points just past the offending character (and past any blank space after
// it); an unterminated string is reported at the end of the data, so find its opening quote.
qsizetype errorPosition(const QByteArray& data, const QJsonParseError& error) {
    if (error.error == QJsonParseError::UnterminatedString) {
        qsizetype opening = -1;
        for (qsizetype i = 0; i < data.size(); ++i) {
            if (opening < 0) {
                if (data[i] == '"')
                    opening = i;
            } else if (data[i] == '\\') {
                ++i;
            } else if (data[i] == '"') {
                opening = -1;
            }
        }
        if (opening >= 0)
            return opening;
    }
    if (error.error == QJsonParseError::GarbageAtEnd)
        return std::clamp<qsizetype>(error.offset, 0, data.size());
    auto isNumberChar = [](char c) {
        return std::isdigit(static_cast<unsigned char>(c)) ||
               (c != '\0' && std::strchr("+-.eE", c) != nullptr);
    };
    qsizetype position = std::clamp<qsizetype>(error.offset - 1, 0, data.size() - 1);
    if (error.error == QJsonParseError::IllegalNumber) {
        // Here the offset is on a character that cannot start a number ("NaN"), or just
        // past a number that overflows; either way show where the number starts.
        if (error.offset < data.size() && !isNumberChar(data[error.offset]) &&
            std::strchr(",]} \t\r\n", data[error.offset]) == nullptr)
            return error.offset;
        while (position > 0 && isNumberChar(data[position - 1]))
            --position;
        return position;
    }
    while (position > 0 && QChar::isSpace(static_cast<unsigned char>(data[position])))
        --position;
    return position;
}

std::string typeName(const QJsonValue& value) {
    switch (value.type()) {
        case QJsonValue::Null:
            return "null";
        case QJsonValue::Bool:
            return value.toBool() ? "true" : "false";
        case QJsonValue::Double:
            return "a number";
        case QJsonValue::String:
            return "a string";
        case QJsonValue::Array: {
            const auto size = value.toArray().size();
            return "an array of " + std::to_string(size) + (size == 1 ? " value" : " values");
        }
        case QJsonValue::Object:
            return "an object";
        case QJsonValue::Undefined:
            return "nothing";
    }
    return "something else";
}

std::string numberText(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

std::string indexPath(const std::string& path, qsizetype index) {
    return path + "[" + std::to_string(index) + "]";
}

std::unexpected<Error> typeError(const std::string& path, const char* expected,
                                 const QJsonValue& found) {
    return fail(ErrorCode::ParseError,
                path + ": expected " + expected + ", found " + typeName(found));
}

// The outline being read: points and, when given, one pressure per point.
struct OutlineReader {
    geometry::Outline outline;
    int pointsWithPressure = 0;

    Result<void> readPoint(const QJsonValue& value, const std::string& path) {
        if (!value.isArray())
            return typeError(path, "[x, y]", value);
        const QJsonArray array = value.toArray();
        if (array.size() < 2 || array.size() > 3)
            return typeError(path, "[x, y] or [x, y, pressure]", value);
        double numbers[3] = {0.0, 0.0, 0.0};
        for (qsizetype i = 0; i < array.size(); ++i) {
            if (!array[i].isDouble())
                return typeError(indexPath(path, i), "a number", array[i]);
            numbers[i] = array[i].toDouble();
            // Qt's parser refuses overflowing literals; this guards other producers of QJson.
            if (!std::isfinite(numbers[i]))
                return fail(ErrorCode::ParseError, indexPath(path, i) + ": not a finite number");
        }
        outline.points.emplace_back(numbers[0], numbers[1]);
        if (array.size() == 3) {
            auto pressure = checkPressure(numbers[2], indexPath(path, 2));
            if (!pressure)
                return std::unexpected(pressure.error());
            outline.pressure.push_back(numbers[2]);
            ++pointsWithPressure;
        }
        return {};
    }

    static Result<void> checkPressure(double pressure, const std::string& path) {
        if (!(pressure >= 0.0 && pressure <= 1.0))
            return fail(ErrorCode::ParseError,
                        path + ": pressure must be between 0 and 1, found " + numberText(pressure));
        return {};
    }

    Result<void> readPoints(const QJsonValue& value, const std::string& path) {
        if (!value.isArray())
            return typeError(path, "an array of [x, y] points", value);
        const QJsonArray points = value.toArray();
        outline.points.reserve(points.size());
        for (qsizetype i = 0; i < points.size(); ++i) {
            auto point = readPoint(points[i], indexPath(path, i));
            if (!point)
                return point;
        }
        if (pointsWithPressure != 0 && pointsWithPressure != static_cast<int>(points.size()))
            return fail(ErrorCode::ParseError,
                        path + ": " + std::to_string(pointsWithPressure) + " of " +
                            std::to_string(points.size()) +
                            " points have a pressure; give it for every point or for none");
        return {};
    }

    Result<void> readPressureArray(const QJsonValue& value, const std::string& path) {
        if (!value.isArray())
            return typeError(path, "an array of pressures", value);
        if (pointsWithPressure > 0)
            return fail(ErrorCode::ParseError,
                        path +
                            ": pressure is given both in the points and as \"pressure\"; "
                            "give it once");
        const QJsonArray array = value.toArray();
        if (array.size() != static_cast<qsizetype>(outline.points.size()))
            return fail(ErrorCode::ParseError,
                        path + ": expected " + std::to_string(outline.points.size()) +
                            " pressures (one per point), found " + std::to_string(array.size()));
        for (qsizetype i = 0; i < array.size(); ++i) {
            if (!array[i].isDouble())
                return typeError(indexPath(path, i), "a number", array[i]);
            const double pressure = array[i].toDouble();
            auto checked = checkPressure(pressure, indexPath(path, i));
            if (!checked)
                return checked;
            outline.pressure.push_back(pressure);
        }
        return {};
    }

    Result<void> read(const QJsonValue& value, const std::string& path) {
        if (value.isArray())
            return readPoints(value, path);
        if (!value.isObject())
            return typeError(path, "an outline ([[x, y], ...] or {\"points\": ...})", value);
        const QJsonObject object = value.toObject();
        if (!object.contains("points"))
            return fail(ErrorCode::ParseError, path + ": the outline object has no \"points\"");
        auto points = readPoints(object.value("points"), path + ".points");
        if (!points)
            return points;
        if (object.contains("pressure")) {
            auto pressure = readPressureArray(object.value("pressure"), path + ".pressure");
            if (!pressure)
                return pressure;
        }
        if (object.contains("hole")) {
            const QJsonValue hole = object.value("hole");
            if (!hole.isBool())
                return typeError(path + ".hole", "true or false", hole);
            outline.hole = hole.toBool();
        }
        return {};
    }
};

Result<void> checkVersion(const QJsonObject& root) {
    if (!root.contains("version"))
        return {};
    const QJsonValue version = root.value("version");
    const double number = version.toDouble(-1.0);
    if (!version.isDouble() || number < 1.0 || number != std::floor(number))
        return typeError("version", "a whole number of at least 1", version);
    if (number > kOutlineJsonVersion)
        return fail(ErrorCode::UnsupportedFormat,
                    "version " + numberText(number) +
                        " outline file: this Inkrig reads up to version " +
                        std::to_string(kOutlineJsonVersion) + "; update Inkrig to open it");
    return {};
}

}  // namespace

Result<OutlineFile> readOutlineJson(const QByteArray& data) {
    if (data.trimmed().isEmpty())
        return fail(ErrorCode::EmptyInput, "the outline file is empty");
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(data, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        std::string what = parseError.errorString().toStdString();
        if (parseError.error == QJsonParseError::IllegalNumber)
            what += " (numbers must be finite JSON numbers: no NaN, no Infinity, no overflow)";
        return fail(ErrorCode::ParseError,
                    lineColumnText(data, errorPosition(data, parseError)) + ": " + what);
    }
    if (!document.isObject())
        return fail(ErrorCode::ParseError,
                    "expected an object {\"outlines\": [...]} at the top level, found " +
                        typeName(document.isArray() ? QJsonValue(document.array()) : QJsonValue()));
    const QJsonObject root = document.object();
    if (auto version = checkVersion(root); !version)
        return std::unexpected(version.error());
    if (!root.contains("outlines"))
        return fail(ErrorCode::ParseError,
                    "the file has no \"outlines\": expected "
                    "{\"outlines\": [[[x, y], ...], ...]}");
    const QJsonValue outlinesValue = root.value("outlines");
    if (!outlinesValue.isArray())
        return typeError("outlines", "an array of outlines", outlinesValue);
    const QJsonArray outlines = outlinesValue.toArray();
    if (outlines.isEmpty())
        return fail(ErrorCode::EmptyInput,
                    "outlines: the file has no outlines (the array is empty)");

    OutlineFile file;
    file.outlines.reserve(outlines.size());
    for (qsizetype i = 0; i < outlines.size(); ++i) {
        OutlineReader reader;
        if (auto read = reader.read(outlines[i], indexPath("outlines", i)); !read)
            return std::unexpected(read.error());
        file.outlines.push_back(std::move(reader.outline));
    }
    return file;
}

}  // namespace inkrig::io
