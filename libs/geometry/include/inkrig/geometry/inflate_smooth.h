#pragma once

#include "inkrig/base/error.h"
#include "inkrig/geometry/inflation_params.h"
#include "inkrig/geometry/prune_chordal_axis.h"
#include "inkrig/geometry/surface.h"

namespace inkrig::geometry {

/// Smooth inflation: solves −Δh = 1 with h = 0 on the contour (cotangent Laplacian on the
/// shape's triangulation around the pruned axis, Eigen's sparse Cholesky) and raises each
/// vertex to amount × √(2h): a half circle across a long strip of any width, a half ellipse
/// of height R/√2 on a disc of radius R, and no crease along the axis or at junctions. The
/// mesh has the same vertices and triangles as inflateTeddy() with the same parameters.
/// Fails with SurfaceFailed only if the inputs break their invariants.
Result<Surface> inflateSmooth(const Triangulation& triangulation, const PrunedAxis& axis,
                              const InflationParams& params);

}  // namespace inkrig::geometry
