#include "heat_weights.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <numeric>
#include <unordered_map>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace inkrig::rig {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Weights below this are dropped.
constexpr double kDropped = 1.0 / 256.0;

// At most this many unknowns × joints in one solve: 80 MB of solution, a second or so. The
// lobster needs 340 000 of them; a drawing of 4 591 joints over 240 000 vertices needed 10⁹.
constexpr double kHeatBudget = 1e7;

// The squared distance from each vertex to the spine where it is bound (the closest point of
// the spine edges around its node, in the sketch plane, where the curved bones lie): the
// distance to the centre line of the bone that carries it. It depends on the surface and the
// spine alone, not on where the joints are.
std::vector<double> spineDistances(const geometry::ShapeModel& shape, const SpineTree& tree,
                                   const std::vector<Binding>& bindings) {
    const geometry::PrunedAxis& axis = shape.prunedAxis;
    const int N = int(axis.nodes.size());
    std::vector<double> distance(bindings.size(), 0.0);
    for (size_t v = 0; v < bindings.size(); ++v) {
        const Vec3& p = shape.surface.positions[v];
        const int node = bindings[v].node;
        Vec2 on = p.head<2>();
        if (node >= 0 && node < N) {
            on = axis.nodes[size_t(node)].position;
            const int up = tree.parent[size_t(node)];
            const double span =
                up >= 0 ? tree.distance[size_t(node)] - tree.distance[size_t(up)] : 0.0;
            if (up >= 0 && span > 0.0) {
                const double t =
                    std::clamp((bindings[v].arc - tree.distance[size_t(up)]) / span, 0.0, 1.0);
                on = axis.nodes[size_t(up)].position +
                     t * (axis.nodes[size_t(node)].position - axis.nodes[size_t(up)].position);
            }
        }
        distance[v] = (p.head<2>() - on).squaredNorm() + p.z() * p.z();
    }
    return distance;
}

// A vertex nearer to its bone than this many rim spacings is heated as if it were this far:
// where a part is thin (an antenna, a finger) the heat 1/d² pins the weights to the nearest
// bone so hard that they change from one bone to the next across a single edge, a blend the
// mesh cannot show.
constexpr double kNearestHeated = 3.0;

// The mean length of the rim's edges (both ends in the sketch plane): the contour's spacing.
double rimSpacing(const geometry::Surface& surface) {
    double total = 0.0;
    int edges = 0;
    for (const geometry::Tri& t : surface.triangles)
        for (int k = 0; k < 3; ++k) {
            const Vec3& a = surface.positions[size_t(t[k])];
            const Vec3& b = surface.positions[size_t(t[(k + 1) % 3])];
            if (a.z() == 0.0 && b.z() == 0.0) {
                total += (a - b).norm();
                ++edges;
            }
        }
    return edges > 0 ? total / edges : 0.0;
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

}  // namespace

namespace {

// A 64-bit digest (FNV-1a over words, with a shift to mix the high bits down) of what a heat
// system is made from: the surface, the spine's arc
// lengths and each vertex's place on the spine. Two different inputs share one with
// probability 2⁻⁶⁴, and the sizes are compared too.
class Digest {
public:
    template <typename T>
    void add(const std::vector<T>& items) {
        add(items.size());
        // Eight bytes at a time (FNV-1a's step on words), the tail padded with zeros.
        const auto* bytes = reinterpret_cast<const unsigned char*>(items.data());
        const size_t size = items.size() * sizeof(T);
        for (size_t i = 0; i < size; i += 8) {
            std::uint64_t word = 0;
            std::memcpy(&word, bytes + i, std::min<size_t>(8, size - i));
            add(word);
        }
    }
    void add(std::uint64_t word) {
        m_value = (m_value ^ word) * 1099511628211ull;
        m_value ^= m_value >> 29;
    }
    std::uint64_t value() const { return m_value; }

private:
    std::uint64_t m_value = 14695981039346656037ull;
};

std::uint64_t digestOf(const geometry::ShapeModel& shape, const SpineTree& tree,
                       const std::vector<Binding>& bindings) {
    Digest digest;
    digest.add(shape.surface.positions);
    digest.add(shape.surface.triangles);
    digest.add(tree.distance);
    std::vector<std::pair<std::int64_t, double>> places;
    places.reserve(bindings.size());
    for (const Binding& b : bindings)
        places.emplace_back(b.node, b.arc);
    digest.add(places);
    return digest.value();
}

// Inside a limb, each joint's heat spreads over this many part radii on either side of it
// along the spine: there the vertices heat both bones, by a smooth step of how far past the
// joint they are. Bone heat alone blends over about one radius, so steeply that the inside of
// a bend folds through itself and the weights jump by up to 0.4 across an edge.
constexpr double kSpread = 1.5;

// How a vertex's heat is shared between its own bone, the bone before it and the bone after
// it: within kSpread radii of a joint that is not at a junction, smoothstep of the offset.
struct Share {
    int before = -1, after = -1;  // the joints that take part of it, or -1
    double toBefore = 0.0, toAfter = 0.0;
};

double smoothStep(double offset, double halfWidth) {
    const double u = std::clamp((offset + halfWidth) / (2.0 * halfWidth), 0.0, 1.0);
    return u * u * (3.0 - 2.0 * u);
}

// For each vertex, how its heat is spread across the joints near it (see kSpread). A joint at
// a junction node does not spread: the parts meeting there share it through the diffusion.
std::vector<Share> spreadAcrossJoints(const geometry::ShapeModel& shape, const SpineTree& tree,
                                      const Skeleton& skeleton,
                                      const std::vector<Binding>& bindings) {
    const geometry::PrunedAxis& axis = shape.prunedAxis;
    const int N = int(axis.nodes.size());
    const int J = int(skeleton.joints.size());
    // The spreading joints, and the nodes before each within its reach (up the spine until a
    // junction or another joint).
    std::vector<double> reach(size_t(J), 0.0);
    std::vector<int> jointAt(size_t(N), -1), ahead(size_t(N), -1);
    for (int j = 1; j < J; ++j) {
        const Joint& joint = skeleton.joints[size_t(j)];
        if (joint.node >= 0 && joint.node < N)
            jointAt[size_t(joint.node)] = j;
    }
    for (int j = 1; j < J; ++j) {
        const Joint& joint = skeleton.joints[size_t(j)];
        const int n = joint.node;
        if (joint.parent < 0 || n < 0 || n >= N || tree.branch[size_t(n)])
            continue;
        reach[size_t(j)] = kSpread * axis.radius[size_t(n)];
        if (reach[size_t(j)] <= 0.0)
            continue;
        for (int x = tree.parent[size_t(n)];
             x >= 0 && !tree.branch[size_t(x)] && jointAt[size_t(x)] < 0 &&
             tree.distance[size_t(n)] - tree.distance[size_t(x)] < reach[size_t(j)];
             x = tree.parent[size_t(x)])
            ahead[size_t(x)] = j;
    }
    std::vector<Share> shares(bindings.size());
    for (size_t v = 0; v < bindings.size(); ++v) {
        const Binding& b = bindings[v];
        const int own = std::clamp(b.joint, 0, J - 1);
        Share& share = shares[v];
        if (const double r = reach[size_t(own)]; r > 0.0) {
            const double past = b.arc - tree.distance[size_t(skeleton.joints[size_t(own)].node)];
            if (past < r) {
                share.before = skeleton.joints[size_t(own)].parent;
                share.toBefore = 1.0 - smoothStep(past, r);
            }
        }
        if (b.node >= 0 && b.node < N) {
            const int next = ahead[size_t(b.node)];
            if (next >= 0 && skeleton.joints[size_t(next)].parent == own) {
                const double before =
                    b.arc - tree.distance[size_t(skeleton.joints[size_t(next)].node)];
                share.after = next;
                share.toAfter = (1.0 - share.toBefore) * smoothStep(before, reach[size_t(next)]);
            }
        }
    }
    return shares;
}

}  // namespace

struct HeatSystem {
    std::uint64_t madeFrom = 0;  // digestOf() its surface, spine and binding
    size_t vertices = 0;
    // Each vertex's unknown, its heat, and the factorisation.
    std::vector<int> fold;
    int unknowns = 0;
    std::vector<double> heat;
    Eigen::SimplicialLDLT<SparseMatrix> solver;
};

namespace {

// (L + M H) w = M H p, L the (positive) cotangent Laplacian, M the lumped areas, H = 1/d² at
// each vertex. The surface is its own mirror image across the sketch plane, and so are the
// heat and the sources, so the solution is too: a back vertex takes its front twin's unknown
// (the system Pᵀ A P of the folded unknowns has the same solution in half the size).
std::shared_ptr<const HeatSystem> makeHeatSystem(const geometry::ShapeModel& shape,
                                                 const SpineTree& tree,
                                                 const std::vector<Binding>& bindings) {
    const geometry::Surface& surface = shape.surface;
    const int V = int(surface.positions.size());
    auto system = std::make_shared<HeatSystem>();
    system->madeFrom = digestOf(shape, tree, bindings);
    system->vertices = surface.positions.size();

    Eigen::AlignedBox3d box;
    for (const Vec3& p : surface.positions)
        box.extend(p);
    const double floor2 = std::max(std::pow(1e-6 * box.diagonal().norm(), 2.0) + 1e-300,
                                   std::pow(kNearestHeated * rimSpacing(surface), 2.0));
    SparseMatrix laplacian;
    std::vector<double> area;
    cotangentLaplacian(surface, laplacian, area);
    const std::vector<double> d2 = spineDistances(shape, tree, bindings);
    system->heat.resize(static_cast<size_t>(V));
    for (int v = 0; v < V; ++v)
        system->heat[size_t(v)] = area[size_t(v)] / std::max(d2[size_t(v)], floor2);

    system->fold = mirrorFold(surface);
    const std::vector<int>& fold = system->fold;
    system->unknowns = 1 + *std::max_element(fold.begin(), fold.end());
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(size_t(laplacian.nonZeros()) + size_t(V));
    std::vector<double> diagonal(system->heat);
    for (int k = 0; k < laplacian.outerSize(); ++k)
        for (SparseMatrix::InnerIterator it(laplacian, k); it; ++it) {
            entries.emplace_back(fold[size_t(it.row())], fold[size_t(it.col())], -it.value());
            diagonal[size_t(it.row())] += it.value();
        }
    for (int v = 0; v < V; ++v)
        entries.emplace_back(fold[size_t(v)], fold[size_t(v)], diagonal[size_t(v)]);
    SparseMatrix matrix(system->unknowns, system->unknowns);
    matrix.setFromTriplets(entries.begin(), entries.end());
    system->solver.compute(matrix);
    if (system->solver.info() != Eigen::Success)
        return nullptr;
    return system;
}

}  // namespace

SkinWeights computeHeatWeights(const geometry::ShapeModel& shape, const SpineTree& tree,
                               const Skeleton& skeleton, const std::vector<Binding>& bindings,
                               std::shared_ptr<const HeatSystem>& system) {
    const geometry::Surface& surface = shape.surface;
    const int V = int(surface.positions.size());
    const int J = int(skeleton.joints.size());
    if (V == 0 || J == 0 || bindings.size() != size_t(V))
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
    // One column of unknowns per joint: past the budget (thousands of joints on a mesh of a
    // hundred thousand vertices) the solve would take minutes and gigabytes, and the caller
    // keeps the falloff instead.
    const size_t front = size_t(std::count_if(surface.positions.begin(), surface.positions.end(),
                                              [](const Vec3& p) { return p.z() >= 0.0; }));
    if (double(jointOfColumn.size()) * double(front) > kHeatBudget)
        return {};
    if (!system || system->vertices != surface.positions.size() ||
        system->madeFrom != digestOf(shape, tree, bindings))
        system = makeHeatSystem(shape, tree, bindings);
    if (!system)
        return {};
    const std::vector<int>& fold = system->fold;
    const std::vector<double>& heat = system->heat;
    const int R = system->unknowns;

    // Each vertex heats its own bone, and near a joint inside a limb the one across it too.
    Eigen::MatrixXd sources = Eigen::MatrixXd::Zero(R, Eigen::Index(jointOfColumn.size()));
    const std::vector<Share> shares = spreadAcrossJoints(shape, tree, skeleton, bindings);
    for (int v = 0; v < V; ++v) {
        const Share& share = shares[size_t(v)];
        const int row = fold[size_t(v)];
        const double h = heat[size_t(v)];
        double own = 1.0;
        if (share.before >= 0 && column[size_t(share.before)] >= 0) {
            sources(row, column[size_t(share.before)]) += share.toBefore * h;
            own -= share.toBefore;
        }
        if (share.after >= 0 && column[size_t(share.after)] >= 0) {
            sources(row, column[size_t(share.after)]) += share.toAfter * h;
            own -= share.toAfter;
        }
        sources(row, column[size_t(std::clamp(bindings[size_t(v)].joint, 0, J - 1))]) += own * h;
    }
    const Eigen::MatrixXd solution = system->solver.solve(sources);
    if (system->solver.info() != Eigen::Success || !solution.allFinite())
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
            const float w = quantizeWeight(influence[k].first / sum);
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
