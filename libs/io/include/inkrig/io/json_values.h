#pragma once

#include <string>

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonValue>

#include "inkrig/base/error.h"
#include "inkrig/geometry/types.h"

// What the JSON file formats (outlines, projects) share: parsing with line and column in the
// message, messages that name the place ("strokes[2].points[5]") and what was found there, and
// exact number output.
namespace inkrig::io {

/// Parses JSON; fails with ParseError whose message starts with "line L, column C: ".
Result<QJsonDocument> parseJson(const QByteArray& data);

/// "a number", "a string", "an array of 3 values", "null", …
std::string jsonTypeName(const QJsonValue& value);
/// ParseError "<path>: expected <expected>, found <what it is>".
std::unexpected<Error> jsonTypeError(const std::string& path, const char* expected,
                                     const QJsonValue& found);
/// path[index]
std::string jsonIndexPath(const std::string& path, qsizetype index);
/// A number as a short text for messages (%.6g).
std::string jsonNumberText(double value);

/// One outline of an outline file: `[[x, y], ...]`, `[[x, y, pressure], ...]` or
/// `{"points": [[x, y], ...], "pressure": [p, ...], "hole": true}`. Fails with ParseError
/// naming the place under `path`.
Result<geometry::Outline> readOutlineValue(const QJsonValue& value, const std::string& path);

/// Appends the shortest text that parses back to exactly `value` (null when not finite). -0 is
/// written as 0: QJsonDocument reads whole numbers as integers, so the sign could not survive.
void appendJsonNumber(QByteArray& out, double value);

}  // namespace inkrig::io
