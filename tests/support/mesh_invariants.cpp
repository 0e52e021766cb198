#include "mesh_invariants.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace inkrig::test {
namespace {

using geometry::Vec2;

double segmentDistance(const Vec2& a, const Vec2& b, const Vec2& p) {
    const Vec2 ab = b - a;
    const double l2 = ab.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

struct Segments {
    std::vector<std::pair<Vec2, Vec2>> items;
    double distance(const Vec2& p) const {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& [a, b] : items)
            best = std::min(best, segmentDistance(a, b, p));
        return best;
    }
    // Largest distance from points along these segments (every `step`) to `other`.
    double farthestFrom(const Segments& other, double step) const {
        double worst = 0.0;
        for (const auto& [a, b] : items) {
            const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
            for (int i = 0; i <= n; ++i)
                worst = std::max(worst, other.distance(a + (b - a) * (double(i) / n)));
        }
        return worst;
    }
};

Segments loopSegments(const std::vector<Vec2>& loop) {
    Segments s;
    for (size_t i = 0; i < loop.size(); ++i)
        s.items.push_back({loop[i], loop[(i + 1) % loop.size()]});
    return s;
}

bool insideLoops(const std::vector<std::vector<Vec2>>& loops, const Vec2& p) {
    bool inside = false;
    for (const auto& loop : loops) {
        for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
            const Vec2& a = loop[i];
            const Vec2& b = loop[j];
            if ((a.y() > p.y()) != (b.y() > p.y()) &&
                p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
                inside = !inside;
        }
    }
    return inside;
}

}  // namespace

bool openMeshAccepts(const geometry::Surface& surface, std::string* problem) {
    struct Traits : OpenMesh::DefaultTraits {
        using Point = OpenMesh::Vec3d;
    };
    OpenMesh::TriMesh_ArrayKernelT<Traits> mesh;
    std::vector<OpenMesh::VertexHandle> handles;
    for (const auto& p : surface.positions)
        handles.push_back(mesh.add_vertex({p.x(), p.y(), p.z()}));
    auto fail = [&](std::string what) {
        if (problem)
            *problem = std::move(what);
        return false;
    };
    for (const auto& t : surface.triangles) {
        // Debian's OpenMesh aborts on a face with a repeated vertex: reject it first.
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
            return fail("face with a repeated vertex");
        if (!mesh.add_face(handles[t[0]], handles[t[1]], handles[t[2]]).is_valid())
            return fail("OpenMesh rejected a face (complex edge or vertex)");
    }
    for (const auto h : mesh.halfedges())
        if (mesh.is_boundary(h))
            return fail("OpenMesh finds a boundary edge");
    for (const auto v : mesh.vertices())
        if (!mesh.is_manifold(v))
            return fail("OpenMesh finds a non-manifold vertex");
    return true;
}

InvariantReport checkShapeInvariants(const geometry::ShapeModel& model) {
    InvariantReport report;
    const auto& surface = model.surface;
    const auto check = geometry::checkSurface(surface);
    if (!check.ok()) {
        report.problem = "checkSurface: " + check.problem;
        return report;
    }
    if (check.components != 1) {
        report.problem = "surface has " + std::to_string(check.components) + " components";
        return report;
    }
    std::string openMeshProblem;
    if (!openMeshAccepts(surface, &openMeshProblem)) {
        report.problem = openMeshProblem;
        return report;
    }

    const auto& loops = model.shape.loops;
    Eigen::AlignedBox2d box;
    Segments contour;
    for (const auto& loop : loops) {
        for (const Vec2& p : loop)
            box.extend(p);
        auto s = loopSegments(loop);
        contour.items.insert(contour.items.end(), s.items.begin(), s.items.end());
    }
    report.diagonal = box.diagonal().norm();
    const double tolerance = 0.01 * report.diagonal;

    // Silhouette edges: one neighbouring triangle faces the viewer (+z), the other does not.
    std::map<std::pair<int, int>, std::vector<double>> edgeFaces;
    for (const auto& t : surface.triangles) {
        const auto& a = surface.positions[t[0]];
        const auto& b = surface.positions[t[1]];
        const auto& c = surface.positions[t[2]];
        const double nz = (b - a).cross(c - a).z();
        for (int k = 0; k < 3; ++k) {
            const int u = t[k], v = t[(k + 1) % 3];
            edgeFaces[{std::min(u, v), std::max(u, v)}].push_back(nz);
        }
    }
    Segments silhouette;
    for (const auto& [edge, normals] : edgeFaces) {
        if (normals.size() != 2 || (normals[0] > 0) == (normals[1] > 0))
            continue;
        const auto& p = surface.positions[edge.first];
        const auto& q = surface.positions[edge.second];
        silhouette.items.push_back({Vec2(p.x(), p.y()), Vec2(q.x(), q.y())});
    }
    if (silhouette.items.empty()) {
        report.problem = "no silhouette edges";
        return report;
    }
    const double step = 0.25 * tolerance;
    report.silhouetteDistance =
        std::max(silhouette.farthestFrom(contour, step), contour.farthestFrom(silhouette, step));
    if (report.silhouetteDistance > tolerance) {
        report.problem = "silhouette is " + std::to_string(report.silhouetteDistance) +
                         " from the contour (limit " + std::to_string(tolerance) + ")";
        return report;
    }
    for (const auto& p : surface.positions) {
        const Vec2 q(p.x(), p.y());
        if (!insideLoops(loops, q) && contour.distance(q) > 1e-6 * report.diagonal) {
            report.problem = "a vertex projects outside the contour";
            return report;
        }
    }
    // The contour follows the input: every outer sample lies near one of the source outlines
    // (holes come from hole outlines, which are not sources).
    std::vector<Segments> sources;
    for (const auto& source : model.shape.sources)
        sources.push_back(loopSegments(source.polygon));
    for (const Vec2& p : loops[0]) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto& s : sources)
            nearest = std::min(nearest, s.distance(p));
        report.inputDistance = std::max(report.inputDistance, nearest);
    }
    if (report.inputDistance > tolerance) {
        report.problem =
            "contour is " + std::to_string(report.inputDistance) + " from the input outline";
        return report;
    }
    return report;
}

}  // namespace inkrig::test
