#pragma once

#include "inkrig/base/error.h"
#include "inkrig/geometry/inflation_params.h"
#include "inkrig/geometry/prune_chordal_axis.h"
#include "inkrig/geometry/surface.h"

namespace inkrig::geometry {

/// Smooth inflation: refines the triangulation with interior points, solves −Δh = 1 (cotangent
/// Laplacian, Eigen's sparse Cholesky) with h = 0 on the contour, and raises each vertex to
/// amount × √(2h): exactly a half circle across a long strip of any width, an ellipse of
/// height R/√2 on a disc of radius R, with no crease anywhere. The axis gives the widest
/// part's radius, which sets the interior density (params.rings rings across it).
/// Fails with TriangulationFailed or SurfaceFailed only on broken inputs.
Result<Surface> inflateSmooth(const Triangulation& triangulation, const PrunedAxis& axis,
                              const InflationParams& params);

}  // namespace inkrig::geometry
