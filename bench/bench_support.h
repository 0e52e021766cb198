#pragma once

#include <vector>

#include "inkrig/geometry/types.h"

namespace inkrig::bench {

/// The bundled lobster sketch (the paper's most complex model).
const std::vector<geometry::Outline>& lobsterOutlines();

/// The spacing that resamples the lobster to `samples` contour samples (±1).
double lobsterSpacingFor(int samples);

/// CGAL's constrained Delaunay triangulation of one closed polygon, nothing else: the
/// baseline the pipeline is compared with. Returns the number of finite faces.
int bareCdt(const std::vector<geometry::Vec2>& polygon);

}  // namespace inkrig::bench
