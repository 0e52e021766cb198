#pragma once

#include <algorithm>
#include <cmath>
#include <memory>

#include "inkrig/rig/compute_weights.h"

namespace inkrig::rig {

/// A weight clamped to [0, 1] and rounded to a multiple of 2⁻¹⁶, exact in float, so that a
/// vertex's weights sum to exactly 1 when the largest takes what the others leave.
inline float quantizeWeight(double w) {
    return static_cast<float>(std::round(std::clamp(w, 0.0, 1.0) * 65536.0) / 65536.0);
}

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
