#include "inkrig/geometry/surface.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace inkrig::geometry {
namespace {

long long edgeKey(int a, int b) {
    return (static_cast<long long>(a) << 32) | static_cast<unsigned>(b);
}

int findRoot(std::vector<int>& parent, int v) {
    while (parent[v] != v)
        v = parent[v] = parent[parent[v]];
    return v;
}

}  // namespace

SurfaceCheck checkSurface(const Surface& s) {
    SurfaceCheck check;
    const int V = static_cast<int>(s.positions.size());
    auto problem = [&](std::string what) {
        if (check.problem.empty())
            check.problem = std::move(what);
    };
    if (s.normals.size() != s.positions.size() || s.origins.size() != s.positions.size())
        problem("normals or origins do not have one entry per vertex");
    if (s.triangles.empty())
        problem("the surface has no triangles");

    Eigen::AlignedBox3d box;
    for (const Vec3& p : s.positions)
        box.extend(p);
    const double minArea = 1e-12 * (box.isEmpty() ? 0.0 : box.diagonal().squaredNorm());

    std::unordered_map<long long, int> directed;
    directed.reserve(s.triangles.size() * 3);
    std::vector<std::array<int, 3>> sorted;
    sorted.reserve(s.triangles.size());
    bool indicesValid = true;
    for (const Tri& t : s.triangles) {
        if (std::any_of(t.begin(), t.end(), [&](int v) { return v < 0 || v >= V; })) {
            indicesValid = false;
            continue;
        }
        const Vec3& a = s.positions[t[0]];
        const Vec3& b = s.positions[t[1]];
        const Vec3& c = s.positions[t[2]];
        const Vec3 n = (b - a).cross(c - a);
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || 0.5 * n.norm() <= minArea)
            ++check.degenerateTriangles;
        check.volume += a.dot(b.cross(c)) / 6.0;
        for (int k = 0; k < 3; ++k)
            ++directed[edgeKey(t[k], t[(k + 1) % 3])];
        std::array<int, 3> key = t;
        std::sort(key.begin(), key.end());
        sorted.push_back(key);
    }
    if (!indicesValid)
        problem("a triangle refers to a vertex that does not exist");
    std::sort(sorted.begin(), sorted.end());
    for (size_t i = 1; i < sorted.size(); ++i)
        check.duplicateTriangles += sorted[i] == sorted[i - 1];

    bool closed = true, consistent = true;
    for (const auto& [key, count] : directed) {
        const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffff);
        if (count > 1)
            consistent = false;
        if (directed.find(edgeKey(b, a)) == directed.end())
            closed = false;
    }
    check.closed = closed && indicesValid;

    // Around each vertex the opposite edges of its triangles must chain into one cycle.
    bool vertexManifold = true;
    std::vector<std::vector<std::pair<int, int>>> link(V);
    for (const Tri& t : s.triangles) {
        if (!indicesValid)
            break;
        for (int k = 0; k < 3; ++k)
            link[t[k]].push_back({t[(k + 1) % 3], t[(k + 2) % 3]});
    }
    for (int v = 0; v < V && vertexManifold && consistent && closed; ++v) {
        const auto& edges = link[v];
        if (edges.empty())
            continue;
        std::unordered_map<int, int> next;
        for (const auto& [a, b] : edges)
            next[a] = b;
        int steps = 0;
        int at = edges.front().first;
        do {
            const auto it = next.find(at);
            if (it == next.end())
                break;
            at = it->second;
            ++steps;
        } while (at != edges.front().first && steps <= static_cast<int>(edges.size()));
        if (steps != static_cast<int>(edges.size()) || at != edges.front().first)
            vertexManifold = false;
    }
    check.manifold = closed && consistent && vertexManifold;
    check.oriented = check.manifold && check.volume > 0.0;

    std::vector<int> parent(V);
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<bool> used(V, false);
    for (const Tri& t : s.triangles) {
        if (!indicesValid)
            break;
        for (int k = 0; k < 3; ++k) {
            used[t[k]] = true;
            parent[findRoot(parent, t[k])] = findRoot(parent, t[(k + 1) % 3]);
        }
    }
    for (int v = 0; v < V; ++v)
        check.components += used[v] && findRoot(parent, v) == v;
    const bool unused = std::find(used.begin(), used.end(), false) != used.end();

    for (const Vec3& n : s.normals)
        if (!(std::abs(n.norm() - 1.0) < 1e-6)) {
            problem("a normal does not have unit length");
            break;
        }
    if (!check.closed)
        problem("the surface is not closed: an edge has only one triangle");
    if (!consistent)
        problem(
            "two neighbouring triangles disagree on orientation (or an edge has more than two)");
    if (!vertexManifold)
        problem("the triangles around a vertex do not form one fan");
    if (check.manifold && !(check.volume > 0.0))
        problem("the surface is oriented inward");
    if (check.degenerateTriangles > 0)
        problem(std::to_string(check.degenerateTriangles) + " degenerate triangles");
    if (check.duplicateTriangles > 0)
        problem(std::to_string(check.duplicateTriangles) + " repeated triangles");
    if (unused)
        problem("a vertex belongs to no triangle");
    return check;
}

}  // namespace inkrig::geometry
