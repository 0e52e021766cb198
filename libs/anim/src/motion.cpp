#include "inkrig/anim/motion.h"

#include <cmath>
#include <unordered_set>

namespace inkrig::anim {

std::string MotionClip::validate() const {
    if (joints.empty())
        return "the clip has no joints";
    std::unordered_set<std::string> names;
    for (size_t j = 0; j < joints.size(); ++j) {
        const MotionJoint& joint = joints[j];
        if (joint.name.empty())
            return "joint " + std::to_string(j) + " has no name";
        if (!names.insert(joint.name).second)
            return "joint name \"" + joint.name + "\" is used twice";
        if (j == 0 ? joint.parent != -1 : (joint.parent < 0 || joint.parent >= int(j)))
            return "joint \"" + joint.name + "\" has a parent out of depth-first order";
        if (j > 0 && joints[size_t(joint.parent)].endSite)
            return "End Site \"" + joints[size_t(joint.parent)].name + "\" has a child";
        if (!(joint.offset.cwiseAbs().maxCoeff<Eigen::PropagateNaN>() <= kMaxMotionCoordinate))
            return "joint \"" + joint.name + "\" has an offset that is not finite or beyond 10^7";
    }
    if (!(framesPerSecond >= kMinFramesPerSecond && framesPerSecond <= kMaxFramesPerSecond))
        return "the frame rate must be from 1 to 1000 frames a second";
    if (rotations.size() % joints.size() != 0 || translations.size() != rotations.size())
        return "rotations and translations must hold frames × joints entries";
    if (frameCount() > kMaxClipFrames)
        return "the clip has more than 500 000 frames";
    // One comparison a component (a NaN or an infinity fails it too), without a branch.
    bool unit = true;
    for (const Eigen::Quaterniond& q : rotations)
        unit &= std::abs(q.squaredNorm() - 1.0) <= 1e-6;
    if (!unit)
        return "a rotation is not a finite unit quaternion";
    bool bounded = true;
    for (const Eigen::Vector3d& t : translations)
        bounded &= t.cwiseAbs().maxCoeff<Eigen::PropagateNaN>() <= kMaxMotionCoordinate;
    if (!bounded)
        return "a translation is not finite or beyond 10^7";
    return {};
}

std::vector<Eigen::Vector3d> motionJointPositions(const MotionClip& clip, size_t frame) {
    const size_t count = clip.joints.size();
    std::vector<Eigen::Vector3d> positions(count);
    if (frame >= clip.frameCount()) {
        for (size_t j = 0; j < count; ++j) {
            const int parent = clip.joints[j].parent;
            positions[j] = clip.joints[j].offset;
            if (parent >= 0)
                positions[j] += positions[size_t(parent)];
        }
        return positions;
    }
    // World rotations as quaternions (the clip's are unit): a product and a rotated offset a
    // joint.
    const Eigen::Quaterniond* local = clip.rotations.data() + frame * count;
    const Eigen::Vector3d* offset = clip.translations.data() + frame * count;
    std::vector<Eigen::Quaterniond> world(count);
    for (size_t j = 0; j < count; ++j) {
        const int parent = clip.joints[j].parent;
        if (parent < 0) {
            world[j] = local[j];
            positions[j] = offset[j];
        } else {
            world[j] = world[size_t(parent)] * local[j];
            positions[j] = positions[size_t(parent)] + world[size_t(parent)] * offset[j];
        }
    }
    return positions;
}

MotionClip rebaseMotion(const MotionClip& clip, size_t frame) {
    // With G_j joint j's world rotation in `frame`, r'_j = G_parent · r_j · G_j⁻¹ and
    // t'_j = G_parent · t_j keep every world transform and make `frame` the identity.
    const size_t count = clip.joints.size();
    std::vector<Eigen::Quaterniond> reference(count);
    for (size_t j = 0; j < count; ++j) {
        const int parent = clip.joints[j].parent;
        const Eigen::Quaterniond& local = clip.rotation(frame, j);
        reference[j] = (parent < 0 ? local : reference[size_t(parent)] * local).normalized();
    }
    MotionClip rebased = clip;
    for (size_t j = 0; j < count; ++j) {
        const int parent = clip.joints[j].parent;
        const Eigen::Quaterniond above =
            parent < 0 ? Eigen::Quaterniond::Identity() : reference[size_t(parent)];
        rebased.joints[j].offset = above * clip.translation(frame, j);
        const Eigen::Quaterniond below = reference[j].conjugate();
        for (size_t f = 0; f < clip.frameCount(); ++f) {
            const size_t k = f * count + j;
            rebased.rotations[k] = (above * clip.rotations[k] * below).normalized();
            rebased.translations[k] = above * clip.translations[k];
        }
    }
    return rebased;
}

}  // namespace inkrig::anim
