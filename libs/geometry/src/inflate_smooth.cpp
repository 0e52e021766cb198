#include "inkrig/geometry/inflate_smooth.h"

#include <algorithm>
#include <cmath>

#include <Eigen/SparseCholesky>

#include "lift_height_field.h"
#include "oval_layout.h"

namespace inkrig::geometry {
namespace {

constexpr int kRelaxSweeps = 5;

// No edge inside the shape is longer than this many contour spacings, unless its triangles
// are both smaller than an equilateral one whose side is kSmallTriangle spacings.
constexpr double kLongestEdge = 3.0;
constexpr double kSmallTriangle = 1.5;
// Nor shorter than this many, between two samples of the cross-sections.
constexpr double kShortestEdge = 0.25;

// The mean distance between neighbouring contour samples.
double contourSpacing(const Triangulation& tri) {
    const int P = static_cast<int>(tri.points.size());
    double total = 0.0;
    for (int v = 0; v < P; ++v)
        total += (tri.points[tri.nextOnLoop(v)] - tri.points[v]).norm();
    return P > 0 ? total / P : 0.0;
}

// Solves −Δh = 1 with the cotangent Laplacian and lumped areas on the given triangles, h = 0
// on vertices below `fixed` (the contour). Only vertices the triangles use get a value.
Result<std::vector<double>> solvePoisson(const std::vector<Vec2>& points,
                                         const std::vector<Tri>& triangles, int fixed) {
    std::vector<int> unknown(points.size(), -1);
    int unknowns = 0;
    for (const Tri& t : triangles)
        for (int v : t)
            if (v >= fixed && unknown[v] < 0)
                unknown[v] = unknowns++;
    std::vector<double> h(points.size(), 0.0);
    if (unknowns == 0)
        return h;

    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(triangles.size() * 9);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(unknowns);
    for (const Tri& t : triangles) {
        const Vec2& a = points[t[0]];
        const Vec2& b = points[t[1]];
        const Vec2& c = points[t[2]];
        const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
        if (!(area2 > 0.0))
            continue;
        for (int k = 0; k < 3; ++k) {
            const int i = unknown[t[(k + 1) % 3]], j = unknown[t[(k + 2) % 3]];
            const Vec2 u = points[t[(k + 1) % 3]] - points[t[k]];
            const Vec2 w = points[t[(k + 2) % 3]] - points[t[k]];
            const double weight = 0.5 * u.dot(w) / area2;  // ½ cot of the angle at corner k
            if (i >= 0)
                entries.emplace_back(i, i, weight);
            if (j >= 0)
                entries.emplace_back(j, j, weight);
            // SimplicialLDLT reads the lower triangle only.
            if (i >= 0 && j >= 0)
                entries.emplace_back(std::max(i, j), std::min(i, j), -weight);
            if (unknown[t[k]] >= 0)
                rhs[unknown[t[k]]] += area2 / 6.0;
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
    for (size_t v = 0; v < points.size(); ++v)
        if (unknown[v] >= 0)
            h[v] = std::max(0.0, solution[unknown[v]]);
    return h;
}

// Damped Jacobi sweeps of −Δh = 1 on the fine layout, from the coarse solution: they remove
// the small, local error the coarse mesh and the ray interpolation leave where rays are long.
void relaxPoisson(const std::vector<Vec2>& points, const std::vector<Tri>& triangles, int fixed,
                  int sweeps, std::vector<double>& h) {
    const size_t V = points.size();
    std::vector<std::array<double, 3>> weight(triangles.size());
    std::vector<double> diagonal(V, 0.0), area(V, 0.0), residual(V);
    for (size_t f = 0; f < triangles.size(); ++f) {
        const Tri& t = triangles[f];
        const Vec2& a = points[t[0]];
        const Vec2& b = points[t[1]];
        const Vec2& c = points[t[2]];
        const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
        for (int k = 0; k < 3; ++k) {
            const int i = t[(k + 1) % 3], j = t[(k + 2) % 3];
            const double w =
                area2 > 0.0 ? 0.5 * (points[i] - points[t[k]]).dot(points[j] - points[t[k]]) / area2
                            : 0.0;
            weight[f][k] = w;
            diagonal[i] += w;
            diagonal[j] += w;
            area[t[k]] += std::max(area2, 0.0) / 6.0;
        }
    }
    constexpr double kDamping = 0.8;
    for (int sweep = 0; sweep < sweeps; ++sweep) {
        std::copy(area.begin(), area.end(), residual.begin());
        for (size_t f = 0; f < triangles.size(); ++f) {
            const Tri& t = triangles[f];
            for (int k = 0; k < 3; ++k) {
                const int i = t[(k + 1) % 3], j = t[(k + 2) % 3];
                const double flow = weight[f][k] * (h[i] - h[j]);
                residual[i] -= flow;
                residual[j] += flow;
            }
        }
        for (size_t v = fixed; v < V; ++v)
            if (diagonal[v] > 0.0)
                h[v] = std::max(0.0, h[v] + kDamping * residual[v] / diagonal[v]);
    }
}

}  // namespace

Result<Surface> inflateSmooth(const Triangulation& tri, const PrunedAxis& axis,
                              const InflationParams& params) {
    OvalLayout layout = buildOvalLayout(tri, axis, params.rings);
    const int P = static_cast<int>(tri.points.size());
    // h is smooth inside, so a coarse solve on the shape's own spine triangulation (axis nodes
    // and contour samples) finds it at the nodes: exactly across a strip, where it is the 1D
    // problem, and a third too high at the centre of a disc. Along each ray h then falls as
    // h₀(1 − t²), the exact profile across a strip (and an elliptic √h), and the sweeps on the
    // full layout smooth what the coarse solve left where rays meet at junctions.
    auto coarse = solvePoisson(layout.points, axis.spineTriangles, P);
    if (!coarse)
        return std::unexpected(coarse.error());
    std::vector<double>& h = *coarse;
    for (const OvalLayout::Ray& ray : layout.rays) {
        const double h0 = h[ray.node];
        for (int k = 1; k < layout.rings; ++k) {
            const double t = layout.rayParameter[k];
            h[ray.first + k - 1] = h0 * (1.0 - t * t);
        }
    }
    // The sweeps start the split edges' midpoints, and the merged points of the short
    // edges, from their ends' mean. Once the heights are there, the needles left are
    // flipped away where the surface is flat.
    const double spacing = contourSpacing(tri);
    splitLongEdges(layout, h, kLongestEdge * spacing,
                   std::sqrt(3.0) / 4.0 * std::pow(kSmallTriangle * spacing, 2.0));
    collapseShortEdges(layout, h, kShortestEdge * spacing);
    relaxPoisson(layout.points, layout.triangles, P, kRelaxSweeps, h);
    HeightField field;
    field.heights.resize(layout.points.size());
    for (size_t v = 0; v < h.size(); ++v)
        field.heights[v] = params.amount * std::sqrt(2.0 * h[v]);
    flipToDelaunay(layout.points, field.heights, layout.origins, layout.triangles);
    field.points = std::move(layout.points);
    field.origins = std::move(layout.origins);
    field.triangles = std::move(layout.triangles);
    return liftHeightField(field, tri);
}

}  // namespace inkrig::geometry
