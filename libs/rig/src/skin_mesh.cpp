#include "inkrig/rig/skin_mesh.h"

#include <cmath>

#include <Eigen/Geometry>

namespace inkrig::rig {

SkinningMesh SkinningMesh::from(const geometry::Surface& surface, const SkinWeights& weights) {
    SkinningMesh mesh;
    mesh.positions.reserve(surface.positions.size() * 3);
    mesh.normals.reserve(surface.normals.size() * 3);
    for (const auto& p : surface.positions)
        for (int k = 0; k < 3; ++k) mesh.positions.push_back(static_cast<float>(p[k]));
    for (const auto& n : surface.normals)
        for (int k = 0; k < 3; ++k) mesh.normals.push_back(static_cast<float>(n[k]));
    mesh.joints = weights.joints;
    mesh.weights = weights.weights;
    return mesh;
}

void skinLinear(const SkinningMesh& mesh, std::span<const SkinMatrix> matrices, float* positionsOut,
                float* normalsOut) {
    const size_t count = mesh.vertexCount();
    const float* positions = mesh.positions.data();
    const float* normals = mesh.normals.data();
    for (size_t v = 0; v < count; ++v) {
        const auto& j = mesh.joints[v];
        const auto& w = mesh.weights[v];
        // Weights are sorted: a vertex on one bone (most of them) needs one matrix.
        SkinMatrix m = w[0] * matrices[j[0]];
        for (int k = 1; k < kMaxInfluences && w[k] > 0.0f; ++k) m.noalias() += w[k] * matrices[j[k]];
        const Eigen::Map<const Eigen::Vector3f> p(positions + 3 * v);
        Eigen::Map<Eigen::Vector3f>(positionsOut + 3 * v) = m.leftCols<3>() * p + m.col(3);
        if (normalsOut) {
            const Eigen::Map<const Eigen::Vector3f> n(normals + 3 * v);
            Eigen::Map<Eigen::Vector3f>(normalsOut + 3 * v) = (m.leftCols<3>() * n).normalized();
        }
    }
}

void skinDualQuaternion(const SkinningMesh& mesh, std::span<const SkinMatrix> matrices,
                        float* positionsOut, float* normalsOut) {
    // Each joint's motion as a unit dual quaternion: real part r, dual part d = ½ t r.
    std::vector<Eigen::Vector4f> real(matrices.size()), dual(matrices.size());
    for (size_t i = 0; i < matrices.size(); ++i) {
        const Eigen::Quaternionf r(Eigen::Matrix3f(matrices[i].leftCols<3>()));
        const Eigen::Vector3f t = matrices[i].col(3);
        const Eigen::Quaternionf d = Eigen::Quaternionf(0.0f, 0.5f * t.x(), 0.5f * t.y(), 0.5f * t.z()) * r;
        real[i] = r.normalized().coeffs();
        dual[i] = d.coeffs();
    }
    const size_t count = mesh.vertexCount();
    for (size_t v = 0; v < count; ++v) {
        const auto& j = mesh.joints[v];
        const auto& w = mesh.weights[v];
        Eigen::Vector4f br = w[0] * real[j[0]];
        Eigen::Vector4f bd = w[0] * dual[j[0]];
        for (int k = 1; k < kMaxInfluences && w[k] > 0.0f; ++k) {
            // Blend along the shorter arc: q and −q are the same rotation.
            const float s = real[j[k]].dot(real[j[0]]) < 0.0f ? -w[k] : w[k];
            br += s * real[j[k]];
            bd += s * dual[j[k]];
        }
        const float norm = br.norm();
        const float inverse = norm > 1e-12f ? 1.0f / norm : 1.0f;
        const Eigen::Quaternionf r(Eigen::Vector4f(br * inverse));
        const Eigen::Quaternionf d(Eigen::Vector4f(bd * inverse));
        // Translation t = 2 d r*.
        const Eigen::Quaternionf t = d * r.conjugate();
        const Eigen::Vector3f translation = 2.0f * t.vec();
        const Eigen::Map<const Eigen::Vector3f> p(mesh.positions.data() + 3 * v);
        Eigen::Map<Eigen::Vector3f>(positionsOut + 3 * v) = r * p + translation;
        if (normalsOut) {
            const Eigen::Map<const Eigen::Vector3f> n(mesh.normals.data() + 3 * v);
            Eigen::Map<Eigen::Vector3f>(normalsOut + 3 * v) = (r * n).normalized();
        }
    }
}

}  // namespace inkrig::rig
