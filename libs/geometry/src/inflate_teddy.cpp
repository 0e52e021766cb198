#include "inkrig/geometry/inflate_teddy.h"

#include <cmath>
#include <numbers>
#include <unordered_map>

#include "lift_height_field.h"

namespace inkrig::geometry {

Result<Surface> inflateTeddy(const Triangulation& tri, const PrunedAxis& axis,
                             const InflationParams& params) {
    const int P = static_cast<int>(tri.points.size());
    const int N = static_cast<int>(axis.nodes.size());
    const int rings = params.rings;
    HeightField field;
    for (int v = 0; v < P; ++v) {
        field.points.push_back(tri.points[v]);
        field.heights.push_back(0.0);
        field.origins.push_back({VertexSource::ContourSample, v, -1});
    }
    for (int n = 0; n < N; ++n) {
        field.points.push_back(axis.nodes[n].position);
        field.heights.push_back(params.amount * axis.radius[n]);
        field.origins.push_back({VertexSource::AxisNode, -1, n});
    }

    std::vector<double> sine(rings + 1), cosine(rings + 1);
    for (int k = 0; k <= rings; ++k) {
        const double theta = 0.5 * std::numbers::pi * k / rings;
        sine[k] = std::sin(theta);
        cosine[k] = std::cos(theta);
    }
    sine[rings] = 1.0;
    cosine[rings] = 0.0;

    // The quarter oval from node vertex s to contour sample c, as rings + 1 vertex ids; the
    // interior samples are made once and shared by the two triangles on either side.
    std::unordered_map<long long, int> ovalStart;
    ovalStart.reserve(axis.spineTriangles.size() * 2);
    auto oval = [&](int s, int c) {
        const long long key = static_cast<long long>(s) * P + c;
        auto [it, inserted] = ovalStart.try_emplace(key, static_cast<int>(field.points.size()));
        if (inserted) {
            const Vec2 top = field.points[s];
            const Vec2 foot = tri.points[c];
            const double height = field.heights[s];
            for (int k = 1; k < rings; ++k) {
                field.points.push_back(top + sine[k] * (foot - top));
                field.heights.push_back(height * cosine[k]);
                field.origins.push_back({VertexSource::CrossSection, c, s - P});
            }
        }
        std::vector<int> ids(rings + 1);
        ids[0] = s;
        for (int k = 1; k < rings; ++k) ids[k] = it->second + k - 1;
        ids[rings] = c;
        return ids;
    };

    field.triangles.reserve(axis.spineTriangles.size() * 2 * rings);
    for (const Tri& t : axis.spineTriangles) {
        const int nodeCorners = (t[0] >= P) + (t[1] >= P) + (t[2] >= P);
        if (nodeCorners == 1) {
            // Rotate to (s, c1, c2), keeping the counter-clockwise order.
            int r = 0;
            while (t[r] < P) ++r;
            const int s = t[r], c1 = t[(r + 1) % 3], c2 = t[(r + 2) % 3];
            const auto a = oval(s, c1);
            const auto b = oval(s, c2);
            field.triangles.push_back({s, a[1], b[1]});
            for (int k = 1; k < rings; ++k) {
                field.triangles.push_back({a[k], a[k + 1], b[k + 1]});
                field.triangles.push_back({a[k], b[k + 1], b[k]});
            }
        } else if (nodeCorners == 2) {
            // Rotate to (s1, s2, c).
            int r = 0;
            while (t[r] >= P) ++r;
            const int c = t[r], s1 = t[(r + 1) % 3], s2 = t[(r + 2) % 3];
            const auto a = oval(s1, c);
            const auto b = oval(s2, c);
            for (int k = 0; k + 1 < rings; ++k) {
                field.triangles.push_back({a[k], b[k], b[k + 1]});
                field.triangles.push_back({a[k], b[k + 1], a[k + 1]});
            }
            field.triangles.push_back({a[rings - 1], b[rings - 1], c});
        } else {
            return fail(ErrorCode::SurfaceFailed, "a spine triangle has no contour or no node corner");
        }
    }
    return liftHeightField(field, tri);
}

}  // namespace inkrig::geometry
