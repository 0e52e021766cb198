#include "inkrig/rig/skin_mesh.h"

#include <algorithm>

#include <Eigen/Geometry>

#include "skin_kernels.h"

namespace inkrig::rig {
namespace {

#if defined(INKRIG_SKIN_SIMD)
using kernels::PaddedDualQuaternion;
using kernels::PaddedMatrix;
using kernels::TransposedDualQuaternions;
using kernels::TransposedMatrices;
static_assert(kernels::kInfluences == kMaxInfluences);

// The joint tables in the layouts the vector kernels load (skin_kernels.h).

// Each matrix as four padded columns (x y z 0): the AVX2 kernel's layout.
std::vector<PaddedMatrix> paddedColumns(std::span<const SkinMatrix> matrices) {
    std::vector<PaddedMatrix> columns(matrices.size(), PaddedMatrix{});
    for (size_t i = 0; i < matrices.size(); ++i)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r)
                columns[i].values[4 * c + r] = matrices[i](r, c);
    return columns;
}

// Each matrix as three padded rows (x y z t), then four zeros: the AVX-512 kernel's layout.
std::vector<PaddedMatrix> paddedRows(std::span<const SkinMatrix> matrices) {
    std::vector<PaddedMatrix> rows(matrices.size(), PaddedMatrix{});
    for (size_t i = 0; i < matrices.size(); ++i)
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c)
                rows[i].values[4 * r + c] = matrices[i](r, c);
    return rows;
}

bool hasAvx2() {
    static const bool supported = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return supported;
}

bool hasAvx512() {
    static const bool supported = hasAvx2() && __builtin_cpu_supports("avx512f") &&
                                  __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
    return supported;
}

TransposedMatrices transposedMatrices(std::span<const SkinMatrix> matrices) {
    TransposedMatrices t{};
    for (size_t j = 0; j < matrices.size(); ++j)
        for (int e = 0; e < 12; ++e)
            t.values[e][j] = matrices[j](e / 4, e % 4);
    return t;
}

// Row j0 holds every joint's dual quaternion negated where its rotation is on the far side of
// joint j0's (a negative real-part dot product): blending a vertex whose first joint is j0 then
// takes the shorter arc with no per-vertex sign test.
void signedPairs(const std::vector<float>& quaternions, size_t joints,
                 std::vector<PaddedDualQuaternion>& pairs) {
    pairs.resize(joints * joints);
    for (size_t a = 0; a < joints; ++a) {
        const float* qa = quaternions.data() + 8 * a;
        for (size_t b = 0; b < joints; ++b) {
            const float* qb = quaternions.data() + 8 * b;
            const float dot = qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3];
            const float sign = dot < 0.0f ? -1.0f : 1.0f;
            for (int c = 0; c < 8; ++c)
                pairs[a * joints + b].values[c] = sign * qb[c];
        }
    }
}

TransposedDualQuaternions transposedDualQuaternions(const std::vector<float>& quaternions,
                                                    size_t joints) {
    TransposedDualQuaternions t{};
    for (size_t a = 0; a < joints; ++a) {
        const float* qa = quaternions.data() + 8 * a;
        for (int c = 0; c < 8; ++c)
            t.values[c][a] = qa[c];
        for (size_t b = 0; b < joints; ++b) {
            const float* qb = quaternions.data() + 8 * b;
            if (qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3] < 0.0f)
                t.farSide[a] |= 1u << b;
        }
    }
    return t;
}

kernels::SkinArrays arraysOf(const SkinningMesh& mesh) {
    return {mesh.vertexCount(), mesh.positions.data(), mesh.normals.data(),
            reinterpret_cast<const std::uint16_t*>(mesh.joints.data()),
            reinterpret_cast<const float*>(mesh.weights.data())};
}
#endif

// Each joint's motion as a unit dual quaternion, 8 floats: real part r, dual part ½ t r.
std::vector<float> dualQuaternions(std::span<const SkinMatrix> matrices) {
    std::vector<float> result(matrices.size() * 8);
    for (size_t i = 0; i < matrices.size(); ++i) {
        const Eigen::Quaternionf r =
            Eigen::Quaternionf(Eigen::Matrix3f(matrices[i].leftCols<3>())).normalized();
        const Eigen::Vector3f t = matrices[i].col(3);
        const Eigen::Quaternionf d =
            Eigen::Quaternionf(0.0f, 0.5f * t.x(), 0.5f * t.y(), 0.5f * t.z()) * r;
        const float values[8] = {r.x(), r.y(), r.z(), r.w(), d.x(), d.y(), d.z(), d.w()};
        std::copy(values, values + 8, result.begin() + 8 * i);
    }
    return result;
}

void skinLinearGeneric(const SkinningMesh& mesh, std::span<const SkinMatrix> matrices,
                       float* positionsOut, float* normalsOut) {
    const size_t count = mesh.vertexCount();
    const float* positions = mesh.positions.data();
    const float* normals = mesh.normals.data();
    for (size_t v = 0; v < count; ++v) {
        const auto& j = mesh.joints[v];
        const auto& w = mesh.weights[v];
        // Weights are sorted: a vertex on one bone (most of them) needs one matrix.
        SkinMatrix m = w[0] * matrices[j[0]];
        for (int k = 1; k < kMaxInfluences && w[k] > 0.0f; ++k)
            m.noalias() += w[k] * matrices[j[k]];
        const Eigen::Map<const Eigen::Vector3f> p(positions + 3 * v);
        Eigen::Map<Eigen::Vector3f>(positionsOut + 3 * v) = m.leftCols<3>() * p + m.col(3);
        if (normalsOut) {
            const Eigen::Map<const Eigen::Vector3f> n(normals + 3 * v);
            Eigen::Map<Eigen::Vector3f>(normalsOut + 3 * v) = (m.leftCols<3>() * n).normalized();
        }
    }
}

void skinDualQuaternionGeneric(const SkinningMesh& mesh, const std::vector<float>& quaternions,
                               float* positionsOut, float* normalsOut) {
    const size_t count = mesh.vertexCount();
    auto part = [&](int joint, int offset) {
        return Eigen::Map<const Eigen::Vector4f>(quaternions.data() + 8 * joint + offset);
    };
    for (size_t v = 0; v < count; ++v) {
        const auto& j = mesh.joints[v];
        const auto& w = mesh.weights[v];
        Eigen::Vector4f br = w[0] * part(j[0], 0);
        Eigen::Vector4f bd = w[0] * part(j[0], 4);
        for (int k = 1; k < kMaxInfluences && w[k] > 0.0f; ++k) {
            // Blend along the shorter arc: q and −q are the same rotation.
            const float s = part(j[k], 0).dot(part(j[0], 0)) < 0.0f ? -w[k] : w[k];
            br += s * part(j[k], 0);
            bd += s * part(j[k], 4);
        }
        const float norm = br.norm();
        const float inverse = norm > 1e-12f ? 1.0f / norm : 1.0f;
        const Eigen::Quaternionf r(Eigen::Vector4f(br * inverse));
        const Eigen::Quaternionf d(Eigen::Vector4f(bd * inverse));
        const Eigen::Vector3f translation = 2.0f * (d * r.conjugate()).vec();  // t = 2 d r*
        const Eigen::Map<const Eigen::Vector3f> p(mesh.positions.data() + 3 * v);
        Eigen::Map<Eigen::Vector3f>(positionsOut + 3 * v) = r * p + translation;
        if (normalsOut) {
            const Eigen::Map<const Eigen::Vector3f> n(mesh.normals.data() + 3 * v);
            Eigen::Map<Eigen::Vector3f>(normalsOut + 3 * v) = (r * n).normalized();
        }
    }
}

}  // namespace

SkinningMesh SkinningMesh::from(const geometry::Surface& surface, const SkinWeights& weights) {
    SkinningMesh mesh;
    mesh.positions.reserve(surface.positions.size() * 3);
    mesh.normals.reserve(surface.normals.size() * 3);
    for (const auto& p : surface.positions)
        for (int k = 0; k < 3; ++k)
            mesh.positions.push_back(static_cast<float>(p[k]));
    for (const auto& n : surface.normals)
        for (int k = 0; k < 3; ++k)
            mesh.normals.push_back(static_cast<float>(n[k]));
    mesh.joints = weights.joints;
    mesh.weights = weights.weights;
    return mesh;
}

void skinLinear(const SkinningMesh& mesh, std::span<const SkinMatrix> matrices, float* positionsOut,
                float* normalsOut, [[maybe_unused]] SkinKernel kernel) {
    if (mesh.vertexCount() == 0)
        return;
#if defined(INKRIG_SKIN_SIMD)
    const kernels::SkinArrays arrays = arraysOf(mesh);
    const bool avx512 = kernel == SkinKernel::Best && hasAvx512();
    if (avx512 && matrices.size() <= kernels::kFewJoints) {
        kernels::skinLinearAvx512FewJoints(arrays, transposedMatrices(matrices), positionsOut,
                                           normalsOut);
        return;
    }
    if (avx512) {
        kernels::skinLinearAvx512(arrays, paddedRows(matrices).data(), positionsOut, normalsOut);
        return;
    }
    if (kernel != SkinKernel::Generic && hasAvx2()) {
        kernels::skinLinearAvx2(arrays, paddedColumns(matrices).data(), positionsOut, normalsOut);
        return;
    }
#endif
    skinLinearGeneric(mesh, matrices, positionsOut, normalsOut);
}

void skinDualQuaternion(const SkinningMesh& mesh, std::span<const SkinMatrix> matrices,
                        float* positionsOut, float* normalsOut,
                        [[maybe_unused]] SkinKernel kernel) {
    const size_t count = mesh.vertexCount();
    if (count == 0)
        return;
    const std::vector<float> quaternions = dualQuaternions(matrices);
#if defined(INKRIG_SKIN_SIMD)
    const kernels::SkinArrays arrays = arraysOf(mesh);
    const size_t jointCount = matrices.size();
    const bool avx512 = kernel == SkinKernel::Best && hasAvx512();
    if (avx512 && jointCount <= kernels::kFewJoints) {
        kernels::skinDualQuaternionAvx512FewJoints(
            arrays, transposedDualQuaternions(quaternions, jointCount), positionsOut, normalsOut);
        return;
    }
    // The signed pair table has a row per joint: worth building while it is small next to the
    // mesh.
    if (avx512 && jointCount * jointCount <= count / 4) {
        // Reused between calls, as is the AVX2 kernel's blend buffer.
        thread_local std::vector<PaddedDualQuaternion> pairs;
        signedPairs(quaternions, jointCount, pairs);
        kernels::skinDualQuaternionAvx512(arrays, pairs.data(), jointCount, positionsOut,
                                          normalsOut);
        return;
    }
    if (kernel != SkinKernel::Generic && hasAvx2()) {
        // Reused between calls: a fresh 32-byte-per-vertex buffer each frame costs page faults.
        thread_local std::vector<float> blended;
        if (blended.size() < 8 * count)
            blended.resize(8 * count);
        kernels::skinDualQuaternionAvx2(arrays, quaternions.data(), blended.data(), positionsOut,
                                        normalsOut);
        return;
    }
#endif
    skinDualQuaternionGeneric(mesh, quaternions, positionsOut, normalsOut);
}

}  // namespace inkrig::rig
