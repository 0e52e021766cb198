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

/// Finds one crossing or touching between non-adjacent edges of the closed polygons `loops`
/// (edges of different loops are all tested against each other). Expected O(n) with a uniform
/// grid. Returns nothing when the polygons are simple and pairwise disjoint.
/// Consecutive duplicate points must have been removed.
std::optional<SelfIntersection> findSelfIntersection(std::span<const std::vector<Vec2>> loops);

}  // namespace inkrig::geometry
