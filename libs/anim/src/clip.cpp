#include "inkrig/anim/clip.h"

#include <algorithm>
#include <cmath>

namespace inkrig::anim {

Clip Clip::forJoints(size_t joints, double framesPerSecond, double length) {
    Clip clip;
    clip.framesPerSecond = framesPerSecond;
    clip.length = length;
    clip.rotations.resize(joints);
    return clip;
}

std::string Clip::validate(size_t jointCount) const {
    if (!(framesPerSecond >= kMinFramesPerSecond && framesPerSecond <= kMaxFramesPerSecond))
        return "the frame rate must be from 1 to 1000 frames a second";
    if (!std::isfinite(length) || length < 0.0)
        return "the length must be finite and ≥ 0";
    if (!(length * framesPerSecond <= double(kMaxClipFrames)))
        return "the clip is longer than 500 000 frames";
    if (rotations.size() != jointCount)
        return "the clip has " + std::to_string(rotations.size()) + " rotation tracks for " +
               std::to_string(jointCount) + " joints";
    auto check = [&](const auto& track, const std::string& name) -> std::string {
        if (std::string problem = track.validate(); !problem.empty())
            return name + ", " + problem;
        if (!track.empty() && track.keys().back().time > length + 1e-9)
            return name + " has a key after the end of the clip";
        return {};
    };
    for (size_t j = 0; j < rotations.size(); ++j)
        if (std::string problem = check(rotations[j], "joint " + std::to_string(j));
            !problem.empty())
            return problem;
    return check(rootTranslation, "the root translation");
}

double Clip::playTime(double time) const {
    if (!std::isfinite(time) || length <= 0.0)
        return 0.0;
    if (looping) {
        const double wrapped = std::fmod(time, length);
        return wrapped < 0.0 ? wrapped + length : wrapped;
    }
    return std::clamp(time, 0.0, length);
}

bool Clip::hasKeys() const {
    if (!rootTranslation.empty())
        return true;
    for (const RotationTrack& track : rotations)
        if (!track.empty())
            return true;
    return false;
}

void samplePose(const Clip& clip, const std::vector<bool>& hinge, double time, rig::Pose& pose) {
    const double t = clip.playTime(time);
    pose.rotations.resize(clip.rotations.size());
    for (size_t j = 0; j < clip.rotations.size(); ++j)
        pose.rotations[j] = clip.rotations[j].sample(t, j < hinge.size() && hinge[j]);
    pose.rootTranslation = clip.rootTranslation.sample(t);
}

std::vector<bool> hingeJoints(const rig::Skeleton& skeleton) {
    std::vector<bool> hinge;
    hinge.reserve(skeleton.joints.size());
    for (const rig::Joint& joint : skeleton.joints)
        hinge.push_back(joint.type == rig::JointType::Hinge);
    return hinge;
}

size_t Clip::frameCount() const {
    return static_cast<size_t>(std::floor(length * framesPerSecond + 1e-9)) + 1;
}

rig::SampledClip bake(const Clip& clip, const rig::Skeleton& skeleton) {
    rig::SampledClip sampled;
    sampled.framesPerSecond = clip.framesPerSecond;
    const std::vector<bool> hinge = hingeJoints(skeleton);
    const size_t frames = clip.frameCount();
    sampled.frames.resize(frames);
    for (size_t f = 0; f < frames; ++f)
        samplePose(clip, hinge, f / clip.framesPerSecond, sampled.frames[f]);
    return sampled;
}

Clip keyEveryFrame(const rig::SampledClip& sampled) {
    const size_t joints = sampled.frames.empty() ? 0 : sampled.frames.front().rotations.size();
    Clip clip = Clip::forJoints(joints, sampled.framesPerSecond, sampled.durationSeconds());
    for (size_t j = 0; j < joints; ++j) {
        std::vector<RotationKey> keys;
        for (size_t f = 0; f < sampled.frames.size(); ++f)
            keys.push_back({f / sampled.framesPerSecond, sampled.frames[f].rotations[j],
                            Interpolation::Linear});
        clip.rotations[j].assign(std::move(keys));
    }
    std::vector<TranslationKey> root;
    for (size_t f = 0; f < sampled.frames.size(); ++f)
        root.push_back({f / sampled.framesPerSecond, sampled.frames[f].rootTranslation,
                        Interpolation::Linear});
    clip.rootTranslation.assign(std::move(root));
    return clip;
}

}  // namespace inkrig::anim
