#pragma once

#include <optional>
#include <span>

#include "inkrig/geometry/types.h"

namespace inkrig::geometry {

/// A place where two non-adjacent edges of a set of closed polygons meet.
struct SelfIntersection {
    Vec2 position;  ///< where the edges cross (or touch), sketch plane
    int loopA = 0;  ///< polygon of the first edge
    int edgeA = 0;  ///< edge index: from point edgeA to edgeA + 1 (wrapping)
    int loopB = 0;
    int edgeB = 0;
};

/// How findSelfIntersection() looks.
enum class SelfIntersectionSearch {
    Auto,  ///< the grid while its work stays within 16 tests an edge, otherwise the sweep
    Grid,  ///< a uniform grid: O(n) for edges of similar lengths, quadratic for long crossing ones
    Sweep  ///< Shamos and Hoey's sweep line: O(n log n) always, about 2.5 times the grid's time
};

/// Finds one crossing or touching between non-adjacent edges of the closed polygons `loops`
/// (edges of different loops are all tested against each other); two neighbouring edges
/// count when they fold back onto one line. Returns nothing when the polygons are simple and
/// pairwise disjoint. O(n log n) at worst, expected O(n) on an outline whose edges are of
/// similar lengths. The grid reports the lowest pair of edges (loop, then edge) that meet, the
/// sweep the first pair it finds. Consecutive duplicate points must have been removed.
std::optional<SelfIntersection> findSelfIntersection(
    std::span<const std::vector<Vec2>> loops,
    SelfIntersectionSearch search = SelfIntersectionSearch::Auto);

}  // namespace inkrig::geometry
