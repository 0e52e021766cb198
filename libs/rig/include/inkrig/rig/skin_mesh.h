#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "inkrig/geometry/surface.h"
#include "inkrig/rig/compute_weights.h"

namespace inkrig::rig {

using SkinMatrix = Eigen::Matrix<float, 3, 4>;

/// A skinned mesh in the flat float layout the skinning kernels are fast on.
struct SkinningMesh {
    std::vector<float> positions;  ///< #V×3 rest positions, model space
    std::vector<float> normals;    ///< #V×3 rest unit normals
    std::vector<std::array<std::uint16_t, kMaxInfluences>> joints;
    std::vector<std::array<float, kMaxInfluences>> weights;

    size_t vertexCount() const { return positions.size() / 3; }
    static SkinningMesh from(const geometry::Surface& surface, const SkinWeights& weights);
};

/// Which code skinLinear() and skinDualQuaternion() run. All give the same results to within
/// float rounding; the choice is for tests and benchmarks.
enum class SkinKernel {
    Best,     ///< the fastest the processor supports (AVX-512, else AVX2, else Generic)
    Avx2,     ///< AVX2 even where AVX-512 is available; Generic where AVX2 is not
    Generic,  ///< the portable code
};

/// Linear blend skinning, the paper's equation (1): v̄ = Σ wᵢ Mᵢ Lᵢ⁻¹ v with the matrices from
/// skinningMatrices(). Writes #V×3 positions and, when `normalsOut` is not null, #V×3 unit
/// normals. The joint indices must be valid for `matrices`.
void skinLinear(const SkinningMesh& mesh, std::span<const SkinMatrix> matrices, float* positionsOut,
                float* normalsOut = nullptr, SkinKernel kernel = SkinKernel::Best);

/// Dual-quaternion skinning (Kavan et al.): blends rigid motions instead of matrices, so
/// twisted joints keep their volume. Same arguments as skinLinear(); the matrices must be
/// rigid (they are, from skinningMatrices()).
void skinDualQuaternion(const SkinningMesh& mesh, std::span<const SkinMatrix> matrices,
                        float* positionsOut, float* normalsOut = nullptr,
                        SkinKernel kernel = SkinKernel::Best);

}  // namespace inkrig::rig
