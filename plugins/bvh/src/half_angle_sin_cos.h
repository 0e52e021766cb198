#pragma once

#include <cstddef>

namespace inkrig::bvh {

/// Sines and cosines of half of each of `count` angles in degrees (the quaternion of a rotation
/// by θ is (cos θ/2, sin θ/2 · axis)): #count values each, to within 2 ulp of std::sin and
/// std::cos of the half angle in radians. The arrays must not overlap.
void halfAngleSinCos(const double* degrees, double* sines, double* cosines, size_t count);

}  // namespace inkrig::bvh
