#pragma once

#include <span>

#include <QByteArray>

#include "inkrig/geometry/types.h"

namespace inkrig::io {

/// Writes outlines as an outline file (version kOutlineJsonVersion, UTF-8, one outline a
/// line) that readOutlineJson() reads back to the same values, bit for bit. Outlines with
/// pressure are written as [x, y, pressure] points; holes as {"hole": true, "points": ...}.
/// A pressure array whose size differs from the points is left out. Non-finite coordinates
/// are written as null, and an empty list as an empty array; readOutlineJson() rejects both.
QByteArray writeOutlineJson(std::span<const geometry::Outline> outlines);

}  // namespace inkrig::io
