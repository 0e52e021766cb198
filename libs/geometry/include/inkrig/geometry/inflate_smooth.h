#pragma once

#include "inkrig/base/error.h"
#include "inkrig/geometry/inflation_params.h"
#include "inkrig/geometry/prune_chordal_axis.h"
#include "inkrig/geometry/surface.h"

namespace inkrig::geometry {

/// Smooth inflation: solves −Δh = 1 with h = 0 on the contour (cotangent Laplacian on the
/// shape's triangulation around the pruned axis, Eigen's sparse Cholesky), and raises each
/// vertex to amount × √(2h). Across a long strip of half-width w this is exactly a half circle
/// of radius w; elsewhere each cross-section is a quarter ellipse, and there is no crease along
/// the axis or at junctions. The coarse solve puts a disc's top about 15% above the continuous
/// solution's R/√2. The mesh has the same vertices and triangles as inflateTeddy() with the same
/// parameters. Fails with SurfaceFailed only if the inputs break their invariants.
Result<Surface> inflateSmooth(const Triangulation& triangulation, const PrunedAxis& axis,
                              const InflationParams& params);

}  // namespace inkrig::geometry
