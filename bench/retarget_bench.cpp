#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "bench_support.h"
#include "inkrig/anim/layer_limbs_in_depth.h"
#include "inkrig/anim/make_procedural_motion.h"
#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/anim/retarget_motion.h"
#include "inkrig/geometry/build_model.h"
#include "inkrig/io/read_outlines.h"
#include "inkrig/rig/build_rig.h"

namespace inkrig::bench {
namespace {

using namespace inkrig::anim;
using Eigen::Vector3d;

// A 20-joint character drawn facing the viewer: a torso root, a 3-joint head and neck, and two
// arms and two legs of 4 joints each (a ball joint at the body, hinges below), with straight
// bones.
rig::Skeleton character20() {
    rig::Skeleton skeleton;
    auto addJoint = [&](int parent, Vector3d position, Vector3d direction, bool hinge) {
        rig::Joint joint;
        joint.parent = parent;
        joint.position = position;
        direction.normalize();
        Eigen::Matrix3d basis;
        basis.col(0) = direction;
        basis.col(1) = Vector3d::UnitZ().cross(direction);
        basis.col(2) = Vector3d::UnitZ();
        joint.orientation =
            parent < 0 ? Eigen::Quaterniond::Identity() : Eigen::Quaterniond(basis).normalized();
        joint.type = hinge ? rig::JointType::Hinge : rig::JointType::Ball;
        joint.limits = hinge ? rig::JointLimits{-1.7, 1.7, 0, 0} : rig::JointLimits{0, 0, 1.3, 0.8};
        joint.origin = parent < 0 ? rig::JointOrigin::Root : rig::JointOrigin::Limb;
        skeleton.joints.push_back(joint);
        return int(skeleton.joints.size()) - 1;
    };
    addJoint(-1, Vector3d(400, 400, 0), Vector3d::UnitX(), false);
    int limbs = 0;
    auto addLimb = [&](Vector3d start, double degrees, int joints, double length) {
        const double a = degrees * std::numbers::pi / 180.0;
        const Vector3d direction(std::cos(a), std::sin(a), 0.0);
        ++limbs;
        int parent = 0;
        for (int k = 0; k < joints; ++k) {
            const Vector3d position = start + direction * (length * k / joints);
            const int joint = addJoint(parent, position, direction, k > 0);
            skeleton.joints[size_t(joint)].name =
                "limb_" + std::to_string(limbs) + "_joint_" + std::to_string(k + 1);
            if (k > 0) {
                rig::Bone& previous = skeleton.bones.back();
                previous.endJoint = joint;
            }
            rig::Bone bone;
            bone.joint = joint;
            // A round limb 24 units across, sampled every 6 units (as an inflated part's axis).
            const int samples = std::max(2, int(length / joints / 6.0) + 1);
            for (int end = 0; end < samples; ++end) {
                const double t = double(end) / (samples - 1);
                rig::BoneFrame frame;
                frame.position = position + direction * (t * length / joints);
                frame.tangent = direction;
                frame.normal = Vector3d::UnitZ();
                frame.binormal = frame.normal.cross(direction);
                frame.arcLength = t * length / joints;
                frame.radius = 12.0;
                frame.thickness = 12.0;
                bone.frames.push_back(frame);
                bone.nodes.push_back(int(skeleton.bones.size()) * 64 + end);
            }
            bone.length = length / joints;
            skeleton.bones.push_back(bone);
            parent = joint;
        }
    };
    skeleton.joints[0].name = "root";
    // The torso: a round body 180 across about the root, as its field.
    rig::BodyField& body = skeleton.body;
    body.cell = 4.0;
    body.columns = body.rows = 81;
    body.origin = rig::Vec2(400 - 160, 400 - 160);
    for (int r = 0; r < body.rows; ++r)
        for (int c = 0; c < body.columns; ++c) {
            const double d =
                (body.origin + body.cell * rig::Vec2(c, r) - rig::Vec2(400, 400)).norm();
            body.distance.push_back(float(d - 90.0));
            body.height.push_back(d < 90.0 ? float(std::sqrt(90.0 * 90.0 - d * d)) : 0.0f);
        }
    addLimb(Vector3d(400, 480, 0), 90, 3, 90);
    addLimb(Vector3d(450, 460, 0), -15, 4, 160);
    addLimb(Vector3d(350, 460, 0), 195, 4, 160);
    addLimb(Vector3d(430, 330, 0), -80, 4, 200);
    addLimb(Vector3d(370, 330, 0), -100, 4, 200);
    return skeleton;
}

// The procedural walk at 40 frames a second, `cycles` one-second cycles long (40 × cycles + 1
// frames).
MotionClip walkAt40(int cycles) {
    ProceduralMotionParams params;
    params.framesPerSecond = 40.0;
    params.cycles = cycles;
    return makeProceduralMotion(params);
}

// Retargeting a 10 001-frame walk (250 cycles at 40 frames/s) onto the 20-joint character:
// the whole call, keys and tally included, the mapping made beforehand.
void BM_RetargetWalk10k(benchmark::State& state) {
    const rig::Skeleton skeleton = character20();
    const MotionClip clip = walkAt40(250);
    const MotionMapping mapping = *mapMotionToSkeleton(clip, skeleton);
    RetargetParams retarget;
    retarget.plane = state.range(0) == 1 ? RetargetPlane::Full3D : RetargetPlane::Sketch;
    retarget.layerLimbs = state.range(0) != 2;
    retarget.plantFeet = state.range(0) != 3;
    size_t mapped = 0, footfalls = 0;
    for (auto _ : state) {
        auto result = retargetMotion(clip, skeleton, mapping, retarget);
        mapped = result->tally.mappedJoints;
        footfalls = result->tally.footfalls;
        benchmark::DoNotOptimize(result->clip.rotations.data());
    }
    state.counters["frames"] = double(clip.frameCount());
    state.counters["joints"] = double(skeleton.joints.size());
    state.counters["mapped"] = double(mapped);
    state.counters["footfalls"] = double(footfalls);
    state.SetLabel(state.range(0) == 0   ? "sketch plane"
                   : state.range(0) == 1 ? "full 3D"
                   : state.range(0) == 2 ? "sketch plane, no layering"
                                         : "sketch plane, feet sliding");
}
BENCHMARK(BM_RetargetWalk10k)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

// The same 10 001-frame walk onto the bundled deer (19 joints, a quadruped: its hind legs
// follow the performer's legs, the front legs the other side's, the head the neck).
void BM_RetargetDeerWalk10k(benchmark::State& state) {
    const auto outlines = io::readOutlines(QString(INKRIG_RESOURCES_DIR) + "/sketches/deer.json");
    const auto model = geometry::buildModel(outlines->outlines, {});
    const auto rigs = rig::buildRig(*model, {});
    const rig::Skeleton& skeleton = rigs->front().skeleton;
    const MotionClip clip = walkAt40(250);
    const MotionMapping mapping = *mapMotionToSkeleton(clip, skeleton);
    for (auto _ : state) {
        auto result = retargetMotion(clip, skeleton, mapping, {});
        benchmark::DoNotOptimize(result->clip.rotations.data());
    }
    state.counters["frames"] = double(clip.frameCount());
    state.counters["joints"] = double(skeleton.joints.size());
    state.counters["mapped"] = double(mapping.joints.size());
}
BENCHMARK(BM_RetargetDeerWalk10k)->Unit(benchmark::kMillisecond);

// Layering alone (layerLimbsInDepth()) on the bundled lobster, the paper's most complex model
// (10 limbs, 2 087-vertex scale), over 1 000 frames of keys retargeted from the walk: the time
// per frame is the figure (goal ≤ 1 ms a frame).
void BM_LayerLobsterFrame(benchmark::State& state) {
    const auto model = geometry::buildModel(lobsterOutlines(), {});
    const auto rigs = rig::buildRig(*model, {});
    const rig::Skeleton& skeleton = rigs->front().skeleton;
    const MotionClip clip = walkAt40(25);
    RetargetParams retarget;
    retarget.layerLimbs = false;
    const auto result =
        retargetMotion(clip, skeleton, *mapMotionToSkeleton(clip, skeleton), retarget);
    std::vector<std::vector<RotationKey>> keys;
    for (const RotationTrack& track : result->clip.rotations)
        keys.push_back(track.keys());
    const size_t limbs = findCharacterLimbs(skeleton).size();
    // Depths alternating by limb, as legs on two sides.
    std::vector<std::vector<double>> depths(limbs, std::vector<double>(keys.front().size()));
    for (size_t l = 0; l < limbs; ++l)
        std::fill(depths[l].begin(), depths[l].end(), l % 2 == 0 ? 0.1 : -0.1);
    LayerTally tally;
    for (auto _ : state) {
        auto layered = keys;
        tally = layerLimbsInDepth(skeleton, layered, depths, 40.0);
        benchmark::DoNotOptimize(layered.data());
    }
    state.counters["frames"] = double(keys.front().size());
    state.counters["limbs"] = double(limbs);
    state.counters["tilted"] = double(tally.tiltedSamples);
    state.counters["perFrame"] = benchmark::Counter(
        double(keys.front().size()),
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LayerLobsterFrame)->Unit(benchmark::kMillisecond);

// Chains, axes and the automatic mapping for the same character (once per clip).
void BM_RetargetMapping(benchmark::State& state) {
    const rig::Skeleton skeleton = character20();
    const MotionClip clip = makeProceduralMotion();
    for (auto _ : state) {
        auto mapping = mapMotionToSkeleton(clip, skeleton);
        benchmark::DoNotOptimize(mapping->joints.data());
    }
}
BENCHMARK(BM_RetargetMapping)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace inkrig::bench
