#include "inkrig/rig/make_demo_motion.h"

#include <cmath>
#include <numbers>

namespace inkrig::rig {

SampledClip makeDemoMotion(const Skeleton& skeleton, double seconds, double framesPerSecond) {
    SampledClip clip;
    clip.framesPerSecond = framesPerSecond;
    if (!(seconds > 0.0) || !(framesPerSecond > 0.0))
        return clip;
    const int frames = static_cast<int>(std::lround(seconds * framesPerSecond)) + 1;
    // Depth along the hierarchy staggers the phase, so the motion travels down each limb.
    std::vector<int> depth(skeleton.joints.size(), 0);
    for (size_t j = 1; j < skeleton.joints.size(); ++j)
        depth[j] = depth[skeleton.joints[j].parent] + 1;
    for (int f = 0; f < frames; ++f) {
        const double t = static_cast<double>(f) / (frames - 1);  // 0 … 1 over the clip
        Pose pose = Pose::rest(skeleton);
        for (size_t j = 1; j < skeleton.joints.size(); ++j) {
            const Joint& joint = skeleton.joints[j];
            // sin² envelope: rest at both ends, so the clip loops without a jump.
            const double envelope = std::sin(std::numbers::pi * t);
            const double wave =
                std::sin(2.0 * std::numbers::pi * (2.0 * t - 0.15 * depth[j]) + 0.7 * j);
            if (joint.type == JointType::Hinge) {
                const double range = std::min(-joint.limits.minAngle, joint.limits.maxAngle);
                pose.rotations[j] =
                    Eigen::AngleAxisd(0.6 * range * envelope * envelope * wave, Vec3::UnitZ());
            } else {
                const double swing = 0.5 * joint.limits.swing * envelope * envelope;
                pose.rotations[j] =
                    Eigen::AngleAxisd(swing * wave, Vec3::UnitZ()) *
                    Eigen::AngleAxisd(0.5 * swing * std::cos(2.0 * std::numbers::pi * 2.0 * t + j),
                                      Vec3::UnitY());
            }
        }
        clip.frames.push_back(clampToLimits(skeleton, pose));
    }
    return clip;
}

}  // namespace inkrig::rig
