#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "inkrig/viewport/scene_renderer.h"

// The renderer's per-vertex arrays, with no VTK: normals, validity, and weight colours.
namespace inkrig::viewport::detail {

/// Area-weighted unit vertex normals of `vertexCount` positions (#V by 3) over `triangles`;
/// a vertex on no triangle (or only degenerate ones) gets +z.
void computeNormals(const float* positions, std::ptrdiff_t vertexCount,
                    const std::vector<int>& triangles, float* normals);

/// Whether a mesh's arrays fit together: whole triples, normals empty or one per position, every
/// index a vertex.
bool meshIsValid(const MeshData& mesh);

/// A weight in [0, 1] as weight painting shows it: dark blue at 0, through cyan, green and
/// yellow, to red at 1 (outside [0, 1] or not a number: clamped, NaN as 0).
std::array<std::uint8_t, 3> weightColour(float weight);

}  // namespace inkrig::viewport::detail
