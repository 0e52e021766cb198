#include "inkrig/geometry/compute_chordal_axis.h"

namespace inkrig::geometry {

Circle circumcircle(const Vec2& a, const Vec2& b, const Vec2& c) {
    const Vec2 ab = b - a;
    const Vec2 ac = c - a;
    const double d = 2.0 * (ab.x() * ac.y() - ab.y() * ac.x());
    if (d == 0.0)
        return {(a + b + c) / 3.0, 0.0};
    const Vec2 offset(ac.y() * ab.squaredNorm() - ab.y() * ac.squaredNorm(),
                      ab.x() * ac.squaredNorm() - ac.x() * ab.squaredNorm());
    const Vec2 center = a + offset / d;
    return {center, (center - a).norm()};
}

ChordalAxis computeChordalAxis(const Triangulation& tri) {
    ChordalAxis axis;
    const int count = static_cast<int>(tri.triangles.size());
    axis.edgeNode.assign(count, {-1, -1, -1});
    axis.centroidNode.assign(count, -1);

    for (int t = 0; t < count; ++t) {
        for (int k = 0; k < 3; ++k) {
            const int n = tri.neighbors[t][k];
            if (n < 0 || axis.edgeNode[t][k] >= 0)
                continue;
            const Vec2& a = tri.points[tri.triangles[t][(k + 1) % 3]];
            const Vec2& b = tri.points[tri.triangles[t][(k + 2) % 3]];
            const int node = static_cast<int>(axis.nodes.size());
            axis.nodes.push_back({0.5 * (a + b), AxisNodeKind::EdgeMidpoint, t, k});
            axis.edgeNode[t][k] = node;
            for (int j = 0; j < 3; ++j)
                if (tri.neighbors[n][j] == t)
                    axis.edgeNode[n][j] = node;
        }
    }
    for (int t = 0; t < count; ++t) {
        const auto& corner = tri.triangles[t];
        const auto& nodes = axis.edgeNode[t];
        switch (tri.classes[t]) {
            case TriangleClass::Terminal:
                break;
            case TriangleClass::Sleeve: {
                int ends[2], found = 0;
                for (int k = 0; k < 3; ++k)
                    if (nodes[k] >= 0)
                        ends[found++] = nodes[k];
                axis.edges.push_back({ends[0], ends[1]});
                break;
            }
            case TriangleClass::Junction: {
                const Vec2& a = tri.points[corner[0]];
                const Vec2& b = tri.points[corner[1]];
                const Vec2& c = tri.points[corner[2]];
                const int node = static_cast<int>(axis.nodes.size());
                axis.nodes.push_back({(a + b + c) / 3.0, AxisNodeKind::JunctionCentroid, t, -1});
                axis.centroidNode[t] = node;
                for (int k = 0; k < 3; ++k)
                    axis.edges.push_back({node, nodes[k]});
                const double area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
                axis.junctions.push_back({t, node, circumcircle(a, b, c), area});
                break;
            }
        }
    }
    return axis;
}

}  // namespace inkrig::geometry
