#pragma once

#include <vector>

#include "inkrig/geometry/types.h"

namespace inkrig::io {

/// Traced loops sorted into pieces, with the specks left out.
struct NestedLoops {
    /// Outer boundaries (counter-clockwise), largest first, each followed by the holes
    /// (clockwise) inside it, largest first.
    std::vector<std::vector<geometry::Vec2>> loops;
    std::vector<bool> isHole;  ///< per loop
    int piecesDropped = 0;
    int holesDropped = 0;
};

/// Sorts simple, pairwise disjoint loops (sketch plane, y up; outer boundaries
/// counter-clockwise, holes clockwise, as marchSquares() gives them after the flip) into
/// pieces and their holes. Loops whose area is below minSpeckFraction of the largest outer
/// loop's area, or below minArea, are dropped and counted. Each hole goes with the smallest
/// outer loop that contains it.
NestedLoops nestLoops(std::vector<std::vector<geometry::Vec2>> loops, double minSpeckFraction,
                      double minArea);

}  // namespace inkrig::io
