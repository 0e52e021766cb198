#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <random>

#include "bench_support.h"
#include "inkrig/rig/build_rig.h"
#include "inkrig/rig/make_demo_motion.h"
#include "inkrig/rig/skin_mesh.h"

namespace inkrig::bench {
namespace {

using namespace inkrig::rig;

const geometry::Model& lobsterModel() {
    static const geometry::Model model = [] {
        geometry::InflationParams params;
        params.spacing = lobsterSpacingFor(243);
        return *geometry::buildModel(lobsterOutlines(), params);
    }();
    return model;
}

// Spine tree, joints, skeleton, binding and weights for the lobster-size model.
// Arg: 0 smooth weights, 1 the paper's, 2 bone heat, 3 bone heat after a joint edit (the
// surface unchanged: its factorised system used again).
void BM_RigStages(benchmark::State& state) {
    const geometry::ShapeModel& shape = lobsterModel().shapes[0];
    RigParams params;
    params.weights.method = state.range(0) == 0   ? WeightMethod::Smooth
                            : state.range(0) == 1 ? WeightMethod::Paper
                                                  : WeightMethod::Heat;
    const std::shared_ptr<const HeatSystem> previous =
        state.range(0) == 3 ? buildShapeRig(shape, params).heat : nullptr;
    size_t joints = 0;
    for (auto _ : state) {
        ShapeRig rig = buildShapeRig(shape, params, {}, nullptr, previous);
        joints = rig.skeleton.joints.size();
        benchmark::DoNotOptimize(rig);
    }
    state.counters["vertices"] = static_cast<double>(shape.surface.positions.size());
    state.counters["joints"] = static_cast<double>(joints);
    state.SetLabel(state.range(0) == 0   ? "smooth weights"
                   : state.range(0) == 1 ? "paper weights"
                   : state.range(0) == 2 ? "bone heat"
                                         : "bone heat, system used again");
}

// A round outline with two of its points pulled out 500 times its size, as the project
// fuzzer did (fuzz/seeds/project/mirror-axis-spikes.inkrig): a shape of 44 000 contour
// samples that is mostly one huge thin triangle, whose mirror test and part thickness once
// took minutes. The rig stages with the falloff weights.
void BM_RigSpikyOutline(benchmark::State& state) {
    static const geometry::Model model = [] {
        std::vector<geometry::Vec2> points;
        for (int i = 0; i < 300; ++i) {
            const double a = 2.0 * 3.14159265358979 * i / 300.0;
            points.emplace_back(400.0 + 150.0 * std::cos(a), 350.0 + 150.0 * std::sin(a));
        }
        points[10] = geometry::Vec2(53743.0, 511.81);
        points[11] = geometry::Vec2(535.55, 51612.0);
        geometry::InflationParams params;
        params.spacing = 4.0;
        const std::vector<geometry::Outline> outlines{{points, {}, false}};
        return *geometry::buildModel(outlines, params);
    }();
    RigParams params;
    params.weights.method = WeightMethod::Smooth;
    for (auto _ : state) {
        ShapeRig rig = buildShapeRig(model.shapes[0], params);
        benchmark::DoNotOptimize(rig);
    }
    state.counters["vertices"] = static_cast<double>(model.shapes[0].surface.positions.size());
}

// 100 000 vertices, every one with 4 influences, on the lobster's skeleton in a demo pose.
struct BigSkin {
    SkinningMesh mesh;
    std::vector<SkinMatrix> matrices;
};
const BigSkin& bigSkin() {
    static const BigSkin skin = [] {
        const geometry::ShapeModel& shape = lobsterModel().shapes[0];
        const ShapeRig rig = buildShapeRig(shape, {});
        const SkinningMesh small = SkinningMesh::from(shape.surface, rig.weights);
        BigSkin big;
        const size_t count = 100000;
        const int joints = static_cast<int>(rig.skeleton.joints.size());
        std::mt19937 random(7);
        for (size_t v = 0; v < count; ++v) {
            const size_t s = v % small.vertexCount();
            for (int k = 0; k < 3; ++k) {
                big.mesh.positions.push_back(small.positions[3 * s + k]);
                big.mesh.normals.push_back(small.normals[3 * s + k]);
            }
            std::array<std::uint16_t, kMaxInfluences> j{};
            for (auto& index : j)
                index = static_cast<std::uint16_t>(random() % joints);
            big.mesh.joints.push_back(j);
            big.mesh.weights.push_back({0.4f, 0.3f, 0.2f, 0.1f});
        }
        const SampledClip clip = makeDemoMotion(rig.skeleton, 2.0, 30.0);
        big.matrices = skinningMatrices(rig.skeleton, clip.frames[clip.frames.size() / 3]);
        return big;
    }();
    return skin;
}

// The yardstick: copying the data skinning reads (positions, joint indices, weights).
void BM_Copy100k(benchmark::State& state) {
    const BigSkin& skin = bigSkin();
    const size_t count = skin.mesh.vertexCount();
    std::vector<float> positions(3 * count);
    std::vector<std::array<std::uint16_t, kMaxInfluences>> joints(count);
    std::vector<std::array<float, kMaxInfluences>> weights(count);
    for (auto _ : state) {
        std::memcpy(positions.data(), skin.mesh.positions.data(), positions.size() * sizeof(float));
        std::memcpy(joints.data(), skin.mesh.joints.data(), joints.size() * sizeof(joints[0]));
        std::memcpy(weights.data(), skin.mesh.weights.data(), weights.size() * sizeof(weights[0]));
        benchmark::ClobberMemory();
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * count * (12 + 8 + 16));
}

void BM_SkinLinear100k(benchmark::State& state) {
    const BigSkin& skin = bigSkin();
    std::vector<float> out(skin.mesh.positions.size()), normals(skin.mesh.normals.size());
    const bool withNormals = state.range(0) != 0;
    for (auto _ : state) {
        skinLinear(skin.mesh, skin.matrices, out.data(), withNormals ? normals.data() : nullptr);
        benchmark::ClobberMemory();
    }
    state.SetLabel(withNormals ? "positions and normals" : "positions");
}

void BM_SkinDualQuaternion100k(benchmark::State& state) {
    const BigSkin& skin = bigSkin();
    std::vector<float> out(skin.mesh.positions.size()), normals(skin.mesh.normals.size());
    const bool withNormals = state.range(0) != 0;
    for (auto _ : state) {
        skinDualQuaternion(skin.mesh, skin.matrices, out.data(),
                           withNormals ? normals.data() : nullptr);
        benchmark::ClobberMemory();
    }
    state.SetLabel(withNormals ? "positions and normals" : "positions");
}

}  // namespace

BENCHMARK(BM_RigStages)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RigSpikyOutline)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Copy100k)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinLinear100k)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinDualQuaternion100k)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace inkrig::bench
