#pragma once

#include <vector>

#include "inkrig/geometry/types.h"

namespace inkrig::geometry {

double closedPolylineLength(const std::vector<Vec2>& polygon);

// `count` ≥ minSamples points evenly spaced by arc length along the closed polyline, starting
// at its first point; count is the perimeter over spacing, rounded.
std::vector<Vec2> resampleClosedPolyline(const std::vector<Vec2>& polygon, double spacing,
                                         int minSamples);

}  // namespace inkrig::geometry
