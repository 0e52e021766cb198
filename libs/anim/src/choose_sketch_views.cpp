#include "inkrig/anim/choose_sketch_views.h"

#include <algorithm>
#include <cmath>

#include "heading.h"

namespace inkrig::anim {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// How far the hips travel forward, each step turned by its frame's heading.
double forwardTravel(const MotionClip& clip, const MotionChains& chains) {
    const size_t frames = clip.frameCount();
    detail::Heading travel(clip, chains);
    const size_t hips = size_t(findHipsJoint(clip, chains));
    std::vector<Vector3d> previous = motionJointPositions(clip, 0);
    double ahead = 0.0;
    const size_t step = std::max<size_t>(1, frames / 256);
    for (size_t f = step; f < frames; f += step) {
        const std::vector<Vector3d> now = motionJointPositions(clip, f);
        const Quaterniond turn(Eigen::AngleAxisd(-travel.at(f), chains.up));
        ahead += (turn * (now[hips] - previous[hips])).dot(chains.forward);
        previous = now;
    }
    return ahead;
}

}  // namespace

SketchViewChoice chooseSketchViews(const MotionClip& clip, const MotionChains& chains) {
    SketchViewChoice choice;
    choice.views = GroupViews{{SketchView::Front, SketchView::Front, SketchView::Front}};
    const size_t frames = clip.frameCount();
    if (frames == 0)
        return choice;
    if (chains.legLength > 0.0)
        choice.travelLegLengths = std::abs(forwardTravel(clip, chains)) / chains.legLength;

    detail::Heading heading(clip, chains);
    const size_t samples = std::min<size_t>(frames, 64);
    const ChainKind kinds[] = {ChainKind::LeftArm, ChainKind::RightArm, ChainKind::LeftLeg,
                               ChainKind::RightLeg};
    // Per limb (each has its own mean direction): sums of its forward and left components.
    double sum[4][2] = {}, squares[4][2] = {};
    size_t count[4] = {};
    for (size_t s = 0; s < samples; ++s) {
        const size_t frame = samples > 1 ? s * (frames - 1) / (samples - 1) : 0;
        const Quaterniond turn(Eigen::AngleAxisd(-heading.at(frame), chains.up));
        const std::vector<Vector3d> positions = motionJointPositions(clip, frame);
        for (size_t c = 0; c < 4; ++c) {
            const MotionChain* chain = chains.find(kinds[c]);
            if (!chain || chain->joints.size() < chain->limbStart + 2)
                continue;
            const Vector3d v = turn * (positions[size_t(chain->joints.back())] -
                                       positions[size_t(chain->joints[chain->limbStart])]);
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
    for (size_t c = 0; c < 4; ++c) {
        if (count[c] == 0)
            continue;
        GroupMotion& group = c < 2 ? choice.arms : choice.legs;
        ++group.limbs;
        const double n = double(count[c]);
        const double meanForward = sum[c][0] / n, meanLeft = sum[c][1] / n;
        group.forwardVariance += squares[c][0] / n - meanForward * meanForward;
        group.sideVariance += squares[c][1] / n - meanLeft * meanLeft;
        group.meanForward += meanForward;
    }
    for (GroupMotion* group : {&choice.arms, &choice.legs})
        if (group->limbs > 0)
            group->meanForward /= double(group->limbs);

    const GroupMotion& legs = choice.legs;
    const bool legsSide =
        legs.limbs > 0 &&
        ((choice.travelLegLengths >= 1.0 && legs.forwardVariance > 1.2 * legs.sideVariance) ||
         (legs.forwardVariance > 3.0 * legs.sideVariance && legs.forwardVariance > 0.05));
    const GroupMotion& arms = choice.arms;
    const bool armsSide = arms.limbs > 0 && arms.forwardVariance > 2.0 * arms.sideVariance &&
                          arms.meanForward > 0.5;
    choice.views[LimbGroup::Legs] = legsSide ? SketchView::Side : SketchView::Front;
    choice.views[LimbGroup::Body] = choice.views[LimbGroup::Legs];
    choice.views[LimbGroup::Arms] = armsSide ? SketchView::Side : SketchView::Front;
    return choice;
}

}  // namespace inkrig::anim
