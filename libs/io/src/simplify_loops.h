#pragma once

#include <vector>

#include "inkrig/geometry/types.h"

namespace inkrig::io {

/// Douglas–Peucker on one closed polygon: keeps a subset of the points (in order) such that
/// every dropped point lies within `tolerance` of the kept boundary. Keeps at least 3 points
/// (all of them when there are fewer).
std::vector<geometry::Vec2> simplifyLoop(const std::vector<geometry::Vec2>& loop, double tolerance);

/// Simplifies simple, pairwise disjoint loops with simplifyLoop() and keeps them that way:
/// a loop whose simplified version would cross itself or another loop is simplified again
/// with half the tolerance, down to keeping every point.
std::vector<std::vector<geometry::Vec2>> simplifyLoops(
    const std::vector<std::vector<geometry::Vec2>>& loops, double tolerance);

}  // namespace inkrig::io
