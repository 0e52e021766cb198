#include "inkrig/anim/rebase_on_standing_frame.h"

#include <algorithm>
#include <cmath>

#include "inkrig/anim/find_motion_chains.h"

namespace inkrig::anim {

std::optional<MotionClip> rebaseOnStandingFrame(const MotionClip& clip) {
    const auto chains = findMotionChains(clip);
    if (!chains)
        return std::nullopt;
    return rebaseOnStandingFrame(clip, *chains);
}

std::optional<MotionClip> rebaseOnStandingFrame(const MotionClip& clip,
                                                const MotionChains& chains) {
    const size_t frames = clip.frameCount();
    if (frames == 0)
        return std::nullopt;
    const MotionChain* spine = chains.find(ChainKind::Spine);
    const MotionChain* head = chains.find(ChainKind::Head);
    if (!spine || !head || spine->joints.empty() || head->joints.empty())
        return std::nullopt;
    const size_t hips = size_t(findHipsJoint(clip, chains));
    const size_t top = size_t(head->joints.back());
    auto upOf = [&](const std::vector<Eigen::Vector3d>& positions) -> Eigen::Vector3d {
        const Eigen::Vector3d up = positions[top] - positions[hips];
        const double length = up.norm();
        return length > 0.0 ? Eigen::Vector3d(up / length) : Eigen::Vector3d::Zero();
    };
    const Eigen::Vector3d restUp = upOf(motionRestPositions(clip));

    const size_t samples = std::min<size_t>(frames, 64);
    std::vector<size_t> sampled;
    std::vector<Eigen::Vector3d> ups;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (size_t s = 0; s < samples; ++s) {
        const size_t frame = samples > 1 ? s * (frames - 1) / (samples - 1) : 0;
        sampled.push_back(frame);
        ups.push_back(upOf(motionJointPositions(clip, frame)));
        mean += ups.back();
    }
    if (!(mean.norm() > 1e-9))
        return std::nullopt;  // no direction the performer keeps: nothing to go by
    mean.normalize();
    if (restUp.dot(mean) >= std::cos(45.0 * M_PI / 180.0))
        return std::nullopt;
    // The first frame, when it stands (a clip usually starts standing still, limbs at ease);
    // otherwise the most upright one.
    size_t best = 0;
    if (ups[0].dot(mean) < std::cos(30.0 * M_PI / 180.0))
        for (size_t s = 1; s < ups.size(); ++s)
            if (ups[s].dot(mean) > ups[best].dot(mean))
                best = s;
    return rebaseMotion(clip, sampled[best]);
}

}  // namespace inkrig::anim
