#pragma once

#include <string>
#include <vector>

#include "inkrig/anim/clip_bounds.h"
#include "inkrig/anim/track.h"
#include "inkrig/rig/pose.h"
#include "inkrig/rig/sampled_clip.h"

namespace inkrig::anim {

/// A key-framed clip of one skeleton: a rotation track per joint (relative to the joint's rest
/// orientation, as rig::Pose) and a translation track for the root.
///
/// Invariants (validate() checks them): framesPerSecond in [kMinFramesPerSecond,
/// kMaxFramesPerSecond]; length finite, ≥ 0 and at most kMaxClipFrames frames long;
/// one rotation track per joint; every track valid (Track's invariants) with its keys within
/// [0, length].
struct Clip {
    double framesPerSecond = 30.0;
    double length = 0.0;  ///< seconds
    bool looping = false;
    std::vector<RotationTrack> rotations;
    TranslationTrack rootTranslation;

    bool operator==(const Clip&) const = default;  ///< to the bit

    /// An empty clip for a skeleton of `joints` joints.
    static Clip forJoints(size_t joints, double framesPerSecond = 30.0, double length = 0.0);

    /// The first broken invariant, or an empty string.
    std::string validate(size_t jointCount) const;
    /// The time a clip plays at `time` seconds after its start: wrapped into [0, length) when
    /// looping, clamped to [0, length] otherwise.
    double playTime(double time) const;
    /// Whether any track has a key.
    bool hasKeys() const;
    /// The frames bake() samples: 0, 1/fps, …, length. Valid clips have at most
    /// kMaxClipFrames + 1.
    size_t frameCount() const;
};

/// The pose at `time` (playTime() applied) into `pose`, which must have one rotation per joint
/// (it is resized otherwise). `hinge[j]` says whether joint j is a hinge (its Smooth segments
/// then never overshoot their keys). No allocation when `pose` is already sized.
void samplePose(const Clip& clip, const std::vector<bool>& hinge, double time, rig::Pose& pose);

/// Which joints of a skeleton are hinges, for samplePose().
std::vector<bool> hingeJoints(const rig::Skeleton& skeleton);

/// The clip sampled at every frame (0, 1/fps, …, length), for export.
rig::SampledClip bake(const Clip& clip, const rig::Skeleton& skeleton);

/// A clip with a linear key at every frame of a sampled clip.
Clip keyEveryFrame(const rig::SampledClip& sampled);

}  // namespace inkrig::anim
