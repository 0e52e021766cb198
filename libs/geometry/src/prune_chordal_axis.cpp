#include "inkrig/geometry/prune_chordal_axis.h"

#include <algorithm>
#include <limits>

#include "inkrig/geometry/nearest_sample_tree.h"

namespace inkrig::geometry {
namespace {

constexpr double kCircleTolerance = 1e-9;

int internalEdgeOfTerminal(const Triangulation& tri, int t) {
    for (int k = 0; k < 3; ++k)
        if (tri.neighbors[t][k] >= 0)
            return k;
    return -1;
}

// The edge of triangle `t` across which `from` lies.
int edgeToward(const Triangulation& tri, int t, int from) {
    for (int k = 0; k < 3; ++k)
        if (tri.neighbors[t][k] == from)
            return k;
    return -1;
}

struct Frontier {
    int triangle;  // the region's last triangle
    int edge;      // its edge leading further inward
};

class Pruner {
public:
    Pruner(const Triangulation& tri, const ChordalAxis& axis) : m_tri(tri), m_axis(axis) {
        const size_t count = tri.triangles.size();
        m_branchOf.assign(count, -1);
        m_consumed.assign(count, {false, false, false});
        m_mergedInto.assign(count, 0);
        // A fan must not fold over: its triangles need a clearly positive area.
        Eigen::AlignedBox2d box;
        for (const Vec2& p : tri.points)
            box.extend(p);
        m_minArea2 = 1e-12 * box.diagonal().squaredNorm();
    }

    void growBranch(int terminal, bool prune) {
        std::vector<Frontier> path{{terminal, internalEdgeOfTerminal(m_tri, terminal)}};
        int junction = -1;
        CircleBound bound;
        while (prune) {
            const Frontier f = path.back();
            if (!regionInsideCircle(path, f, bound))
                break;
            const int next = m_tri.neighbors[f.triangle][f.edge];
            if (m_branchOf[next] >= 0 || m_tri.classes[next] == TriangleClass::Terminal)
                break;
            if (m_tri.classes[next] == TriangleClass::Junction) {
                if (m_mergedInto[next] < 2 &&
                    fanValid(path, m_axis.nodes[m_axis.centroidNode[next]].position))
                    junction = next;
                break;
            }
            const int back = edgeToward(m_tri, next, f.triangle);
            int onward = -1;
            for (int k = 0; k < 3; ++k)
                if (k != back && m_tri.neighbors[next][k] >= 0)
                    onward = k;
            path.push_back({next, onward});
        }
        if (junction < 0) {
            // Shorten until the fan from the frontier edge's midpoint is valid; a lone terminal
            // triangle always is.
            while (path.size() > 1 && !fanValid(path, midpoint(path.back())))
                path.pop_back();
        }
        Branch branch;
        branch.junction = junction;
        branch.frontier = path.back();
        const int id = static_cast<int>(m_branches.size());
        for (const Frontier& f : path) {
            branch.triangles.push_back(f.triangle);
            m_branchOf[f.triangle] = id;
        }
        if (junction >= 0) {
            ++m_mergedInto[junction];
            m_consumed[junction][edgeToward(m_tri, junction, path.back().triangle)] = true;
        }
        m_branches.push_back(std::move(branch));
    }

    PrunedAxis finish() const;

private:
    struct Branch {
        std::vector<int> triangles;
        Frontier frontier;
        int junction = -1;
    };

    Vec2 corner(int t, int k) const { return m_tri.points[m_tri.triangles[t][k % 3]]; }
    Vec2 midpoint(const Frontier& f) const {
        return 0.5 * (corner(f.triangle, f.edge + 1) + corner(f.triangle, f.edge + 2));
    }

    // The farthest region vertex from the centre of the last exact test: with the triangle
    // inequality it bounds the region's distance from a nearby new centre, so the region is
    // only walked again when the bound does not settle the test. Without this the test is
    // quadratic in the region's size, and regions grow with the sample density.
    struct CircleBound {
        Vec2 center = Vec2::Zero();
        double farthest = -1.0;  // < 0: no exact test yet
        size_t triangles = 0;    // path entries the test covered
    };

    bool regionInsideCircle(const std::vector<Frontier>& path, const Frontier& f,
                            CircleBound& bound) const {
        const Vec2 center = midpoint(f);
        const double radius =
            0.5 * (corner(f.triangle, f.edge + 1) - corner(f.triangle, f.edge + 2)).norm();
        const double limit = radius * (1.0 + kCircleTolerance);
        if (bound.farthest >= 0.0) {
            double farthest = bound.farthest + (center - bound.center).norm();
            for (size_t i = bound.triangles; i < path.size(); ++i)
                for (int k = 0; k < 3; ++k)
                    farthest = std::max(farthest, (corner(path[i].triangle, k) - center).norm());
            if (farthest <= limit)
                return true;
        }
        double farthest = 0.0;
        for (const Frontier& step : path)
            for (int k = 0; k < 3; ++k)
                farthest = std::max(farthest, (corner(step.triangle, k) - center).norm());
        bound = {center, farthest, path.size()};
        return farthest <= limit;
    }

    bool fanValid(const std::vector<Frontier>& path, const Vec2& center) const {
        for (const Frontier& step : path) {
            for (int k = 0; k < 3; ++k) {
                if (m_tri.neighbors[step.triangle][k] >= 0)
                    continue;
                if (orient(center, corner(step.triangle, k + 1), corner(step.triangle, k + 2)) <=
                    m_minArea2)
                    return false;
            }
        }
        return true;
    }

    const Triangulation& m_tri;
    const ChordalAxis& m_axis;
    std::vector<int> m_branchOf;
    std::vector<std::array<bool, 3>> m_consumed;
    std::vector<int> m_mergedInto;
    std::vector<Branch> m_branches;
    double m_minArea2 = 0.0;
};

PrunedAxis Pruner::finish() const {
    const Triangulation& tri = m_tri;
    const int P = static_cast<int>(tri.points.size());
    const int T = static_cast<int>(tri.triangles.size());
    PrunedAxis result;

    // Which chordal-axis nodes survive: centroids always, midpoints unless their edge lies
    // inside a pruned region or was merged into a junction's fan.
    std::vector<bool> alive(m_axis.nodes.size(), true);
    for (int t = 0; t < T; ++t) {
        for (int k = 0; k < 3; ++k) {
            const int n = tri.neighbors[t][k];
            if (n < 0)
                continue;
            const bool sameRegion = m_branchOf[t] >= 0 && m_branchOf[t] == m_branchOf[n];
            if (sameRegion || m_consumed[t][k])
                alive[m_axis.edgeNode[t][k]] = false;
        }
    }
    std::vector<int> remap(m_axis.nodes.size(), -1);
    for (size_t i = 0; i < m_axis.nodes.size(); ++i) {
        if (!alive[i])
            continue;
        remap[i] = static_cast<int>(result.nodes.size());
        result.nodes.push_back(m_axis.nodes[i]);
        result.chordalNode.push_back(static_cast<int>(i));
        result.mergedBranches.push_back(0);
    }
    auto vertexOfEdge = [&](int t, int k) { return P + remap[m_axis.edgeNode[t][k]]; };
    auto addTriangle = [&](int a, int b, int c, int source) {
        result.spineTriangles.push_back({a, b, c});
        result.spineTriangleSource.push_back(source);
    };
    auto fanContourEdges = [&](const Branch& branch, int center) {
        for (int t : branch.triangles)
            for (int k = 0; k < 3; ++k)
                if (tri.neighbors[t][k] < 0)
                    addTriangle(center, tri.triangles[t][(k + 1) % 3],
                                tri.triangles[t][(k + 2) % 3], t);
    };

    for (const Branch& branch : m_branches) {
        PrunedBranch out;
        out.triangles = branch.triangles;
        out.junction = branch.junction;
        if (branch.junction >= 0) {
            out.node = remap[m_axis.centroidNode[branch.junction]];
            ++result.mergedBranches[out.node];
        } else {
            out.node = remap[m_axis.edgeNode[branch.frontier.triangle][branch.frontier.edge]];
        }
        fanContourEdges(branch, P + out.node);
        result.branches.push_back(std::move(out));
    }

    for (int t = 0; t < T; ++t) {
        const Tri& c = tri.triangles[t];
        if (tri.classes[t] == TriangleClass::Junction) {
            const int g = P + remap[m_axis.centroidNode[t]];
            for (int k = 0; k < 3; ++k) {
                if (m_consumed[t][k])
                    continue;
                const int mid = vertexOfEdge(t, k);
                result.edges.push_back({g - P, mid - P});
                addTriangle(g, c[(k + 1) % 3], mid, t);
                addTriangle(g, mid, c[(k + 2) % 3], t);
            }
        } else if (tri.classes[t] == TriangleClass::Sleeve && m_branchOf[t] < 0) {
            int k = 0;  // the contour edge, opposite the apex
            while (tri.neighbors[t][k] >= 0)
                ++k;
            const int apex = c[k], p = c[(k + 1) % 3], q = c[(k + 2) % 3];
            const int m1 = vertexOfEdge(t, (k + 2) % 3);  // on apex–p
            const int m2 = vertexOfEdge(t, (k + 1) % 3);  // on q–apex
            result.edges.push_back({m1 - P, m2 - P});
            addTriangle(m1, m2, apex, t);
            // The quad p, q, m2, m1 is split along its shorter diagonal.
            const auto at = [&](int v) {
                return v < P ? tri.points[v] : result.nodes[v - P].position;
            };
            if ((at(p) - at(m2)).squaredNorm() <= (at(q) - at(m1)).squaredNorm()) {
                addTriangle(p, q, m2, t);
                addTriangle(p, m2, m1, t);
            } else {
                addTriangle(p, q, m1, t);
                addTriangle(q, m2, m1, t);
            }
        }
    }

    // A node's radius is its distance to the nearest contour sample (the paper's elevation).
    const NearestSampleTree samples(tri.points);
    result.radius.reserve(result.nodes.size());
    for (const AxisNode& node : result.nodes) {
        double nearCorner = std::numeric_limits<double>::infinity();  // the node's own triangle
        for (int v : tri.triangles[node.triangle])
            nearCorner = std::min(nearCorner, (tri.points[v] - node.position).norm());
        result.radius.push_back(samples.distance(node.position, nearCorner));
    }
    return result;
}

}  // namespace

std::vector<int> PrunedAxis::degrees() const {
    std::vector<int> degree(nodes.size(), 0);
    for (const auto& e : edges) {
        ++degree[e[0]];
        ++degree[e[1]];
    }
    return degree;
}

PrunedAxis pruneChordalAxis(const Triangulation& triangulation, const ChordalAxis& axis,
                            bool prune) {
    Pruner pruner(triangulation, axis);
    for (int t = 0; t < static_cast<int>(triangulation.triangles.size()); ++t)
        if (triangulation.classes[t] == TriangleClass::Terminal)
            pruner.growBranch(t, prune);
    return pruner.finish();
}

}  // namespace inkrig::geometry
