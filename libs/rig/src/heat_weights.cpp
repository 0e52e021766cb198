#include "heat_weights.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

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

// The squared distance from each vertex to the centre line of the joint it is bound to, near
// the spine node it is bound to: the line's segments on either side of that node's frame (the
// binding already found the nearest place along the spine). A joint's bones elsewhere count
// only where the node is on none of them.
std::vector<double> centreLineDistances(const geometry::Surface& surface, const Skeleton& skeleton,
                                        const std::vector<Binding>& bindings, int nodeCount) {
    const int J = int(skeleton.joints.size());
    // Per node, up to two (bone, frame) places: a joint's node ends one bone and starts another.
    std::vector<std::array<std::pair<int, int>, 2>> at(static_cast<size_t>(nodeCount),
                                                       {std::pair{-1, -1}, std::pair{-1, -1}});
    for (int b = 0; b < int(skeleton.bones.size()); ++b) {
        const Bone& bone = skeleton.bones[size_t(b)];
        for (int i = 0; i < int(bone.nodes.size()) && i < int(bone.frames.size()); ++i) {
            const int n = bone.nodes[size_t(i)];
            if (n < 0 || n >= nodeCount)
                continue;
            auto& slots = at[size_t(n)];
            (slots[0].first < 0 ? slots[0] : slots[1]) = {b, i};
        }
    }
    auto alongBone = [&](const Bone& bone, int i, const Vec3& p) {
        double best = (bone.frames[size_t(i)].position - p).squaredNorm();
        for (int k : {i - 1, i + 1})
            if (k >= 0 && k < int(bone.frames.size()))
                best = std::min(best, squaredSegmentDistance(bone.frames[size_t(i)].position,
                                                             bone.frames[size_t(k)].position, p));
        return best;
    };
    std::vector<double> distance(surface.positions.size());
    for (size_t v = 0; v < distance.size(); ++v) {
        const int joint = std::clamp(bindings[v].joint, 0, J - 1);
        const Vec3& p = surface.positions[v];
        double best = std::numeric_limits<double>::infinity();
        const int node = bindings[v].node;
        if (node >= 0 && node < nodeCount)
            for (const auto& [b, i] : at[size_t(node)])
                if (b >= 0 && skeleton.bones[size_t(b)].joint == joint)
                    best = std::min(best, alongBone(skeleton.bones[size_t(b)], i, p));
        if (!std::isfinite(best)) {  // not on its joint's bones: the whole of them
            best = (skeleton.joints[size_t(joint)].position - p).squaredNorm();
            for (const Bone& bone : skeleton.bones)
                if (bone.joint == joint)
                    for (int i = 0; i < int(bone.frames.size()); ++i)
                        best = std::min(best, alongBone(bone, i, p));
        }
        distance[v] = best;
    }
    return distance;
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

// Each vertex's unknown: its own, or for a back vertex (z < 0) its front twin's, the vertex at
// exactly its mirrored place (the back is made by negating the front's z). Every vertex its
// own when some back vertex has no twin.
std::vector<int> mirrorFold(const geometry::Surface& surface) {
    const int V = int(surface.positions.size());
    std::vector<int> fold(static_cast<size_t>(V));
    std::iota(fold.begin(), fold.end(), 0);
    struct Hash {
        size_t operator()(const Vec3& p) const {
            size_t h = 0;
            for (int k = 0; k < 3; ++k)
                h = h * 1000003u ^ std::hash<double>()(p[k]);
            return h;
        }
    };
    struct Equal {
        bool operator()(const Vec3& a, const Vec3& b) const { return a == b; }
    };
    std::unordered_map<Vec3, int, Hash, Equal> front;
    front.reserve(static_cast<size_t>(V));
    for (int v = 0; v < V; ++v)
        if (surface.positions[size_t(v)].z() > 0.0)
            front.emplace(surface.positions[size_t(v)], v);
    std::vector<int> twin(static_cast<size_t>(V), -1);
    for (int v = 0; v < V; ++v) {
        const Vec3& p = surface.positions[size_t(v)];
        if (!(p.z() < 0.0))
            continue;
        const auto found = front.find(Vec3(p.x(), p.y(), -p.z()));
        if (found == front.end())
            return fold;
        twin[size_t(v)] = found->second;
    }
    // The front and the rim numbered first, in order; the back takes its twin's number.
    int next = 0;
    for (int v = 0; v < V; ++v)
        if (twin[size_t(v)] < 0)
            fold[size_t(v)] = next++;
    for (int v = 0; v < V; ++v)
        if (twin[size_t(v)] >= 0)
            fold[size_t(v)] = fold[size_t(twin[size_t(v)])];
    return fold;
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
    Eigen::AlignedBox3d box;
    for (const Vec3& p : surface.positions)
        box.extend(p);
    const double floor2 = std::pow(1e-6 * box.diagonal().norm(), 2.0) + 1e-300;
    SparseMatrix laplacian;
    std::vector<double> area;
    cotangentLaplacian(surface, laplacian, area);
    const std::vector<double> d2 =
        centreLineDistances(surface, skeleton, bindings, int(shape.prunedAxis.nodes.size()));
    std::vector<double> heat(static_cast<size_t>(V), 0.0);
    for (int v = 0; v < V; ++v)
        heat[size_t(v)] = area[size_t(v)] / std::max(d2[size_t(v)], floor2);

    // (L + M H) w = M H p for every joint at once; L is the (positive) cotangent Laplacian.
    // The surface is its own mirror image across the sketch plane, and so are the heat and
    // the sources, so the solution is too: a back vertex takes its front twin's unknown (the
    // system Pᵀ A P of the folded unknowns has the same solution in half the size).
    const std::vector<int> fold = mirrorFold(surface);
    const int R = 1 + *std::max_element(fold.begin(), fold.end());
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(size_t(laplacian.nonZeros()) + size_t(V));
    std::vector<double> diagonal(heat);
    for (int k = 0; k < laplacian.outerSize(); ++k)
        for (SparseMatrix::InnerIterator it(laplacian, k); it; ++it) {
            entries.emplace_back(fold[size_t(it.row())], fold[size_t(it.col())], -it.value());
            diagonal[size_t(it.row())] += it.value();
        }
    for (int v = 0; v < V; ++v)
        entries.emplace_back(fold[size_t(v)], fold[size_t(v)], diagonal[size_t(v)]);
    SparseMatrix system(R, R);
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
    Eigen::MatrixXd sources = Eigen::MatrixXd::Zero(R, Eigen::Index(jointOfColumn.size()));
    for (int v = 0; v < V; ++v)
        sources(fold[size_t(v)], column[size_t(std::clamp(bindings[size_t(v)].joint, 0, J - 1))]) +=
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
            if (const double w = solution(fold[size_t(v)], c); w >= kDropped)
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
