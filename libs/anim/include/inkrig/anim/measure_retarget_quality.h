#pragma once

#include <string>
#include <vector>

#include "inkrig/anim/find_motion_chains.h"
#include "inkrig/anim/retarget_motion.h"

namespace inkrig::anim {

/// How closely one limb of the character follows the performer's, as a person watching the
/// two side by side sees it: per frame, the angle in the sketch plane between the character's
/// limb (its first joint → its tip) and the performer's limb (the chain's real root, past a
/// collarbone or a hip offset, → the chain's end), projected into the view retargeting used
/// for the limb's group. Frames where the performer's limb points at the viewer (its
/// projection shorter than RetargetParams::flatThreshold of its length) are left out.
struct LimbFidelity {
    std::string joint;                ///< the limb's first joint ("limb_2_joint_1"); "all"
    ChainKind chain = ChainKind::Other;  ///< the performer's chain it follows
    size_t frames = 0;                ///< limb-frames measured
    double meanDegrees = 0.0;
    double p90Degrees = 0.0;   ///< 90th percentile
    double within30 = 0.0;     ///< share of the limb-frames within 30°, in [0, 1]
};

/// How closely a retargeted clip follows its mocap clip.
struct RetargetQuality {
    /// Per limb that points where its chain points (absolute entries following an arm, a leg
    /// or the head), in limb order, and over all of them (`overall`, joint "all").
    std::vector<LimbFidelity> limbs;
    LimbFidelity overall;
    /// Mean angle over frames and mapped non-root joints (leaving out samples whose segment
    /// points at the viewer, as LimbFidelity does) between the character bone's direction and
    /// its target A·d (see retargetMotion()), both in the sketch plane, degrees:
    /// what limits, hinges, flattening and the parents' own errors cost against what
    /// retargeting aimed at (not against what the performer does; see `limbs` for that).
    double meanTargetErrorDegrees = 0.0;
    double maxTargetErrorDegrees = 0.0;
    /// The angle between the bone's chord (its joint to the end of the bone) and the raw mocap
    /// segment direction d: 0 where the bone points as the segment does (absolute entries),
    /// the difference between the two rest poses where it turns as the segment turns
    /// (relative ones: a drawn A-pose against a T-pose).
    double meanBoneToSegmentDegrees = 0.0;
    /// Foot sliding: the mean horizontal speed of the tips of the character limbs that follow
    /// legs, over the frame pairs in which the mocap foot is in contact (its contact joint
    /// within 10 % of the leg length of its lowest height and moving slower than half a leg
    /// length per second). Sketch units per second, and leg lengths per second. An object on a
    /// base (BodyPlanKind::Object) counts its base's two ends in every frame pair, and its stem
    /// (the base's joint up to the root) as the leg length.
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
