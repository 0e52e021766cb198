#include "oval_layout.h"

#include <cmath>
#include <numbers>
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

}  // namespace inkrig::geometry
