#include "oval_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <queue>
#include <tuple>
#include <unordered_map>

namespace inkrig::geometry {

OvalLayout buildOvalLayout(const Triangulation& tri, const PrunedAxis& axis, int rings) {
    const int P = static_cast<int>(tri.points.size());
    const int N = static_cast<int>(axis.nodes.size());
    OvalLayout layout;
    layout.rings = rings;
    layout.points.reserve(P + N + axis.spineTriangles.size() * (rings - 1));
    for (int v = 0; v < P; ++v) {
        layout.points.push_back(tri.points[v]);
        layout.origins.push_back({VertexSource::ContourSample, v, -1});
    }
    for (int n = 0; n < N; ++n) {
        layout.points.push_back(axis.nodes[n].position);
        layout.origins.push_back({VertexSource::AxisNode, -1, n});
    }
    layout.rayParameter.resize(rings + 1);
    for (int k = 0; k <= rings; ++k)
        layout.rayParameter[k] = std::sin(0.5 * std::numbers::pi * k / rings);
    layout.rayParameter[rings] = 1.0;

    // Each ray is made once and shared by the two triangles on either side of it.
    std::unordered_map<long long, int> rayIndex;
    rayIndex.reserve(axis.spineTriangles.size() * 2);
    std::vector<int> ids(rings + 1);
    auto ray = [&](int s, int c) -> const std::vector<int>& {
        const long long key = static_cast<long long>(s) * P + c;
        auto [it, inserted] = rayIndex.try_emplace(key, static_cast<int>(layout.rays.size()));
        if (inserted) {
            const int first = static_cast<int>(layout.points.size());
            layout.rays.push_back({s, c, first});
            const Vec2 top = layout.points[s];
            const Vec2 foot = tri.points[c];
            for (int k = 1; k < rings; ++k) {
                layout.points.push_back(top + layout.rayParameter[k] * (foot - top));
                layout.origins.push_back({VertexSource::CrossSection, c, s - P});
            }
        }
        const OvalLayout::Ray& r = layout.rays[it->second];
        ids[0] = s;
        for (int k = 1; k < rings; ++k)
            ids[k] = r.first + k - 1;
        ids[rings] = c;
        return ids;
    };

    layout.triangles.reserve(axis.spineTriangles.size() * 2 * rings);
    for (const Tri& t : axis.spineTriangles) {
        const int nodeCorners = (t[0] >= P) + (t[1] >= P) + (t[2] >= P);
        if (nodeCorners == 1) {
            // (s, c1, c2), counter-clockwise: a fan of rows from the node down to the rim.
            int r = 0;
            while (t[r] < P)
                ++r;
            const int s = t[r];
            const std::vector<int> a = ray(s, t[(r + 1) % 3]);
            const std::vector<int>& b = ray(s, t[(r + 2) % 3]);
            layout.triangles.push_back({s, a[1], b[1]});
            for (int k = 1; k < rings; ++k) {
                layout.triangles.push_back({a[k], a[k + 1], b[k + 1]});
                layout.triangles.push_back({a[k], b[k + 1], b[k]});
            }
        } else {
            // (s1, s2, c): a strip between two rays that meet at the contour sample.
            int r = 0;
            while (t[r] >= P)
                ++r;
            const int c = t[r];
            const std::vector<int> a = ray(t[(r + 1) % 3], c);
            const std::vector<int>& b = ray(t[(r + 2) % 3], c);
            for (int k = 0; k + 1 < rings; ++k) {
                layout.triangles.push_back({a[k], b[k], b[k + 1]});
                layout.triangles.push_back({a[k], b[k + 1], a[k + 1]});
            }
            layout.triangles.push_back({a[rings - 1], b[rings - 1], c});
        }
    }
    return layout;
}

void splitLongEdges(OvalLayout& layout, std::vector<double>& values, double longest,
                    double largest) {
    if (!(longest > 0.0))
        return;
    std::vector<Tri>& tris = layout.triangles;
    auto onContour = [&](int v) { return layout.origins[v].source == VertexSource::ContourSample; };
    auto areaOf = [&](int f) {
        const Tri& t = tris[f];
        const Vec2 u = layout.points[t[1]] - layout.points[t[0]];
        const Vec2 w = layout.points[t[2]] - layout.points[t[0]];
        return 0.5 * std::abs(u.x() * w.y() - u.y() * w.x());
    };
    // An edge's length, 0 between two contour samples (never split).
    auto innerLength = [&](int a, int b) {
        return onContour(a) && onContour(b) ? 0.0 : (layout.points[a] - layout.points[b]).norm();
    };
    // Most shapes at a coarse spacing have nothing to split.
    auto splittable = [&](int f) {
        if (!(areaOf(f) > largest))
            return false;
        for (int k = 0; k < 3; ++k)
            if (innerLength(tris[f][k], tris[f][(k + 1) % 3]) > longest)
                return true;
        return false;
    };
    bool any = false;
    for (int f = 0; f < static_cast<int>(tris.size()) && !any; ++f)
        any = splittable(f);
    if (!any)
        return;
    // Edge 3f + k runs from corner k of triangle f to corner k + 1; twin[e] is the same edge
    // in the other triangle on it, or −1 on the contour.
    std::vector<int> twin(3 * tris.size(), -1);
    {
        // The triangles around each vertex, then each edge's twin among those around its end.
        const size_t V = layout.points.size();
        std::vector<int> start(V + 1, 0), around(3 * tris.size());
        for (const Tri& t : tris)
            for (const int v : t)
                ++start[size_t(v) + 1];
        for (size_t v = 0; v < V; ++v)
            start[v + 1] += start[v];
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (size_t f = 0; f < tris.size(); ++f)
            for (const int v : tris[f])
                around[size_t(fill[size_t(v)]++)] = static_cast<int>(f);
        for (size_t f = 0; f < tris.size(); ++f)
            for (int k = 0; k < 3; ++k) {
                const int a = tris[f][k], b = tris[f][(k + 1) % 3];
                if (twin[3 * f + k] >= 0)
                    continue;
                // Around the end with fewer triangles: an axis node can have hundreds.
                const int v = start[size_t(a) + 1] - start[size_t(a)] <
                                      start[size_t(b) + 1] - start[size_t(b)]
                                  ? a
                                  : b;
                for (int i = start[size_t(v)]; i < start[size_t(v) + 1]; ++i) {
                    const Tri& t = tris[size_t(around[size_t(i)])];
                    for (int j = 0; j < 3; ++j)
                        if (t[j] == b && t[(j + 1) % 3] == a) {
                            twin[3 * f + k] = 3 * around[size_t(i)] + j;
                            twin[3 * around[size_t(i)] + j] = static_cast<int>(3 * f + k);
                        }
                }
            }
    }
    auto corner = [&](int e, int step) { return tris[e / 3][(e % 3 + step) % 3]; };
    // A triangle's version changes with its corners: a queued edge of an older one is stale.
    std::vector<std::uint32_t> version(tris.size(), 0);
    struct Edge {
        double length;
        int edge;
        std::uint32_t version;
        bool operator<(const Edge& other) const {
            return std::tie(length, edge) < std::tie(other.length, other.edge);
        }
    };
    std::priority_queue<Edge> queue;
    auto consider = [&](int e) {
        const int a = corner(e, 0), b = corner(e, 1);
        // Each edge once, from the side where it runs up.
        if (twin[e] < 0 || a > b)
            return;
        const double length = innerLength(a, b);
        if (length > longest && std::max(areaOf(e / 3), areaOf(twin[e] / 3)) > largest)
            queue.push({length, e, version[e / 3]});
    };
    for (int e = 0; e < static_cast<int>(twin.size()); ++e)
        consider(e);
    // A shape whose inside is vast next to its contour's spacing (a round blob, a stroke
    // pulled out into spikes thousands of samples long, which would need millions) has the
    // longest split, up to half as many new points as there were.
    const size_t most = layout.points.size() + layout.points.size() / 2;
    while (!queue.empty() && layout.points.size() < most) {
        const Edge top = queue.top();
        queue.pop();
        if (top.version != version[top.edge / 3])
            continue;
        const int e = top.edge, o = twin[e];
        const int f = e / 3, g = o / 3;
        const int u = corner(e, 0), w = corner(e, 1), c = corner(e, 2), d = corner(o, 2);
        const int wc = twin[3 * f + (e % 3 + 1) % 3], cu = twin[3 * f + (e % 3 + 2) % 3];
        const int ud = twin[3 * g + (o % 3 + 1) % 3], dw = twin[3 * g + (o % 3 + 2) % 3];

        const int m = static_cast<int>(layout.points.size());
        layout.points.push_back(0.5 * (layout.points[u] + layout.points[w]));
        values.push_back(0.5 * (values[u] + values[w]));
        const VertexOrigin& ou = layout.origins[u];
        const VertexOrigin& ow = layout.origins[w];
        VertexOrigin origin = ou.axisNode >= 0 ? ou : ow;
        origin.source = VertexSource::Refinement;
        if (origin.contourPoint < 0)
            origin.contourPoint = std::max(ou.contourPoint, ow.contourPoint);
        layout.origins.push_back(origin);

        // f = (u, w, c) becomes (u, m, c) and f2 = (m, w, c); g = (w, u, d) becomes (w, m, d)
        // and g2 = (m, u, d).
        const int f2 = static_cast<int>(tris.size()), g2 = f2 + 1;
        tris[f] = {u, m, c};
        tris[g] = {w, m, d};
        tris.push_back({m, w, c});
        tris.push_back({m, u, d});
        twin.resize(3 * tris.size(), -1);
        version.resize(tris.size(), 0);
        ++version[f];
        ++version[g];
        auto link = [&](int x, int y) {
            twin[x] = y;
            if (y >= 0)
                twin[y] = x;
        };
        link(3 * f, 3 * g2);          // u→m, m→u
        link(3 * f + 1, 3 * f2 + 2);  // m→c, c→m
        link(3 * f + 2, cu);
        link(3 * f2, 3 * g);  // m→w, w→m
        link(3 * f2 + 1, wc);
        link(3 * g + 1, 3 * g2 + 2);  // m→d, d→m
        link(3 * g + 2, dw);
        link(3 * g2 + 1, ud);
        for (const int t : {f, g, f2, g2})
            for (int k = 0; k < 3; ++k) {
                consider(3 * t + k);
                if (twin[3 * t + k] >= 0)
                    consider(twin[3 * t + k]);
            }
    }
}

}  // namespace inkrig::geometry
