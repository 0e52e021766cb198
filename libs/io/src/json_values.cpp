#include "inkrig/io/json_values.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <QChar>
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonParseError>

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

}  // namespace

std::string jsonTypeName(const QJsonValue& value) {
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

std::string jsonNumberText(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

std::string jsonIndexPath(const std::string& path, qsizetype index) {
    return path + "[" + std::to_string(index) + "]";
}

std::unexpected<Error> jsonTypeError(const std::string& path, const char* expected,
                                     const QJsonValue& found) {
    return fail(ErrorCode::ParseError,
                path + ": expected " + expected + ", found " + jsonTypeName(found));
}

namespace {

// The outline being read: points and, when given, one pressure per point.
struct OutlineReader {
    geometry::Outline outline;
    int pointsWithPressure = 0;

    Result<void> readPoint(const QJsonValue& value, const std::string& path) {
        if (!value.isArray())
            return jsonTypeError(path, "[x, y]", value);
        const QJsonArray array = value.toArray();
        if (array.size() < 2 || array.size() > 3)
            return jsonTypeError(path, "[x, y] or [x, y, pressure]", value);
        double numbers[3] = {0.0, 0.0, 0.0};
        for (qsizetype i = 0; i < array.size(); ++i) {
            if (!array[i].isDouble())
                return jsonTypeError(jsonIndexPath(path, i), "a number", array[i]);
            numbers[i] = array[i].toDouble();
            // Qt's parser refuses overflowing literals; this guards other producers of QJson.
            if (!std::isfinite(numbers[i]))
                return fail(ErrorCode::ParseError,
                            jsonIndexPath(path, i) + ": not a finite number");
        }
        outline.points.emplace_back(numbers[0], numbers[1]);
        if (array.size() == 3) {
            auto pressure = checkPressure(numbers[2], jsonIndexPath(path, 2));
            if (!pressure)
                return std::unexpected(pressure.error());
            outline.pressure.push_back(numbers[2]);
            ++pointsWithPressure;
        }
        return {};
    }

    static Result<void> checkPressure(double pressure, const std::string& path) {
        if (!(pressure >= 0.0 && pressure <= 1.0))
            return fail(ErrorCode::ParseError, path + ": pressure must be between 0 and 1, found " +
                                                   jsonNumberText(pressure));
        return {};
    }

    Result<void> readPoints(const QJsonValue& value, const std::string& path) {
        if (!value.isArray())
            return jsonTypeError(path, "an array of [x, y] points", value);
        const QJsonArray points = value.toArray();
        outline.points.reserve(points.size());
        for (qsizetype i = 0; i < points.size(); ++i) {
            auto point = readPoint(points[i], jsonIndexPath(path, i));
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
            return jsonTypeError(path, "an array of pressures", value);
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
                return jsonTypeError(jsonIndexPath(path, i), "a number", array[i]);
            const double pressure = array[i].toDouble();
            auto checked = checkPressure(pressure, jsonIndexPath(path, i));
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
            return jsonTypeError(path, "an outline ([[x, y], ...] or {\"points\": ...})", value);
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
                return jsonTypeError(path + ".hole", "true or false", hole);
            outline.hole = hole.toBool();
        }
        return {};
    }
};

}  // namespace

Result<geometry::Outline> readOutlineValue(const QJsonValue& value, const std::string& path) {
    OutlineReader reader;
    if (auto read = reader.read(value, path); !read)
        return std::unexpected(read.error());
    return std::move(reader.outline);
}

Result<QJsonDocument> parseJson(const QByteArray& data) {
    QJsonParseError parseError;
    QJsonDocument document = QJsonDocument::fromJson(data, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        std::string what = parseError.errorString().toStdString();
        if (parseError.error == QJsonParseError::IllegalNumber)
            what += " (numbers must be finite JSON numbers: no NaN, no Infinity, no overflow)";
        return fail(ErrorCode::ParseError,
                    lineColumnText(data, errorPosition(data, parseError)) + ": " + what);
    }
    return document;
}

void appendJsonNumber(QByteArray& out, double value) {
    if (!std::isfinite(value)) {
        out += "null";
        return;
    }
    if (value == 0.0)
        value = 0.0;  // Qt keeps whole numbers as integers and loses the sign of -0 anyway
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr - buffer);
}

}  // namespace inkrig::io
