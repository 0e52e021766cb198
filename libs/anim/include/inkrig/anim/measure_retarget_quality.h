#pragma once

#include "inkrig/anim/retarget_motion.h"

namespace inkrig::anim {

/// How closely a retargeted clip follows its mocap clip.
struct RetargetQuality {
    /// Mean angle over frames and mapped non-root joints between the character bone's
    /// direction and its target A·d (see retargetMotion()), both in the sketch plane, degrees:
    /// what limits, hinges, flattening and the parents' own errors cost.
    double meanDirectionErrorDegrees = 0.0;
    double maxDirectionErrorDegrees = 0.0;
    /// The same against the raw mocap direction d, without the rest alignment: includes the
    /// difference between the two rest poses (a drawn A-pose against a T-pose).
    double meanRawAngleDegrees = 0.0;
    /// Foot sliding: the mean horizontal speed of the tips of the character limbs that follow
    /// legs, over the frame pairs in which the mocap foot is in contact (its contact joint
    /// within 10 % of the leg length of its lowest height and moving slower than half a leg
    /// length per second). Sketch units per second, and leg lengths per second.
    double footSlideSpeed = 0.0;
    double footSlideLegsPerSecond = 0.0;
    size_t contactSamples = 0;  ///< frame pairs × feet counted in the foot sliding
};

/// Measures a clip retargetMotion() returned for the same inputs. Fails as retargetMotion().
Result<RetargetQuality> measureRetargetQuality(const MotionClip& clip,
                                               const rig::Skeleton& skeleton,
                                               const MotionMapping& mapping, const Clip& result,
                                               const RetargetParams& params = {});

}  // namespace inkrig::anim
