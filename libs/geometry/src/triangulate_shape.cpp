// The only translation unit that includes CGAL (it compiles slowly).
#include "inkrig/geometry/triangulate_shape.h"

#include <queue>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "format.h"

namespace inkrig::geometry {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
struct VertexInfo {
    int index = -1;
};
struct FaceInfo {
    int nesting = -1;
    int index = -1;
    bool inDomain() const { return nesting % 2 == 1; }
};
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<
    Kernel, CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt =
    CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;
using Point = Cdt::Point;

// Inside faces are those separated from the infinite face by an odd number of contour loops.
void markDomain(Cdt& cdt) {
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
        f->info().nesting = -1;
    std::queue<Cdt::Face_handle> border;
    border.push(cdt.infinite_face());
    cdt.infinite_face()->info().nesting = 0;
    while (!border.empty()) {
        // Flood the region at one nesting level, queueing the faces across its constraints.
        std::queue<Cdt::Face_handle> region;
        region.push(border.front());
        border.pop();
        while (!region.empty()) {
            const Cdt::Face_handle f = region.front();
            region.pop();
            for (int k = 0; k < 3; ++k) {
                const Cdt::Face_handle n = f->neighbor(k);
                if (n->info().nesting != -1)
                    continue;
                if (cdt.is_constrained({f, k})) {
                    n->info().nesting = f->info().nesting + 1;
                    border.push(n);
                } else {
                    n->info().nesting = f->info().nesting;
                    region.push(n);
                }
            }
        }
    }
}

// Builds the CDT of the triangulation's contour loops, checking every sample became a vertex.
Result<void> buildCdt(const std::vector<Vec2>& points, const std::vector<int>& loopStart,
                      Cdt& cdt) {
    std::vector<std::pair<Point, VertexInfo>> input;
    input.reserve(points.size());
    for (int i = 0; i < static_cast<int>(points.size()); ++i)
        input.push_back({Point(points[i].x(), points[i].y()), VertexInfo{i}});
    cdt.insert(input.begin(), input.end());
    if (cdt.number_of_vertices() != points.size())
        return fail(ErrorCode::TriangulationFailed,
                    "two contour samples coincide; the outline touches itself");
    std::vector<Cdt::Vertex_handle> handles(points.size());
    for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
        handles[v->info().index] = v;
    for (size_t l = 0; l + 1 < loopStart.size(); ++l) {
        const int begin = loopStart[l];
        const int end = loopStart[l + 1];
        for (int i = begin; i < end; ++i)
            cdt.insert_constraint(handles[i], handles[i + 1 < end ? i + 1 : begin]);
    }
    markDomain(cdt);
    return {};
}

template <class F>
Result<void> guarded(F&& work) {
    try {
        return work();
    } catch (const std::exception& e) {
        return fail(ErrorCode::TriangulationFailed,
                    std::string("the contour could not be triangulated: ") + e.what());
    }
}

}  // namespace

int Triangulation::loopOf(int point) const {
    int l = 0;
    while (loopStart[l + 1] <= point)
        ++l;
    return l;
}

int Triangulation::nextOnLoop(int point) const {
    const int l = loopOf(point);
    return point + 1 < loopStart[l + 1] ? point + 1 : loopStart[l];
}

int Triangulation::previousOnLoop(int point) const {
    const int l = loopOf(point);
    return point > loopStart[l] ? point - 1 : loopStart[l + 1] - 1;
}

int Triangulation::countOf(TriangleClass c) const {
    return static_cast<int>(std::count(classes.begin(), classes.end(), c));
}

Result<Triangulation> triangulateShape(const Shape& shape) {
    Triangulation result;
    result.loopStart.push_back(0);
    for (const auto& loop : shape.loops) {
        result.points.insert(result.points.end(), loop.begin(), loop.end());
        result.loopStart.push_back(static_cast<int>(result.points.size()));
    }
    auto built = guarded([&]() -> Result<void> {
        Cdt cdt;
        if (auto ok = buildCdt(result.points, result.loopStart, cdt); !ok)
            return ok;
        int count = 0;
        for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
            f->info().index = f->info().inDomain() ? count++ : -1;
        result.triangles.resize(count);
        result.neighbors.resize(count);
        result.classes.resize(count);
        for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
            const int t = f->info().index;
            if (t < 0)
                continue;
            int contourEdges = 0;
            for (int k = 0; k < 3; ++k) {
                result.triangles[t][k] = f->vertex(k)->info().index;
                const auto n = f->neighbor(k);
                result.neighbors[t][k] =
                    n->info().inDomain() && !cdt.is_infinite(n) ? n->info().index : -1;
                contourEdges += result.neighbors[t][k] < 0;
            }
            if (contourEdges == 3)
                return fail(ErrorCode::TriangulationFailed,
                            "a contour loop has only three samples");
            result.classes[t] = contourEdges == 2   ? TriangleClass::Terminal
                                : contourEdges == 1 ? TriangleClass::Sleeve
                                                    : TriangleClass::Junction;
        }
        return {};
    });
    if (!built)
        return std::unexpected(built.error());
    if (result.triangles.empty())
        return fail(ErrorCode::TriangulationFailed, "the contour encloses no triangle");
    return result;
}

}  // namespace inkrig::geometry
