#include "inkrig/geometry/inflate_smooth.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <Eigen/SparseCholesky>

#include "lift_height_field.h"

namespace inkrig::geometry {
namespace {

// An edge inside the shape with both ends on the contour would lie at z = 0 on the front and
// on the back, joining four triangles. Every such chord gets its midpoint as a new interior
// vertex, and the triangles beside it are split to match.
void splitContourChords(PlanarMesh& mesh) {
    const int P = mesh.boundaryCount;
    auto key = [](int a, int b) { return (static_cast<long long>(std::min(a, b)) << 32) | std::max(a, b); };
    std::unordered_map<long long, int> chordUses;
    for (const Tri& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            const int a = t[(k + 1) % 3], b = t[(k + 2) % 3];
            if (a < P && b < P) ++chordUses[key(a, b)];
        }
    std::unordered_map<long long, int> midpoint;
    for (const auto& [edge, uses] : chordUses) {
        if (uses < 2) continue;  // a contour edge
        const int a = static_cast<int>(edge >> 32), b = static_cast<int>(edge & 0xffffffff);
        midpoint[edge] = static_cast<int>(mesh.points.size());
        mesh.points.push_back(0.5 * (mesh.points[a] + mesh.points[b]));
    }
    if (midpoint.empty()) return;
    std::vector<Tri> triangles;
    triangles.reserve(mesh.triangles.size() + 3 * midpoint.size());
    for (const Tri& t : mesh.triangles) {
        int m[3], splits = 0;
        for (int k = 0; k < 3; ++k) {
            const auto it = midpoint.find(key(t[(k + 1) % 3], t[(k + 2) % 3]));
            m[k] = it == midpoint.end() ? -1 : it->second;
            splits += m[k] >= 0;
        }
        if (splits == 0) {
            triangles.push_back(t);
        } else if (splits == 1) {
            int k = 0;
            while (m[k] < 0) ++k;
            triangles.push_back({t[k], t[(k + 1) % 3], m[k]});
            triangles.push_back({t[k], m[k], t[(k + 2) % 3]});
        } else if (splits == 2) {
            int j = 0;  // the edge left whole
            while (m[j] >= 0) ++j;
            const int v0 = t[j], v1 = t[(j + 1) % 3], v2 = t[(j + 2) % 3];
            const int m01 = m[(j + 2) % 3], m20 = m[(j + 1) % 3];
            triangles.push_back({v0, m01, m20});
            triangles.push_back({m01, v1, v2});
            triangles.push_back({m01, v2, m20});
        } else {
            triangles.push_back({t[0], m[2], m[1]});
            triangles.push_back({t[1], m[0], m[2]});
            triangles.push_back({t[2], m[1], m[0]});
            triangles.push_back({m[0], m[1], m[2]});
        }
    }
    mesh.triangles = std::move(triangles);
}

}  // namespace

Result<Surface> inflateSmooth(const Triangulation& tri, const PrunedAxis& axis,
                              const InflationParams& params) {
    const int P = static_cast<int>(tri.points.size());
    double contourLength = 0.0;
    for (int v = 0; v < P; ++v) contourLength += (tri.points[tri.nextOnLoop(v)] - tri.points[v]).norm();
    const double spacing = contourLength / P;
    const double widest = axis.radius.empty() ? spacing : *std::max_element(axis.radius.begin(), axis.radius.end());
    const double maxEdge = std::max(spacing, widest / params.rings);

    auto refined = refineTriangulation(tri, maxEdge);
    if (!refined) return std::unexpected(refined.error());
    PlanarMesh& mesh = *refined;
    splitContourChords(mesh);
    const int V = static_cast<int>(mesh.points.size());
    const int unknowns = V - P;

    std::vector<double> h(V, 0.0);
    if (unknowns > 0) {
        // Cotangent Laplacian and lumped areas; contour vertices are fixed at h = 0, so only
        // interior rows and columns are kept.
        std::vector<Eigen::Triplet<double>> entries;
        entries.reserve(mesh.triangles.size() * 9);
        Eigen::VectorXd rhs = Eigen::VectorXd::Zero(unknowns);
        for (const Tri& t : mesh.triangles) {
            const Vec2& a = mesh.points[t[0]];
            const Vec2& b = mesh.points[t[1]];
            const Vec2& c = mesh.points[t[2]];
            const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
            if (!(area2 > 0.0)) continue;
            for (int k = 0; k < 3; ++k) {
                const int i = t[(k + 1) % 3], j = t[(k + 2) % 3];
                const Vec2 u = mesh.points[i] - mesh.points[t[k]];
                const Vec2 w = mesh.points[j] - mesh.points[t[k]];
                const double weight = 0.5 * u.dot(w) / area2;  // ½ cot of the angle at corner k
                if (i >= P) entries.emplace_back(i - P, i - P, weight);
                if (j >= P) entries.emplace_back(j - P, j - P, weight);
                if (i >= P && j >= P) {
                    entries.emplace_back(i - P, j - P, -weight);
                    entries.emplace_back(j - P, i - P, -weight);
                }
                if (t[k] >= P) rhs[t[k] - P] += area2 / 6.0;
            }
        }
        Eigen::SparseMatrix<double> laplacian(unknowns, unknowns);
        laplacian.setFromTriplets(entries.begin(), entries.end());
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
        if (solver.info() != Eigen::Success)
            return fail(ErrorCode::SurfaceFailed, "the height equation could not be factorised");
        const Eigen::VectorXd solution = solver.solve(rhs);
        if (solver.info() != Eigen::Success || !solution.allFinite())
            return fail(ErrorCode::SurfaceFailed, "the height equation could not be solved");
        for (int i = 0; i < unknowns; ++i) h[P + i] = solution[i];
    }

    HeightField field;
    field.points = mesh.points;
    field.triangles = mesh.triangles;
    field.heights.resize(V);
    field.origins.resize(V);
    for (int v = 0; v < V; ++v) {
        field.heights[v] = v < P ? 0.0 : params.amount * std::sqrt(2.0 * std::max(h[v], 0.0));
        field.origins[v] = v < P ? VertexOrigin{VertexSource::ContourSample, v, -1}
                                 : VertexOrigin{VertexSource::Interior, -1, -1};
    }
    return liftHeightField(field, tri);
}

}  // namespace inkrig::geometry
