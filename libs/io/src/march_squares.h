#pragma once

#include <vector>

#include "find_foreground.h"
#include "inkrig/geometry/types.h"

namespace inkrig::io {

/// Traces the boundary between figure and background pixels of `field` with marching
/// squares. The field is padded with one background pixel on every side, so figures touching
/// the image border give closed loops along it. Ambiguous (saddle) cells join the two figure
/// pixels, so the figure is 8-connected.
///
/// Returns the boundary loops in image pixel coordinates (x right, y down, pixel (c, r)
/// covers [c, c + 1] x [r, r + 1]), each point on an edge between two pixel centres,
/// interpolated from their values. The figure lies on the left of each loop as seen on
/// screen, so outer boundaries turn counter-clockwise and holes clockwise, on screen and
/// after flipping y up alike.
/// The loops are simple, pairwise disjoint, and contain no repeated point.
std::vector<std::vector<geometry::Vec2>> marchSquares(const ForegroundField& field);

}  // namespace inkrig::io
