#pragma once

#include "inkrig/base/error.h"
#include "inkrig/geometry/inflation_params.h"
#include "inkrig/geometry/prune_chordal_axis.h"
#include "inkrig/geometry/surface.h"

namespace inkrig::geometry {

/// The paper's inflation: every pruned-axis node is raised to amount × its distance from the
/// contour, and every edge from a node to a contour sample becomes a quarter oval sampled with
/// params.rings segments; the back half mirrors the front. Fails with SurfaceFailed only if the
/// inputs break their invariants.
Result<Surface> inflateTeddy(const Triangulation& triangulation, const PrunedAxis& axis,
                             const InflationParams& params);

}  // namespace inkrig::geometry
