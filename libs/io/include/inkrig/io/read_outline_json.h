#pragma once

#include <QByteArray>

#include "inkrig/base/error.h"
#include "inkrig/io/outline_file.h"

namespace inkrig::io {

/// The newest outline file version this library reads and writes.
constexpr int kOutlineJsonVersion = 1;

/// Reads an outline file (JSON, UTF-8):
///
///     {"version": 1, "outlines": [[[x, y], [x, y], ...], ...]}
///
/// Coordinates are sketch units, y up. A point may be `[x, y, pressure]` (pressure in [0, 1],
/// then every point of that outline needs one); an outline may be an object
/// `{"points": [[x, y], ...], "pressure": [p, ...], "hole": true}`. "version" is optional
/// (1 when missing); unknown keys are ignored. The geometry is passed through unchecked
/// (an outline with 2 points is the geometry library's to reject).
///
/// Fails with EmptyInput (no data, or no outlines), ParseError (malformed JSON: the message
/// gives line and column; a value of the wrong type, a non-finite number, a pressure count
/// that does not match the points, a pressure outside [0, 1]: the message gives the path,
/// e.g. "outlines[2][5]: expected [x, y], found a string") or UnsupportedFormat (a version
/// newer than kOutlineJsonVersion).
Result<OutlineFile> readOutlineJson(const QByteArray& data);

}  // namespace inkrig::io
