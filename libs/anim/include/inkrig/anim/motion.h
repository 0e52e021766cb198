#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "inkrig/anim/clip_bounds.h"

namespace inkrig::anim {

/// The largest offset or translation component of a motion clip, file units: 10⁷ (10 km in
/// millimetres). Beyond it squared lengths lose the precision retargeting needs, and far beyond
/// they overflow.
inline constexpr double kMaxMotionCoordinate = 1e7;

/// A joint of a motion-capture skeleton, as the file declares it.
struct MotionJoint {
    std::string name;  ///< as in the file ("Hips", "mixamorig:LeftArm"); End Sites get "<parent>_End"
    int parent = -1;   ///< index of the parent joint; -1 for the root
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< rest offset from the parent, file units
    bool endSite = false;  ///< an End Site: no channels, only marks where the parent's bone ends
};

/// A motion-capture clip as an importer returns it: the file's own skeleton and, for every
/// frame, each joint's local rotation and translation relative to its parent (file units and
/// axes: nothing is converted, so a Z-up file stays Z-up).
///
/// The rest pose is every rotation the identity with translations equal to the offsets. World
/// transform of joint j in frame f: world(parent) · T(translation(f, j)) · R(rotation(f, j)).
///
/// Invariants (validate() checks them):
/// 1. joints is in depth-first order: every parent index is smaller than its child's; joint 0
///    is the root and the only joint without a parent; names are unique and not empty.
/// 2. End Sites have no children.
/// 3. framesPerSecond is from kMinFramesPerSecond to kMaxFramesPerSecond (clip_bounds.h), and there
///    are at most kMaxClipFrames frames.
/// 4. rotations and translations both hold frameCount() × joints.size() entries, frame-major
///    (frame f, joint j at f · joints.size() + j); rotations are unit quaternions; offsets and
///    translations are finite and within kMaxMotionCoordinate.
struct MotionClip {
    std::vector<MotionJoint> joints;
    double framesPerSecond = 30.0;
    std::vector<Eigen::Quaterniond> rotations;
    std::vector<Eigen::Vector3d> translations;

    size_t frameCount() const { return joints.empty() ? 0 : rotations.size() / joints.size(); }
    const Eigen::Quaterniond& rotation(size_t frame, size_t joint) const {
        return rotations[frame * joints.size() + joint];
    }
    const Eigen::Vector3d& translation(size_t frame, size_t joint) const {
        return translations[frame * joints.size() + joint];
    }
    double durationSeconds() const {
        return frameCount() < 2 ? 0.0 : (frameCount() - 1) / framesPerSecond;
    }

    /// The first broken invariant, or an empty string.
    std::string validate() const;
};

/// World (file space) positions of every joint in `frame`: #J points. Frame indices past the
/// end give the rest pose.
std::vector<Eigen::Vector3d> motionJointPositions(const MotionClip& clip, size_t frame);

/// The same motion with frame `frame`'s pose as the rest pose: every joint's world transform
/// in every frame is unchanged (to rounding), the offsets become the frame's local
/// translations in world axes, and that frame's rotations become the identity. `frame` must
/// be a frame of the clip.
MotionClip rebaseMotion(const MotionClip& clip, size_t frame);

}  // namespace inkrig::anim
