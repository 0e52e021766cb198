// The benchmark's own CGAL unit: a plain CDT with no info, no domain marking, no extraction.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "bench_support.h"

namespace inkrig::bench {

int bareCdt(const std::vector<geometry::Vec2>& polygon) {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
    using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel>;
    std::vector<Kernel::Point_2> points;
    points.reserve(polygon.size());
    for (const auto& p : polygon)
        points.emplace_back(p.x(), p.y());
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    edges.reserve(polygon.size());
    for (std::size_t i = 0; i < polygon.size(); ++i)
        edges.emplace_back(i, (i + 1) % polygon.size());
    Cdt cdt;
    cdt.insert_constraints(points.begin(), points.end(), edges.begin(), edges.end());
    return static_cast<int>(cdt.number_of_faces());
}

}  // namespace inkrig::bench
