#pragma once

#include <vector>

#include "inkrig/geometry/surface.h"
#include "inkrig/rig/compute_weights.h"
#include "inkrig/rig/skeleton.h"

namespace inkrig::rig {

/// The body's field (BodyField) from the surface vertices bound to the root's bones
/// (Binding::joint 0), over their footprint in the sketch plane with a margin of a quarter of
/// its size: each cell holds the highest such vertex over it, small gaps between vertices are
/// closed, and the distance to the outline is exact (a Euclidean distance transform). Cells
/// are about half the mean distance between neighbouring vertices, at most 256 a side. An
/// empty field when no vertex is bound to the root.
BodyField measureBodyField(const geometry::Surface& surface, const std::vector<Binding>& bindings);

}  // namespace inkrig::rig
