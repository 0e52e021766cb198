#pragma once

#include "inkrig/rig/compute_weights.h"

namespace inkrig::rig {

/// Heat-class weights: each joint's weight is the steady heat on the surface, diffused by the
/// cotangent Laplacian, from its bones' curved centre lines. A vertex is heated by the joint
/// its spine binding gives it (what it sees along the spine tree), with strength 1/d² at its
/// distance d from that joint's centre line (Baran and Popović, "Automatic rigging and
/// animation of 3D characters", 2007). One sparse Cholesky factorisation per mesh serves every
/// joint. The 4 largest weights are kept, those below 1/256 dropped, and the rest
/// renormalised.
SkinWeights computeHeatWeights(const geometry::ShapeModel& shape, const Skeleton& skeleton,
                               const std::vector<Binding>& bindings);

}  // namespace inkrig::rig
