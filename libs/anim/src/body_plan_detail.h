#pragma once

#include <cstddef>
#include <vector>

#include "inkrig/anim/find_body_plan.h"

namespace inkrig::anim::detail {

/// Per limb (rig::limbChains() index): whether one of `legs` is on it. `limbOf`:
/// rig::limbOfJoints().
std::vector<bool> limbsWithLegs(const std::vector<int>& limbOf, const std::vector<DrawnLeg>& legs,
                                size_t limbCount);

}  // namespace inkrig::anim::detail
