#pragma once

#include <vector>

#include "inkrig/base/error.h"
#include "inkrig/geometry/surface.h"
#include "inkrig/geometry/triangulate_shape.h"

namespace inkrig::geometry {

// A height field over the shape: the front half of the surface before mirroring.
// The first #P vertices are the contour samples (height 0), in Triangulation order.
struct HeightField {
    std::vector<Vec2> points;           // #V sketch plane
    std::vector<double> heights;        // #V, ≥ 0
    std::vector<VertexOrigin> origins;  // #V, front
    std::vector<Tri> triangles;         // counter-clockwise, tiling the shape
};

// Mirrors the height field to a closed surface (rim vertices shared by both halves) with
// area-weighted vertex normals. The result is closed and 2-manifold when the height field
// tiles the shape and is positive inside; tests check that with checkSurface() and OpenMesh.
// Fails with SurfaceFailed on a triangle with a repeated corner.
Result<Surface> liftHeightField(const HeightField& field, const Triangulation& triangulation);

}  // namespace inkrig::geometry
