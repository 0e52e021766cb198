#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <random>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "bench_support.h"
#include "inkrig/geometry/build_model.h"
#include "inkrig/geometry/find_self_intersection.h"
#include "inkrig/geometry/inflate_smooth.h"
#include "inkrig/geometry/inflate_teddy.h"
#include "inkrig/io/read_outlines.h"

namespace inkrig::bench {
namespace {

using namespace inkrig::geometry;

ContourSet lobsterContours(int samples) {
    InflationParams params;
    params.spacing = lobsterSpacingFor(samples);
    auto set = buildContours(lobsterOutlines(), params);
    if (!set)
        std::abort();
    return std::move(*set);
}

int contourSamples(double spacing) {
    InflationParams params;
    params.spacing = spacing;
    auto set = buildContours(lobsterOutlines(), params);
    // A spacing so fine that it is refused (more samples than a shape may have, or than a
    // drawing) has too many samples.
    if (!set && (set.error().code == ErrorCode::InvalidParameter ||
                 set.error().code == ErrorCode::TooLarge))
        return std::numeric_limits<int>::max();
    if (!set) {
        std::fprintf(stderr, "lobster contours at spacing %g: %s\n", spacing,
                     set.error().message.c_str());
        std::abort();
    }
    int total = 0;
    for (const auto& shape : set->shapes)
        for (const auto& loop : shape.loops)
            total += static_cast<int>(loop.size());
    return total;
}

// Bare CGAL CDT of the resampled lobster contour: the yardstick for the pipeline.
void BM_BareCgalCdt(benchmark::State& state) {
    const ContourSet set = lobsterContours(static_cast<int>(state.range(0)));
    const auto& polygon = set.shapes[0].loops[0];
    for (auto _ : state)
        benchmark::DoNotOptimize(bareCdt(polygon));
    state.counters["samples"] = static_cast<double>(polygon.size());
    state.SetComplexityN(static_cast<int64_t>(polygon.size()));
}

// The whole pipeline, outline in, finished mesh (with normals) out.
void runPipeline(benchmark::State& state, InflationMode mode) {
    InflationParams params;
    params.mode = mode;
    params.spacing = lobsterSpacingFor(static_cast<int>(state.range(0)));
    size_t vertices = 0, samples = 0;
    for (auto _ : state) {
        auto model = buildModel(lobsterOutlines(), params);
        if (!model) {
            state.SkipWithError(model.error().message.c_str());
            return;
        }
        vertices = model->shapes[0].surface.positions.size();
        samples = model->shapes[0].triangulation.points.size();
        benchmark::DoNotOptimize(model);
    }
    state.counters["samples"] = static_cast<double>(samples);
    state.counters["vertices"] = static_cast<double>(vertices);
    state.SetComplexityN(static_cast<int64_t>(samples));
}
void BM_PipelineSmooth(benchmark::State& state) {
    runPipeline(state, InflationMode::Smooth);
}
void BM_PipelineTeddy(benchmark::State& state) {
    runPipeline(state, InflationMode::Teddy);
}

// Stages one at a time, on the 243-sample lobster.
void BM_StageContours(benchmark::State& state) {
    InflationParams params;
    params.spacing = lobsterSpacingFor(243);
    for (auto _ : state)
        benchmark::DoNotOptimize(buildContours(lobsterOutlines(), params));
}
void BM_StageTriangulate(benchmark::State& state) {
    const ContourSet set = lobsterContours(243);
    for (auto _ : state)
        benchmark::DoNotOptimize(triangulateShape(set.shapes[0]));
}
void BM_StageAxisAndPruning(benchmark::State& state) {
    const ContourSet set = lobsterContours(243);
    const Triangulation tri = *triangulateShape(set.shapes[0]);
    for (auto _ : state) {
        const ChordalAxis axis = computeChordalAxis(tri);
        benchmark::DoNotOptimize(pruneChordalAxis(tri, axis, true));
    }
}
void runInflate(benchmark::State& state, InflationMode mode) {
    const ContourSet set = lobsterContours(243);
    const Triangulation tri = *triangulateShape(set.shapes[0]);
    const PrunedAxis pruned = pruneChordalAxis(tri, computeChordalAxis(tri), true);
    InflationParams params;
    for (auto _ : state)
        benchmark::DoNotOptimize(mode == InflationMode::Smooth ? inflateSmooth(tri, pruned, params)
                                                               : inflateTeddy(tri, pruned, params));
}
void BM_StageInflateSmooth(benchmark::State& state) {
    runInflate(state, InflationMode::Smooth);
}
void BM_StageInflateTeddy(benchmark::State& state) {
    runInflate(state, InflationMode::Teddy);
}

// Why the pipeline builds plain arrays: building the same finished surface as an OpenMesh mesh
// (faces and normals) costs more than the whole pipeline.
void BM_OpenMeshBuildOfTheSurface(benchmark::State& state) {
    InflationParams params;
    params.spacing = lobsterSpacingFor(243);
    const Model model = *buildModel(lobsterOutlines(), params);
    const Surface& surface = model.shapes[0].surface;
    struct Traits : OpenMesh::DefaultTraits {
        using Point = OpenMesh::Vec3d;
        using Normal = OpenMesh::Vec3d;
    };
    for (auto _ : state) {
        OpenMesh::TriMesh_ArrayKernelT<Traits> mesh;
        std::vector<OpenMesh::VertexHandle> handles;
        for (const Vec3& p : surface.positions)
            handles.push_back(mesh.add_vertex({p.x(), p.y(), p.z()}));
        for (const Tri& t : surface.triangles)
            mesh.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);
        mesh.request_face_normals();
        mesh.request_vertex_normals();
        mesh.update_normals();
        benchmark::DoNotOptimize(mesh.n_faces());
    }
    state.counters["vertices"] = static_cast<double>(surface.positions.size());
}

// Refusing a scribble: `range(0)` random points in a square, every edge long and crossing
// many others (issue 17's quadratic refusal: goal under 100 ms for 100 000 points).
void BM_SelfIntersectionScribble(benchmark::State& state) {
    std::mt19937 random(3);
    std::uniform_real_distribution<double> coordinate(0.0, 1000.0);
    std::vector<std::vector<Vec2>> loops(1);
    for (int64_t i = 0; i < state.range(0); ++i)
        loops[0].emplace_back(coordinate(random), coordinate(random));
    for (auto _ : state)
        benchmark::DoNotOptimize(findSelfIntersection(loops));
}

// The everyday case: the resampled lobster (simple, so every edge is swept).
void BM_SelfIntersectionLobster(benchmark::State& state) {
    const ContourSet set = lobsterContours(int(state.range(0)));
    for (auto _ : state)
        benchmark::DoNotOptimize(findSelfIntersection(set.shapes[0].loops));
}

}  // namespace

BENCHMARK(BM_SelfIntersectionScribble)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SelfIntersectionLobster)->Arg(243)->Arg(16000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OpenMeshBuildOfTheSurface)->Unit(benchmark::kMicrosecond);
// The sizes: the paper's lobster (243 samples) and the scaling series.
void contourSizes(benchmark::internal::Benchmark* b) {
    for (int samples : {243, 250, 1000, 4000, 16000})
        b->Arg(samples);
    b->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oNLogN);
}
BENCHMARK(BM_BareCgalCdt)->Apply(contourSizes);
BENCHMARK(BM_PipelineSmooth)->Apply(contourSizes);
BENCHMARK(BM_PipelineTeddy)->Apply(contourSizes);
BENCHMARK(BM_StageContours)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StageTriangulate)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StageAxisAndPruning)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StageInflateSmooth)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StageInflateTeddy)->Unit(benchmark::kMicrosecond);

const std::vector<geometry::Outline>& lobsterOutlines() {
    static const std::vector<geometry::Outline> outlines = [] {
        const QString path = QString(INKRIG_RESOURCES_DIR) + "/sketches/lobster.json";
        auto file = io::readOutlines(path);
        if (!file) {
            std::fprintf(stderr, "cannot read %s: %s\n", qPrintable(path),
                         file.error().message.c_str());
            std::exit(1);
        }
        return file->outlines;
    }();
    return outlines;
}

double lobsterSpacingFor(int samples) {
    // Each search runs the contour stage 60 times; several benchmarks ask for the same size.
    static std::map<int, double> found;
    if (const auto it = found.find(samples); it != found.end())
        return it->second;
    // Samples fall as spacing grows: bisect on the log of the spacing.
    double lo = 1e-3, hi = 1e3;
    for (int i = 0; i < 60; ++i) {
        const double mid = std::sqrt(lo * hi);
        if (contourSamples(mid) > samples)
            lo = mid;
        else
            hi = mid;
    }
    return found[samples] = hi;
}

}  // namespace inkrig::bench
