#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "inkrig/anim/make_procedural_motion.h"
#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/anim/retarget_motion.h"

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
        joint.orientation = parent < 0 ? Eigen::Quaterniond::Identity()
                                       : Eigen::Quaterniond(basis).normalized();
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
            for (int end = 0; end < 2; ++end) {
                rig::BoneFrame frame;
                frame.position = position + direction * (end * length / joints);
                frame.tangent = direction;
                frame.normal = Vector3d::UnitZ();
                frame.binormal = frame.normal.cross(direction);
                frame.arcLength = end * length / joints;
                bone.frames.push_back(frame);
                bone.nodes.push_back(int(skeleton.bones.size()) * 2 + end);
            }
            bone.length = length / joints;
            skeleton.bones.push_back(bone);
            parent = joint;
        }
    };
    skeleton.joints[0].name = "root";
    addLimb(Vector3d(400, 480, 0), 90, 3, 90);
    addLimb(Vector3d(450, 460, 0), -15, 4, 160);
    addLimb(Vector3d(350, 460, 0), 195, 4, 160);
    addLimb(Vector3d(430, 330, 0), -80, 4, 200);
    addLimb(Vector3d(370, 330, 0), -100, 4, 200);
    return skeleton;
}

// Retargeting a 10 001-frame walk (250 cycles at 40 frames/s) onto the 20-joint character:
// the whole call, keys and tally included, the mapping made beforehand.
void BM_RetargetWalk10k(benchmark::State& state) {
    const rig::Skeleton skeleton = character20();
    ProceduralMotionParams params;
    params.framesPerSecond = 40.0;
    params.cycles = 250;
    const MotionClip clip = makeProceduralMotion(params);
    const MotionMapping mapping = *mapMotionToSkeleton(clip, skeleton);
    RetargetParams retarget;
    retarget.plane = state.range(0) == 0 ? RetargetPlane::Sketch : RetargetPlane::Full3D;
    size_t mapped = 0;
    for (auto _ : state) {
        auto result = retargetMotion(clip, skeleton, mapping, retarget);
        mapped = result->tally.mappedJoints;
        benchmark::DoNotOptimize(result->clip.rotations.data());
    }
    state.counters["frames"] = double(clip.frameCount());
    state.counters["joints"] = double(skeleton.joints.size());
    state.counters["mapped"] = double(mapped);
    state.SetLabel(state.range(0) == 0 ? "sketch plane" : "full 3D");
}
BENCHMARK(BM_RetargetWalk10k)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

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
