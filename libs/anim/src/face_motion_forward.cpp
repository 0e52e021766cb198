#include "inkrig/anim/face_motion_forward.h"

#include <cmath>

namespace inkrig::anim {

namespace {

// The hips' heading frame by frame: the turn about up of their forward axis from its rest
// direction, towards left; a frame whose hips face up or down keeps the one before.
class Heading {
public:
    Heading(const MotionClip& clip, const MotionChains& chains) : m_clip(clip), m_chains(chains) {
        const MotionChain* spine = chains.find(ChainKind::Spine);
        // The joints from the root down to the hips, whose rotations give the heading.
        for (int j = spine ? spine->joints.front() : 0; j >= 0;
             j = clip.joints[size_t(j)].parent)
            m_path.insert(m_path.begin(), size_t(j));
    }
    double at(size_t frame) {
        Eigen::Quaterniond hips = Eigen::Quaterniond::Identity();
        for (size_t j : m_path)
            hips = hips * m_clip.rotation(frame, j);
        const Eigen::Vector3d ahead = hips * m_chains.forward;
        const double along = ahead.dot(m_chains.forward), across = ahead.dot(m_chains.left);
        if (along * along + across * across > 0.05 * 0.05)
            m_heading = std::atan2(across, along);
        return m_heading;
    }

private:
    const MotionClip& m_clip;
    const MotionChains& m_chains;
    std::vector<size_t> m_path;
    double m_heading = 0.0;
};

}  // namespace

bool bestSeenFromTheSide(const MotionClip& clip, const MotionChains& chains) {
    const size_t frames = clip.frameCount();
    if (frames == 0 || !(chains.legLength > 0.0))
        return false;
    // Travel: the hips' path, each step turned by its frame's heading, along forward.
    {
        Heading travel(clip, chains);
        const size_t hips = size_t(findHipsJoint(clip, chains));
        std::vector<Eigen::Vector3d> previous = motionJointPositions(clip, 0);
        double ahead = 0.0;
        const size_t step = std::max<size_t>(1, frames / 256);
        for (size_t f = step; f < frames; f += step) {
            const std::vector<Eigen::Vector3d> now = motionJointPositions(clip, f);
            const Eigen::Quaterniond turn(Eigen::AngleAxisd(-travel.at(f), chains.up));
            ahead += (turn * (now[hips] - previous[hips])).dot(chains.forward);
            previous = now;
        }
        if (std::abs(ahead) < chains.legLength)
            return false;
    }
    Heading heading(clip, chains);
    const size_t samples = std::min<size_t>(frames, 64);
    const ChainKind kinds[] = {ChainKind::LeftArm, ChainKind::RightArm, ChainKind::LeftLeg,
                               ChainKind::RightLeg};
    // Per limb (each has its own mean direction): sums of its forward and left components.
    double sum[4][2] = {}, squares[4][2] = {};
    size_t count[4] = {};
    for (size_t s = 0; s < samples; ++s) {
        const size_t frame = samples > 1 ? s * (frames - 1) / (samples - 1) : 0;
        const Eigen::Quaterniond turn(Eigen::AngleAxisd(-heading.at(frame), chains.up));
        const std::vector<Eigen::Vector3d> positions = motionJointPositions(clip, frame);
        for (size_t c = 0; c < 4; ++c) {
            const MotionChain* chain = chains.find(kinds[c]);
            if (!chain || chain->joints.size() < 2)
                continue;
            const Eigen::Vector3d v = turn * (positions[size_t(chain->joints.back())] -
                                              positions[size_t(chain->joints.front())]);
            const double length = v.norm();
            if (!(length > 0.0))
                continue;
            const double components[2] = {v.dot(chains.forward) / length,
                                          v.dot(chains.left) / length};
            for (int k = 0; k < 2; ++k) {
                sum[c][k] += components[k];
                squares[c][k] += components[k] * components[k];
            }
            ++count[c];
        }
    }
    double variance[2] = {0, 0};
    for (size_t c = 0; c < 4; ++c)
        for (int k = 0; k < 2 && count[c] > 0; ++k) {
            const double mean = sum[c][k] / count[c];
            variance[k] += squares[c][k] / count[c] - mean * mean;
        }
    return variance[0] > 1.2 * variance[1];
}

ForwardRoot faceRootForward(const MotionClip& clip, const MotionChains& chains, bool side) {
    const MotionChain* spine = chains.find(ChainKind::Spine);
    const size_t count = clip.joints.size(), frames = clip.frameCount();
    if (!spine || spine->joints.empty() || frames == 0)
        return {};
    const Eigen::Vector3d up = chains.up;
    Heading heading(clip, chains);
    // A quarter turn about up takes forward to left (up × forward = left): the sketch's +x.
    const double quarter = side ? 0.5 * M_PI : 0.0;
    std::vector<size_t> path;  // root … hips
    for (int j = spine->joints.front(); j >= 0; j = clip.joints[size_t(j)].parent)
        path.insert(path.begin(), size_t(j));
    auto hipsPosition = [&](size_t f) {
        Eigen::Vector3d p = clip.translation(f, path[0]);
        Eigen::Quaterniond r = clip.rotation(f, path[0]);
        for (size_t k = 1; k < path.size(); ++k) {
            p += r * clip.translation(f, path[k]);
            r = r * clip.rotation(f, path[k]);
        }
        return p;
    };

    // The root turns about itself; its translation is then set so that the hips (which may sit
    // far from a root joint on the ground) follow their own path, turned step by step.
    ForwardRoot root;
    root.rotations.resize(frames);
    root.translations.resize(frames);
    Eigen::Vector3d previous = hipsPosition(0), path0 = previous;
    for (size_t f = 0; f < frames; ++f) {
        const Eigen::Quaterniond turn(Eigen::AngleAxisd(quarter - heading.at(f), up));
        const Eigen::Vector3d hips = hipsPosition(f);
        if (f > 0)
            path0 += turn * (hips - previous);
        previous = hips;
        const Eigen::Vector3d rootPosition = clip.translations[f * count];
        root.rotations[f] = (turn * clip.rotations[f * count]).normalized();
        root.translations[f] = path0 - turn * (hips - rootPosition);
    }
    return root;
}

MotionClip faceMotionForward(const MotionClip& clip, const MotionChains& chains, bool side) {
    const ForwardRoot root = faceRootForward(clip, chains, side);
    MotionClip faced = clip;
    const size_t count = clip.joints.size();
    for (size_t f = 0; f < root.rotations.size(); ++f) {
        faced.rotations[f * count] = root.rotations[f];
        faced.translations[f * count] = root.translations[f];
    }
    return faced;
}

}  // namespace inkrig::anim
