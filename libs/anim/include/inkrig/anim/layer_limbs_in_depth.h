#pragma once

#include <cstddef>
#include <vector>

#include "inkrig/anim/track.h"
#include "inkrig/rig/skeleton.h"

namespace inkrig::anim {

/// Parameters of layerLimbsInDepth().
struct LayerParams {
    /// Extra clearance between two parts, as a fraction of what they need (the skin bulges
    /// a little past the parts' round cross-sections where it bends).
    double margin = 0.15;
    /// The most a limb is turned out of the sketch plane, degrees, in (0, 90).
    double maxTiltDegrees = 60.0;
    /// The most a limb is first turned in the plane, away from the body, so that it hangs
    /// beside it rather than across it, degrees, in [0, 45]. It costs as much direction.
    double maxSpreadDegrees = 24.0;
    /// Leave limbs whose first joint is a hinge in their plane (joint types and limits hold);
    /// hinges whose limits the user set always stay.
    bool keepHinges = false;
    /// Per limb (findCharacterLimbs() order), whether it may turn in the plane (arms do; a
    /// head or a leg turned aside reads as a different pose). Empty: every limb may.
    std::vector<bool> spreading;
};

/// What layerLimbsInDepth() did.
struct LayerTally {
    size_t tiltedSamples = 0;   ///< limb-frames turned out of the plane
    double maxTiltDegrees = 0.0;
    size_t spreadSamples = 0;   ///< limb-frames turned in the plane, away from the body
    double maxSpreadDegrees = 0.0;
    size_t fixedLimbs = 0;      ///< limbs left alone: their first joint is a hinge the user set
};

/// Keeps limbs from passing through the body and through each other in the sketch plane: in
/// every frame each limb (findCharacterLimbs()) that crosses the body is first turned in the
/// plane about its first joint, away from the body, as far as clears it but at most
/// LayerParams::maxSpreadDegrees (an arm hangs beside the body instead of across it), and then
/// turned out of the plane at that joint, about the in-plane axis across the limb (its
/// direction in the drawing does not change), just enough that it passes in front of or behind
/// what it still crosses. The part below the limb's second joint turns with it as far as it
/// lies in the plane and keeps its orientation as far as it points out of it (by the sine of
/// its chord's angle with the plane, the second joint's key turning back): a forearm held
/// towards the viewer is carried in depth, where turning it whole would swing it into the
/// drawing, back over the upper arm.
///
/// The body is the skeleton's BodyField (its height and outline); limbs are spheres along their
/// bones (BoneFrame::radius across the plane, BoneFrame::thickness out of it). A limb's spheres
/// within 1.5 radii of its own joints, where skin folds into itself, and those in the body at
/// rest, where the limb grows out of it, are left out. Which side a limb passes on is the
/// performer's depth order (`depths`, towards the viewer positive; within 10⁻⁶ of 0 counts as
/// in front): where the limb starts to cross the body, the side of its mean depth over the next
/// half second, kept until it no longer crosses, so that it never jumps through the body
/// halfway; elsewhere the side of its depth averaged over a quarter second each way. Two limbs
/// crossing each other pass on their own sides, or the deeper one outside the other.
///
/// The turns are worked out at every frame of a clip of up to 2 500 frames, and at evenly spaced
/// frames (at least ten a second) of a longer one, the frames between turning by the same
/// change interpolated.
///
/// `keys`: one track of keys per joint (unit rotations relative to the rest pose, as
/// rig::Pose), the same count for every joint, key f at frame f; the limbs' keys are changed.
/// `depths`: one entry per limb, each with one depth per frame (empty entries count as 0). A
/// limb whose first joint is a hinge with limits the user set (or any hinge, with
/// LayerParams::keepHinges) is left alone. Nothing turns against the body when the skeleton has
/// no BodyField, and nothing at all when its bone frames have no radius.
LayerTally layerLimbsInDepth(const rig::Skeleton& skeleton,
                             std::vector<std::vector<RotationKey>>& keys,
                             const std::vector<std::vector<double>>& depths,
                             double framesPerSecond, const LayerParams& params = {});

}  // namespace inkrig::anim
