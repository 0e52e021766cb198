#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "inkrig/bvh/read_bvh.h"
#include "inkrig/bvh/write_bvh.h"

namespace inkrig::bench {
namespace {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr int kJoints = 60;     // joints with channels: the root (6) and 59 others (3 each)
constexpr int kFrames = 20000;  // 2 min 47 s at 120 fps

// A 60-joint skeleton (root plus five chains of 11–12 joints, each ending in an End Site) with
// 20 000 frames of smooth, varied motion: every joint swings about all three axes with its own
// amplitudes, periods and phases plus a little noise, and the root walks forward.
anim::MotionClip makeClip() {
    anim::MotionClip clip;
    clip.framesPerSecond = 120.0;
    std::mt19937 random(60);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    clip.joints.push_back({"mixamorig:Hips", -1, Vector3d(0.0, 94.0, 0.0), false});
    const int chainLengths[] = {12, 12, 12, 12, 11};
    for (int chain = 0; chain < 5; ++chain) {
        int parent = 0;
        for (int k = 0; k < chainLengths[chain]; ++k) {
            const Vector3d offset(unit(random) * 3.0, 4.0 + unit(random) * 3.0, unit(random) * 2.0);
            clip.joints.push_back(
                {"mixamorig:Chain" + std::to_string(chain + 1) + "_" + std::to_string(k + 1),
                 parent, offset, false});
            parent = int(clip.joints.size()) - 1;
        }
        clip.joints.push_back({clip.joints.back().name + "_End", parent, Vector3d(0, 3, 0), true});
    }
    struct Swing {
        double amplitude[3], period[3], phase[3];
    };
    std::vector<Swing> swings(clip.joints.size());
    for (Swing& swing : swings)
        for (int a = 0; a < 3; ++a) {
            swing.amplitude[a] = 5.0 + 40.0 * std::abs(unit(random));  // degrees
            swing.period[a] = 60.0 + 200.0 * std::abs(unit(random));   // frames
            swing.phase[a] = std::numbers::pi * unit(random);
        }
    constexpr double kRadians = std::numbers::pi / 180.0;
    const size_t count = clip.joints.size();
    clip.rotations.reserve(count * kFrames);
    clip.translations.reserve(count * kFrames);
    for (int f = 0; f < kFrames; ++f) {
        for (size_t j = 0; j < count; ++j) {
            if (clip.joints[j].endSite) {
                clip.rotations.push_back(Quaterniond::Identity());
                clip.translations.push_back(clip.joints[j].offset);
                continue;
            }
            double angle[3];
            for (int a = 0; a < 3; ++a)
                angle[a] = (swings[j].amplitude[a] *
                                std::sin(2.0 * std::numbers::pi * f / swings[j].period[a] +
                                         swings[j].phase[a]) +
                            0.3 * unit(random)) *
                           kRadians;
            clip.rotations.push_back(Quaterniond(AngleAxisd(angle[0], Vector3d::UnitZ()) *
                                                 AngleAxisd(angle[1], Vector3d::UnitY()) *
                                                 AngleAxisd(angle[2], Vector3d::UnitX())));
            clip.translations.push_back(
                j == 0 ? Vector3d(0.9 * f / 120.0 * 100.0, 94.0 + 3.0 * std::sin(f * 0.1),
                                  5.0 * std::sin(f * 0.013) + 0.1 * unit(random))
                       : clip.joints[j].offset);
        }
    }
    return clip;
}

// The clip as BVH text (ZYX, 6 decimals, positions on the root only), made once.
const std::string& bigBvh() {
    static const std::string text = [] {
        auto written = bvh::writeBvh(makeClip());
        if (!written)
            throw std::runtime_error(written.error().message);
        return *std::move(written);
    }();
    return text;
}

// Reads the big file with `options`. readBvh() reads a big motion section on several threads,
// so the BVH read benchmarks report real (wall) time, and CPU time of the whole process: the
// default CPU time counts the benchmark's thread only.
void readBigBvh(benchmark::State& state, const bvh::ReadBvhOptions& options) {
    const std::string& text = bigBvh();
    size_t frames = 0;
    for (auto _ : state) {
        auto result = bvh::readBvh(text, options);
        if (!result) {
            state.SkipWithError(result.error().message.c_str());
            return;
        }
        frames = result->clip.frameCount();
        benchmark::DoNotOptimize(result->clip.rotations.data());
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(text.size()));
    state.counters["frames"] = double(frames);
    state.counters["MB"] = double(text.size()) / 1e6;
}

void BM_ReadBvh60x20000(benchmark::State& state) {
    readBigBvh(state, {});  // the defaults: as many threads as the machine has
    state.SetLabel("our parser: 60 joints x 20000 frames, 183 values a row");
}
BENCHMARK(BM_ReadBvh60x20000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_ReadBvh60x20000OneThread(benchmark::State& state) {
    readBigBvh(state, {.threads = 1});
    state.SetLabel("our parser on one thread, same text");
}
BENCHMARK(BM_ReadBvh60x20000OneThread)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_AssimpReadBvh60x20000(benchmark::State& state) {
    const std::string& text = bigBvh();
    unsigned frames = 0;
    for (auto _ : state) {
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFileFromMemory(text.data(), text.size(), 0, "bvh");
        if (!scene) {
            state.SkipWithError(importer.GetErrorString());
            return;
        }
        frames = scene->mAnimations[0]->mChannels[0]->mNumRotationKeys;
        benchmark::DoNotOptimize(scene);
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(text.size()));
    state.counters["frames"] = double(frames);
    state.SetLabel("Assimp 5.2 ReadFileFromMemory(\"bvh\"), same text");
}
BENCHMARK(BM_AssimpReadBvh60x20000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_WriteBvh60x20000(benchmark::State& state) {
    const anim::MotionClip clip = makeClip();
    size_t bytes = 0;
    for (auto _ : state) {
        auto text = bvh::writeBvh(clip);
        bytes = text->size();
        benchmark::DoNotOptimize(text->data());
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(bytes));
}
BENCHMARK(BM_WriteBvh60x20000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace inkrig::bench
