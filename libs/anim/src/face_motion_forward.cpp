#include "inkrig/anim/face_motion_forward.h"

#include <cmath>

namespace inkrig::anim {

MotionClip faceMotionForward(const MotionClip& clip, const MotionChains& chains) {
    const MotionChain* spine = chains.find(ChainKind::Spine);
    const size_t count = clip.joints.size(), frames = clip.frameCount();
    if (!spine || spine->joints.empty() || frames == 0)
        return clip;
    // The joints from the root down to the hips, whose rotations give the hips' heading.
    std::vector<size_t> path;
    for (int j = spine->joints.front(); j >= 0; j = clip.joints[size_t(j)].parent)
        path.insert(path.begin(), size_t(j));
    const Eigen::Vector3d up = chains.up, forward = chains.forward, left = chains.left;

    MotionClip faced = clip;
    double heading = 0.0;
    Eigen::Vector3d previousRoot = clip.translation(0, 0), facedRoot = previousRoot;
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
        const size_t root = f * count;
        faced.rotations[root] = (turn * clip.rotations[root]).normalized();
        // The root's path: each step turned by this frame's heading.
        const Eigen::Vector3d position = clip.translations[root];
        if (f > 0)
            facedRoot += turn * (position - previousRoot);
        previousRoot = position;
        faced.translations[root] = facedRoot;
    }
    return faced;
}

}  // namespace inkrig::anim
