#pragma once

#include <cmath>
#include <vector>

#include "inkrig/anim/find_motion_chains.h"
#include "inkrig/anim/motion.h"

namespace inkrig::anim::detail {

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

}  // namespace inkrig::anim::detail
