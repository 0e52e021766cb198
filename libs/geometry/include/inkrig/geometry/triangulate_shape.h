#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "inkrig/base/error.h"
#include "inkrig/geometry/build_contours.h"
#include "inkrig/geometry/types.h"

namespace inkrig::geometry {

/// A triangle's class by the number of its edges on the contour (the paper's terms).
enum class TriangleClass : std::uint8_t {
    Terminal,  ///< two contour edges: the end of a branch
    Sleeve,    ///< one contour edge (the paper's "split" triangle)
    Junction,  ///< no contour edge: where branches meet
};

/// The constrained Delaunay triangulation of a shape's contour samples, inside faces only.
///
/// Invariants:
/// 1. points holds the shape's loops one after the other; loopStart has #loops + 1 offsets.
/// 2. triangles, neighbors and classes have one entry per triangle; triangles are
///    counter-clockwise.
/// 3. Edge k of triangle t joins corners k+1 and k+2 (mod 3); neighbors[t][k] is the triangle
///    across it, or -1 when it is a contour edge.
/// 4. classes[t] matches the count of -1 entries in neighbors[t] (2, 1, 0).
struct Triangulation {
    std::vector<Vec2> points;                   ///< #P contour samples, sketch plane
    std::vector<int> loopStart;                 ///< #L+1 offsets into points
    std::vector<Tri> triangles;                 ///< #T
    std::vector<std::array<int, 3>> neighbors;  ///< #T
    std::vector<TriangleClass> classes;         ///< #T

    int loopOf(int point) const;
    int nextOnLoop(int point) const;
    int previousOnLoop(int point) const;
    int countOf(TriangleClass c) const;
};

/// Triangulates the shape with CGAL's constrained Delaunay triangulation and classifies the
/// triangles. Fails with TriangulationFailed if two samples coincide or constraints cross
/// (buildContours() rules both out, so this means a broken Shape).
Result<Triangulation> triangulateShape(const Shape& shape);

}  // namespace inkrig::geometry
