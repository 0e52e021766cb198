#include "inkrig/anim/face_motion_forward.h"

#include <cmath>

namespace inkrig::anim {

ForwardRoot faceRootForward(const MotionClip& clip, const MotionChains& chains) {
    const MotionChain* spine = chains.find(ChainKind::Spine);
    const size_t count = clip.joints.size(), frames = clip.frameCount();
    if (!spine || spine->joints.empty() || frames == 0)
        return {};
    // The joints from the root down to the hips, whose rotations give the hips' heading.
    std::vector<size_t> path;
    for (int j = spine->joints.front(); j >= 0; j = clip.joints[size_t(j)].parent)
        path.insert(path.begin(), size_t(j));
    const Eigen::Vector3d up = chains.up, forward = chains.forward, left = chains.left;

    ForwardRoot root;
    root.rotations.resize(frames);
    root.translations.resize(frames);
    double heading = 0.0;
    Eigen::Vector3d previous = clip.translation(0, 0), faced = previous;
    for (size_t f = 0; f < frames; ++f) {
        Eigen::Quaterniond hips = Eigen::Quaterniond::Identity();
        for (size_t j : path)
            hips = hips * clip.rotation(f, j);
        const Eigen::Vector3d ahead = hips * forward;
        const double along = ahead.dot(forward), across = ahead.dot(left);
        // Heading about up, from forward towards left; kept when the hips face up or down.
        if (along * along + across * across > 0.05 * 0.05)
            heading = std::atan2(across, along);
        const Eigen::Quaterniond turn(Eigen::AngleAxisd(-heading, up));
        root.rotations[f] = (turn * clip.rotations[f * count]).normalized();
        // The root's path: each step turned by this frame's heading.
        const Eigen::Vector3d position = clip.translations[f * count];
        if (f > 0)
            faced += turn * (position - previous);
        previous = position;
        root.translations[f] = faced;
    }
    return root;
}

MotionClip faceMotionForward(const MotionClip& clip, const MotionChains& chains) {
    const ForwardRoot root = faceRootForward(clip, chains);
    MotionClip faced = clip;
    const size_t count = clip.joints.size();
    for (size_t f = 0; f < root.rotations.size(); ++f) {
        faced.rotations[f * count] = root.rotations[f];
        faced.translations[f * count] = root.translations[f];
    }
    return faced;
}

}  // namespace inkrig::anim
