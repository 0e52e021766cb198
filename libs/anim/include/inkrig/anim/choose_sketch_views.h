#pragma once

#include "inkrig/anim/find_motion_chains.h"
#include "inkrig/anim/motion.h"
#include "inkrig/anim/sketch_views.h"

namespace inkrig::anim {

/// How a group of limbs moves in a clip, as chooseSketchViews() weighs it. Each limb's
/// direction is its unit vector from the limb's real root (MotionChain::limbStart) to the
/// chain's end, with the performer turned to face forward, over up to 64 frames spread over
/// the clip.
struct GroupMotion {
    size_t limbs = 0;               ///< limbs of the group the clip has
    double forwardVariance = 0.0;   ///< of the directions' forward component, summed over limbs
    double sideVariance = 0.0;      ///< of their left component, summed over limbs
    double meanForward = 0.0;       ///< mean forward component: > 0.5 reaches forward (a guard)
};

/// The views chooseSketchViews() picked, and why.
struct SketchViewChoice {
    GroupViews views;            ///< every group resolved (no Auto)
    double travelLegLengths = 0.0;  ///< how far the hips travel forward, in leg lengths
    GroupMotion arms, legs;
};

/// Each limb group in the view that shows it best (the README quotes the rule):
/// - legs from the side when the clip travels (the hips, turned to face forward, end up at
///   least a leg length ahead of where they start) and they swing forward and back more than
///   side to side (forwardVariance > 1.2 × sideVariance), or when they swing forward and back
///   three times more than side to side and clearly (forwardVariance > 0.05, a kick on the
///   spot); else from the front;
/// - arms from the side only when they move forward and back more than twice as much as side
///   to side and reach forward (meanForward > 0.5: a boxer's guard, a punch); else from the
///   front, so that arms swinging in a walk or a run hang beside the body instead of across
///   it;
/// - the body (the root, spine and head) as the legs: the root travels and bobs with them.
/// A clip without legs or arms sees that group from the front. `chains` is
/// findMotionChains(clip) of the clip as retargeting uses it (standing).
SketchViewChoice chooseSketchViews(const MotionClip& clip, const MotionChains& chains);

}  // namespace inkrig::anim
