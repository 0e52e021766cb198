#pragma once

#include <memory>

#include "inkrig/rig/compute_weights.h"

namespace inkrig::rig {

/// Heat-class weights: each joint's weight is the steady heat on the surface, diffused by the
/// cotangent Laplacian, from its bones' curved centre lines. A vertex is heated by the joint
/// its spine binding gives it (what it sees along the spine tree), with strength 1/d² at its
/// distance d from the spine where it is bound (Baran and Popović, "Automatic rigging and
/// animation of 3D characters", 2007). One sparse Cholesky factorisation per surface serves
/// every joint; `system` keeps it, and is used again when it was made from the same surface,
/// spine and binding (a joint edit changes none of them), else replaced. The 4 largest weights
/// are kept, those below 1/256 dropped, and the rest renormalised. Empty weights when the
/// system cannot be factorised, or when joints × unknowns pass 10⁷ (thousands of joints on a
/// huge mesh, which would take minutes and gigabytes).
SkinWeights computeHeatWeights(const geometry::ShapeModel& shape, const SpineTree& tree,
                               const Skeleton& skeleton, const std::vector<Binding>& bindings,
                               std::shared_ptr<const HeatSystem>& system);

}  // namespace inkrig::rig
