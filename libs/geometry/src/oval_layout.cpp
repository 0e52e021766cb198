#include "oval_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <queue>
#include <tuple>
#include <unordered_map>

namespace inkrig::geometry {

namespace {

// Triangles whose height is less than this share of their longest side are needles or flat
// ones, worth flipping an edge of.
constexpr double kSliver = 0.1;

// Edges across which the surface turns by more than this are not flipped (a flip there
// would cut a corner off the shape).
constexpr double kFlatDihedral = 15.0 * std::numbers::pi / 180.0;

// The triangles around each vertex, in compressed rows: those around v are
// around[start[v]] … around[start[v + 1] − 1], in triangle order. With `only`, the rows of the
// other vertices are left empty.
struct TrianglesAround {
    std::vector<int> start, around;
};
TrianglesAround trianglesAround(const std::vector<Tri>& tris, size_t V,
                                const std::vector<char>& only = {}) {
    auto wanted = [&](int v) { return only.empty() || only[size_t(v)]; };
    TrianglesAround rows;
    rows.start.assign(V + 1, 0);
    for (const Tri& t : tris)
        for (const int v : t)
            if (wanted(v))
                ++rows.start[size_t(v) + 1];
    for (size_t v = 0; v < V; ++v)
        rows.start[v + 1] += rows.start[v];
    rows.around.resize(static_cast<size_t>(rows.start[V]));
    std::vector<int> fill(rows.start.begin(), rows.start.end() - 1);
    for (size_t f = 0; f < tris.size(); ++f)
        for (const int v : tris[f])
            if (wanted(v))
                rows.around[size_t(fill[size_t(v)]++)] = static_cast<int>(f);
    return rows;
}

// Edge 3f + k runs from corner k of triangle f to corner k + 1; twin[e] is the same edge in
// the other triangle on it, or −1 on the contour.
std::vector<int> twinEdges(const std::vector<Tri>& tris, size_t V) {
    std::vector<int> twin(3 * tris.size(), -1);
    // The triangles around each vertex, then each edge's twin among those around its end.
    const auto [start, around] = trianglesAround(tris, V);
    for (size_t f = 0; f < tris.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const int a = tris[f][k], b = tris[f][(k + 1) % 3];
            if (twin[3 * f + k] >= 0)
                continue;
            // Around the end with fewer triangles: an axis node can have hundreds.
            const int v =
                start[size_t(a) + 1] - start[size_t(a)] < start[size_t(b) + 1] - start[size_t(b)]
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
    return twin;
}

}  // namespace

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
        return 0.5 *
               std::abs(orient(layout.points[t[0]], layout.points[t[1]], layout.points[t[2]]));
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
    std::vector<int> twin = twinEdges(tris, layout.points.size());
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

void flipToDelaunay(const std::vector<Vec2>& points, const std::vector<double>& heights,
                    const std::vector<VertexOrigin>& origins, std::vector<Tri>& tris) {
    auto at = [&](int v) { return Vec3(points[v].x(), points[v].y(), heights[v]); };
    auto corner = [&](int e, int step) { return tris[e / 3][(e % 3 + step) % 3]; };
    // The angles at c (of c→u, c→w) and at d (of d→w, d→u) sum to more than π when
    // sin(α + β) = sin α cos β + cos α sin β < 0 (both sines are ≥ 0).
    auto notDelaunay = [&](int u, int w, int c, int d) {
        const Vec3 cu = at(u) - at(c), cw = at(w) - at(c);
        const Vec3 dw = at(w) - at(d), du = at(u) - at(d);
        return cu.cross(cw).norm() * dw.dot(du) + cu.dot(cw) * dw.cross(du).norm() < 0.0;
    };
    const double flat = std::cos(kFlatDihedral);
    // Twice the area over the longest side squared: √3/2 for an equilateral triangle.
    auto quality = [&](int a, int b, int c) {
        const Vec3 ab = at(b) - at(a), bc = at(c) - at(b), ca = at(a) - at(c);
        const double longest = std::max({ab.squaredNorm(), bc.squaredNorm(), ca.squaredNorm()});
        return longest > 0.0 ? ab.cross(ca).norm() / longest : 0.0;
    };
    // Most layouts are flipped around a few hundred needles; the rest is left as it is.
    std::vector<double> shape(tris.size());
    bool any = false;
    for (size_t f = 0; f < tris.size(); ++f) {
        shape[f] = quality(tris[f][0], tris[f][1], tris[f][2]);
        any = any || shape[f] < kSliver;
    }
    if (!any)
        return;
    std::vector<int> twin = twinEdges(tris, points.size());
    auto shouldFlip = [&](int e) {
        const int o = twin[e];
        if (o < 0)
            return false;
        const int u = corner(e, 0), w = corner(e, 1), c = corner(e, 2), d = corner(o, 2);
        if (origins[u].source == VertexSource::ContourSample &&
            origins[w].source == VertexSource::ContourSample)
            return false;
        // Only a needle or a flat triangle is worth it, and only if the pair gets better:
        // elsewhere (the regular strips along a limb) the choice of diagonal is the shading's.
        const double before = std::min(shape[size_t(e / 3)], shape[size_t(o / 3)]);
        if (before >= kSliver || !notDelaunay(u, w, c, d) ||
            std::min(quality(u, d, c), quality(d, w, c)) <= before)
            return false;
        // The quad stays convex in the plane, and the surface is nearly flat across the edge.
        if (orient(points[u], points[d], points[c]) <= 0.0 ||
            orient(points[d], points[w], points[c]) <= 0.0)
            return false;
        const Vec3 nf = (at(w) - at(u)).cross(at(c) - at(u)).normalized();
        const Vec3 ng = (at(u) - at(w)).cross(at(d) - at(w)).normalized();
        return nf.dot(ng) >= flat;
    };
    std::vector<int> pending;
    std::vector<char> queued(twin.size(), 0);
    auto push = [&](int e) {
        if (e >= 0 && twin[e] >= 0 && !queued[e] && !queued[twin[e]]) {
            queued[e] = 1;
            pending.push_back(e);
        }
    };
    for (int e = 0; e < static_cast<int>(twin.size()); ++e)
        if (shape[size_t(e / 3)] < kSliver)
            push(e);
    // Each flip makes the smallest angle of the pair larger; the bound only guards against a
    // cycle on a surface that is not flat.
    size_t flips = 0;
    const size_t most = 4 * tris.size();
    while (!pending.empty() && flips < most) {
        const int e = pending.back();
        pending.pop_back();
        queued[e] = 0;
        if (!shouldFlip(e))
            continue;
        const int o = twin[e];
        const int f = e / 3, g = o / 3;
        const int u = corner(e, 0), w = corner(e, 1), c = corner(e, 2), d = corner(o, 2);
        const int wc = twin[3 * f + (e % 3 + 1) % 3], cu = twin[3 * f + (e % 3 + 2) % 3];
        const int ud = twin[3 * g + (o % 3 + 1) % 3], dw = twin[3 * g + (o % 3 + 2) % 3];
        tris[f] = {u, d, c};
        tris[g] = {d, w, c};
        shape[size_t(f)] = quality(u, d, c);
        shape[size_t(g)] = quality(d, w, c);
        auto link = [&](int x, int y) {
            twin[x] = y;
            if (y >= 0)
                twin[y] = x;
        };
        link(3 * f, ud);
        link(3 * f + 1, 3 * g + 2);
        link(3 * f + 2, cu);
        link(3 * g, dw);
        link(3 * g + 1, wc);
        queued[3 * f + 1] = queued[3 * g + 2] = 0;
        ++flips;
        for (const int x : {3 * f, 3 * f + 2, 3 * g, 3 * g + 1})
            push(x);
    }
}

void collapseShortEdges(OvalLayout& layout, std::vector<double>& values, double shortest) {
    if (!(shortest > 0.0))
        return;
    std::vector<Tri>& tris = layout.triangles;
    std::vector<Vec2>& points = layout.points;
    const size_t V = points.size();
    auto movable = [&](int v) {
        const VertexSource source = layout.origins[size_t(v)].source;
        return source == VertexSource::CrossSection || source == VertexSource::Refinement;
    };
    struct Candidate {
        double length2;  // squared
        int a, b;
    };
    const double shortest2 = shortest * shortest;
    std::vector<Candidate> candidates;
    for (const Tri& t : tris)
        for (int k = 0; k < 3; ++k) {
            const int a = t[k], b = t[(k + 1) % 3];
            if (a < b && movable(a) && movable(b))
                if (const double length2 = (points[size_t(a)] - points[size_t(b)]).squaredNorm();
                    length2 < shortest2)
                    candidates.push_back({length2, a, b});
        }
    if (candidates.empty())
        return;
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
        return std::tie(x.length2, x.a, x.b) < std::tie(y.length2, y.a, y.b);
    });
    // The triangles around each end of a candidate (only those are ever looked at), in
    // compressed rows; a point that absorbed others also owns their rows (`next` chains
    // the points merged into each survivor).
    std::vector<char> end(V, 0);
    for (const Candidate& candidate : candidates)
        end[size_t(candidate.a)] = end[size_t(candidate.b)] = 1;
    const auto [start, around] = trianglesAround(tris, V, end);
    std::vector<int> next(V, -1);
    std::vector<char> deadTriangle(tris.size(), 0), deadVertex(V, 0);
    // Calls `visit(f)` for every live triangle around v.
    auto forAround = [&](int v, auto&& visit) {
        for (int member = v; member >= 0; member = next[size_t(member)])
            for (int i = start[size_t(member)]; i < start[size_t(member) + 1]; ++i)
                if (const int f = around[size_t(i)]; !deadTriangle[size_t(f)])
                    visit(f);
    };
    const double tiny = 1e-6 * shortest * shortest;
    // Stamps of the points around the current candidate's first end.
    std::vector<int> seen(V, -1);
    int stamp = 0;
    for (const Candidate& candidate : candidates) {
        const int a = candidate.a, b = candidate.b;
        if (deadVertex[size_t(a)] || deadVertex[size_t(b)])
            continue;
        const Vec2 m = 0.5 * (points[size_t(a)] + points[size_t(b)]);
        if ((points[size_t(a)] - points[size_t(b)]).squaredNorm() >= shortest2)
            continue;
        // The two triangles on the edge, and the link condition: a and b have no neighbour in
        // common but those two triangles' third corners (else the surface would pinch).
        int shared[2] = {-1, -1}, count = 0;
        ++stamp;
        forAround(a, [&](int f) {
            const Tri& t = tris[size_t(f)];
            if (t[0] == b || t[1] == b || t[2] == b) {
                if (count < 2)
                    shared[count] = f;
                ++count;
            }
            for (const int v : t)
                seen[size_t(v)] = stamp;
        });
        if (count != 2)
            continue;
        // Each of the two third corners is seen twice around b (in two of its triangles).
        int common = 0;
        forAround(b, [&](int f) {
            for (const int v : tris[size_t(f)])
                if (v != a && v != b && seen[size_t(v)] == stamp)
                    ++common;
        });
        if (common != 4)
            continue;
        // No triangle around either end turns over or vanishes with the end at m.
        bool fits = true;
        for (const int side : {a, b})
            forAround(side, [&](int f) {
                if (f == shared[0] || f == shared[1])
                    return;
                const Tri& t = tris[size_t(f)];
                auto moved = [&](int v) { return v == a || v == b ? m : points[size_t(v)]; };
                if (orient(moved(t[0]), moved(t[1]), moved(t[2])) <= tiny)
                    fits = false;
            });
        if (!fits)
            continue;
        points[size_t(a)] = m;
        values[size_t(a)] = 0.5 * (values[size_t(a)] + values[size_t(b)]);
        // Off both rays now, still bound by its node.
        layout.origins[size_t(a)].source = VertexSource::Refinement;
        deadTriangle[size_t(shared[0])] = deadTriangle[size_t(shared[1])] = 1;
        forAround(b, [&](int f) {
            for (int& v : tris[size_t(f)])
                if (v == b)
                    v = a;
        });
        // b's rows (and those it absorbed) join a's.
        int last = a;
        while (next[size_t(last)] >= 0)
            last = next[size_t(last)];
        next[size_t(last)] = b;
        deadVertex[size_t(b)] = 1;
    }
    // The points that are left keep their order (the contour samples first, as the callers
    // rely on); the rays' samples are no longer theirs.
    std::vector<int> index(V, -1);
    int kept = 0;
    for (size_t v = 0; v < V; ++v)
        if (!deadVertex[v]) {
            index[v] = kept;
            points[size_t(kept)] = points[v];
            values[size_t(kept)] = values[v];
            layout.origins[size_t(kept)] = layout.origins[v];
            ++kept;
        }
    points.resize(size_t(kept));
    values.resize(size_t(kept));
    layout.origins.resize(size_t(kept));
    size_t live = 0;
    for (size_t f = 0; f < tris.size(); ++f)
        if (!deadTriangle[f]) {
            Tri t = tris[f];
            for (int& v : t)
                v = index[size_t(v)];
            tris[live++] = t;
        }
    tris.resize(live);
    layout.rays.clear();
}

}  // namespace inkrig::geometry
