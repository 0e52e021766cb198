#include "mesh_arrays.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace inkrig::viewport::detail {

void computeNormals(const float* positions, std::ptrdiff_t vertexCount,
                    const std::vector<int>& triangles, float* normals) {
    std::fill(normals, normals + 3 * vertexCount, 0.0f);
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const int a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
        const Eigen::Map<const Eigen::Vector3f> pa(positions + 3 * a), pb(positions + 3 * b),
            pc(positions + 3 * c);
        const Eigen::Vector3f n = (pb - pa).cross(pc - pa);
        for (const int v : {a, b, c})
            Eigen::Map<Eigen::Vector3f>(normals + 3 * v) += n;
    }
    for (std::ptrdiff_t v = 0; v < vertexCount; ++v) {
        Eigen::Map<Eigen::Vector3f> n(normals + 3 * v);
        const float length = n.norm();
        if (length > 0.0f)
            n /= length;
        else
            n = Eigen::Vector3f::UnitZ();
    }
}

bool meshIsValid(const MeshData& mesh) {
    if (mesh.positions.size() % 3 != 0 || mesh.triangles.size() % 3 != 0)
        return false;
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size())
        return false;
    const auto vertexCount = static_cast<long long>(mesh.positions.size() / 3);
    return std::all_of(mesh.triangles.begin(), mesh.triangles.end(),
                       [&](int i) { return i >= 0 && i < vertexCount; });
}

std::array<std::uint8_t, 3> weightColour(float weight) {
    // Five stops, evenly spaced: blue, cyan, green, yellow, red.
    static constexpr std::array<std::array<float, 3>, 5> kStops{{{0.05f, 0.10f, 0.55f},
                                                                 {0.05f, 0.65f, 0.85f},
                                                                 {0.15f, 0.80f, 0.20f},
                                                                 {0.95f, 0.85f, 0.10f},
                                                                 {0.90f, 0.12f, 0.08f}}};
    const float w = std::isnan(weight) ? 0.0f : std::clamp(weight, 0.0f, 1.0f);
    const float at = w * float(kStops.size() - 1);
    const size_t i = std::min(size_t(at), kStops.size() - 2);
    const float t = at - float(i);
    std::array<std::uint8_t, 3> rgb{};
    for (size_t c = 0; c < 3; ++c)
        rgb[c] =
            std::uint8_t(std::lround(255.0f * ((1.0f - t) * kStops[i][c] + t * kStops[i + 1][c])));
    return rgb;
}

}  // namespace inkrig::viewport::detail
