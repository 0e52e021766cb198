#include "inkrig/anim/face_motion_forward.h"

#include <cmath>

#include "heading.h"

namespace inkrig::anim {


ForwardRoot faceRootForward(const MotionClip& clip, const MotionChains& chains, bool side) {
    const MotionChain* spine = chains.find(ChainKind::Spine);
    const size_t count = clip.joints.size(), frames = clip.frameCount();
    if (!spine || spine->joints.empty() || frames == 0)
        return {};
    const Eigen::Vector3d up = chains.up;
    detail::Heading heading(clip, chains);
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
