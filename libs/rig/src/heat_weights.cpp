#include "heat_weights.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace inkrig::rig {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Weights below this are dropped.
constexpr double kDropped = 1.0 / 256.0;

double squaredSegmentDistance(const Vec3& a, const Vec3& b, const Vec3& p) {
    const Vec3 ab = b - a;
    const double l2 = ab.squaredNorm();
    const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).squaredNorm();
}

// Each joint's centre line: the frames of the bones it carries, as polylines.
std::vector<std::vector<std::vector<Vec3>>> centreLines(const Skeleton& skeleton) {
    std::vector<std::vector<std::vector<Vec3>>> lines(skeleton.joints.size());
    for (const Bone& bone : skeleton.bones) {
        std::vector<Vec3> line;
        for (const BoneFrame& frame : bone.frames)
            line.push_back(frame.position);
        if (!line.empty() && bone.joint >= 0 && bone.joint < int(lines.size()))
            lines[size_t(bone.joint)].push_back(std::move(line));
    }
    return lines;
}

double squaredDistanceToLines(const std::vector<std::vector<Vec3>>& lines, const Vec3& fallback,
                              const Vec3& p) {
    double best =
        lines.empty() ? (fallback - p).squaredNorm() : std::numeric_limits<double>::infinity();
    for (const std::vector<Vec3>& line : lines) {
        if (line.size() == 1)
            best = std::min(best, (line.front() - p).squaredNorm());
        for (size_t i = 0; i + 1 < line.size(); ++i)
            best = std::min(best, squaredSegmentDistance(line[i], line[i + 1], p));
    }
    return best;
}

// The cotangent weights of the edges, each clamped at 0 so that the heat stays in [0, 1] on
// obtuse triangles, and each vertex's lumped area (a third of its triangles').
void cotangentLaplacian(const geometry::Surface& surface, SparseMatrix& weights,
                        std::vector<double>& area) {
    const int V = int(surface.positions.size());
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(surface.triangles.size() * 6);
    area.assign(size_t(V), 0.0);
    for (const geometry::Tri& t : surface.triangles) {
        const Vec3& a = surface.positions[size_t(t[0])];
        const Vec3& b = surface.positions[size_t(t[1])];
        const Vec3& c = surface.positions[size_t(t[2])];
        const double doubleArea = (b - a).cross(c - a).norm();
        if (!(doubleArea > 0.0))
            continue;
        for (int k = 0; k < 3; ++k) {
            area[size_t(t[k])] += doubleArea / 6.0;
            // The angle at corner k faces the edge between the other two.
            const Vec3& o = surface.positions[size_t(t[k])];
            const int i = t[(k + 1) % 3], j = t[(k + 2) % 3];
            const Vec3 u = surface.positions[size_t(i)] - o, w = surface.positions[size_t(j)] - o;
            const double halfCot = 0.5 * u.dot(w) / doubleArea;
            entries.emplace_back(i, j, halfCot);
            entries.emplace_back(j, i, halfCot);
        }
    }
    weights.resize(V, V);
    weights.setFromTriplets(entries.begin(), entries.end());
    for (int k = 0; k < weights.outerSize(); ++k)
        for (SparseMatrix::InnerIterator it(weights, k); it; ++it)
            it.valueRef() = std::max(it.value(), 0.0);
}

float quantize(double w) {
    return static_cast<float>(std::round(std::clamp(w, 0.0, 1.0) * 65536.0) / 65536.0);
}

}  // namespace

SkinWeights computeHeatWeights(const geometry::ShapeModel& shape, const Skeleton& skeleton,
                               const std::vector<Binding>& bindings) {
    const geometry::Surface& surface = shape.surface;
    const int V = int(surface.positions.size());
    const int J = int(skeleton.joints.size());
    if (V == 0 || J == 0 || bindings.size() != size_t(V))
        return {};

    // The heat each vertex gets from the joint it is bound to: 1/d².
    const auto lines = centreLines(skeleton);
    Eigen::AlignedBox3d box;
    for (const Vec3& p : surface.positions)
        box.extend(p);
    const double floor2 = std::pow(1e-6 * box.diagonal().norm(), 2.0) + 1e-300;
    SparseMatrix laplacian;
    std::vector<double> area;
    cotangentLaplacian(surface, laplacian, area);

    std::vector<double> heat(static_cast<size_t>(V), 0.0);
    for (int v = 0; v < V; ++v) {
        const int joint = std::clamp(bindings[size_t(v)].joint, 0, J - 1);
        const double d2 =
            squaredDistanceToLines(lines[size_t(joint)], skeleton.joints[size_t(joint)].position,
                                   surface.positions[size_t(v)]);
        heat[size_t(v)] = area[size_t(v)] / std::max(d2, floor2);
    }

    // (L + M H) w = M H p for every joint at once; L is the (positive) cotangent Laplacian.
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(size_t(laplacian.nonZeros()) + size_t(V));
    std::vector<double> diagonal(heat);
    for (int k = 0; k < laplacian.outerSize(); ++k)
        for (SparseMatrix::InnerIterator it(laplacian, k); it; ++it) {
            entries.emplace_back(int(it.row()), int(it.col()), -it.value());
            diagonal[size_t(it.row())] += it.value();
        }
    for (int v = 0; v < V; ++v)
        entries.emplace_back(v, v, diagonal[size_t(v)]);
    SparseMatrix system(V, V);
    system.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<SparseMatrix> solver(system);
    if (solver.info() != Eigen::Success)
        return {};

    // Only the joints that heat some vertex have a column.
    std::vector<int> column(size_t(J), -1), jointOfColumn;
    for (const Binding& b : bindings) {
        const int joint = std::clamp(b.joint, 0, J - 1);
        if (column[size_t(joint)] < 0) {
            column[size_t(joint)] = int(jointOfColumn.size());
            jointOfColumn.push_back(joint);
        }
    }
    Eigen::MatrixXd sources = Eigen::MatrixXd::Zero(V, Eigen::Index(jointOfColumn.size()));
    for (int v = 0; v < V; ++v)
        sources(v, column[size_t(std::clamp(bindings[size_t(v)].joint, 0, J - 1))]) =
            heat[size_t(v)];
    const Eigen::MatrixXd solution = solver.solve(sources);
    if (solver.info() != Eigen::Success || !solution.allFinite())
        return {};

    SkinWeights result;
    result.joints.resize(size_t(V));
    result.weights.resize(size_t(V));
    std::vector<std::pair<double, int>> influence;
    for (int v = 0; v < V; ++v) {
        influence.clear();
        for (Eigen::Index c = 0; c < solution.cols(); ++c)
            if (const double w = solution(v, c); w >= kDropped)
                influence.emplace_back(w, jointOfColumn[size_t(c)]);
        const int own = std::clamp(bindings[size_t(v)].joint, 0, J - 1);
        if (influence.empty())
            influence.emplace_back(1.0, own);
        // The 4 largest, renormalised.
        const size_t kept = std::min<size_t>(influence.size(), kMaxInfluences);
        std::partial_sort(influence.begin(), influence.begin() + kept, influence.end(),
                          [](const auto& x, const auto& y) {
                              return x.first > y.first ||
                                     (x.first == y.first && x.second < y.second);
                          });
        double sum = 0.0;
        for (size_t k = 0; k < kept; ++k)
            sum += influence[k].first;
        // Multiples of 2⁻¹⁶, exact in float; the largest takes what is left, so the sum is
        // exactly 1 and the order stays decreasing.
        auto& joints = result.joints[size_t(v)];
        auto& weights = result.weights[size_t(v)];
        joints.fill(0);
        weights.fill(0.0f);
        float rest = 1.0f;
        int slot = 1;
        for (size_t k = 1; k < kept; ++k) {
            const float w = quantize(influence[k].first / sum);
            if (w <= 0.0f)
                continue;
            joints[size_t(slot)] = static_cast<std::uint16_t>(influence[k].second);
            weights[size_t(slot)] = w;
            rest -= w;
            ++slot;
        }
        joints[0] = static_cast<std::uint16_t>(influence[0].second);
        weights[0] = rest;
        // Two near-equal weights can swap in the rounding.
        for (int k = 1; k < slot && weights[size_t(k)] > weights[size_t(k - 1)]; ++k) {
            std::swap(weights[size_t(k)], weights[size_t(k - 1)]);
            std::swap(joints[size_t(k)], joints[size_t(k - 1)]);
        }
    }
    return result;
}

}  // namespace inkrig::rig
