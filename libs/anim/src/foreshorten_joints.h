#pragma once

#include <cstddef>
#include <vector>

#include "inkrig/anim/track.h"
#include "inkrig/rig/skeleton.h"
#include "retarget_plan.h"

namespace inkrig::anim::detail {

/// The most foreshortenJoints() turns a bone out of the sketch plane, degrees: its drawing
/// keeps a third of its length.
inline constexpr double kMaxForeshortenDegrees = 70.0;
/// The bend over its parent, degrees, from which foreshortenJoints() turns a bone fully.
inline constexpr double kFullFoldDegrees = 135.0;

/// Sketch plane: where flattening folds a bone back over its parent's (a forearm the performer
/// holds up in front of the chest, flattened, lies on the upper arm and sinks into the body
/// with it), turns it out of the plane, about the in-plane axis across its chord (its
/// direction in the drawing does not change), so that the chord rises towards the viewer (or
/// away) as far as the performer's segment does in the group's view. `sines[i][f]` is the sine
/// of that segment's angle out of the plane at frame f, towards the viewer positive, used up
/// to kMaxForeshortenDegrees, and weighted by the fold in the drawing: none up to a right
/// angle between the bone's chord and its parent's, all from kFullFoldDegrees, smoothly (a
/// smoothstep of the bend's cosine), so that nothing jumps as an elbow bends. The forearm is then
/// foreshortened as in the view, with the hand in front.
///
/// `plan`: the retargeting's, for the joints' rest rotations. `keys`: one track per joint
/// (rotations relative to the rest pose, as rig::Pose), key f at frame f, the same count in every
/// track; the joints listed are changed in place, parents before children (the skeleton's joint
/// order). `folding`: the frames where a listed joint may fold past a right angle (the others are
/// left as they are, unposed); empty: every frame. Returns the joint-frames turned.
size_t foreshortenJoints(const rig::Skeleton& skeleton, const RetargetPlan& plan,
                         const std::vector<int>& joints,
                         const std::vector<std::vector<double>>& sines,
                         const std::vector<bool>& folding,
                         std::vector<std::vector<RotationKey>>& keys);

/// Each joint's chord, from it to the end of its longest bone (rig::restBoneEnds()), in its
/// rest frame.
std::vector<rig::Vec3> restChords(const rig::Skeleton& skeleton);

}  // namespace inkrig::anim::detail
