#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "inkrig/anim/clip.h"

namespace inkrig::bench {
namespace {

using namespace inkrig::anim;

// A 40-joint, 4-second clip with 12 keys on every joint (half hinges, half ball joints) and
// on the root, all Smooth (the dearest interpolation) or all Linear.
struct Clip40 {
    Clip clip;
    std::vector<bool> hinge;
};

Clip40 makeClip(Interpolation interpolation) {
    constexpr int kJoints = 40, kKeys = 12;
    std::mt19937 random(40);
    std::uniform_real_distribution<double> angle(-1.2, 1.2), unit(-1.0, 1.0);
    Clip40 result{Clip::forJoints(kJoints, 30.0, 4.0), {}};
    for (int j = 0; j < kJoints; ++j) {
        const bool hinge = j % 2 == 1;
        result.hinge.push_back(hinge);
        for (int k = 0; k < kKeys; ++k) {
            const Eigen::Vector3d axis =
                hinge ? Eigen::Vector3d::UnitZ()
                      : Eigen::Vector3d(unit(random), unit(random), unit(random)).normalized();
            result.clip.rotations[j].setKey(
                4.0 * k / (kKeys - 1), Eigen::Quaterniond(Eigen::AngleAxisd(angle(random), axis)),
                interpolation);
        }
    }
    for (int k = 0; k < kKeys; ++k)
        result.clip.rootTranslation.setKey(4.0 * k / (kKeys - 1),
                                           Eigen::Vector3d(unit(random), unit(random), 0) * 50,
                                           interpolation);
    return result;
}

// One pose sampled from the clip at a time that moves on each iteration (playback).
void BM_SamplePose40(benchmark::State& state) {
    const Interpolation interpolation =
        state.range(0) == 0 ? Interpolation::Smooth : Interpolation::Linear;
    const Clip40 data = makeClip(interpolation);
    rig::Pose pose;
    samplePose(data.clip, data.hinge, 0.0, pose);
    double time = 0.0;
    for (auto _ : state) {
        samplePose(data.clip, data.hinge, time, pose);
        benchmark::DoNotOptimize(pose.rotations.data());
        time += 1.0 / 60.0;
        if (time > 4.0)
            time -= 4.0;
    }
    state.SetLabel(state.range(0) == 0 ? "smooth keys (cubic; hinges monotone)"
                                       : "linear keys (slerp)");
}

}  // namespace

BENCHMARK(BM_SamplePose40)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace inkrig::bench
