#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "inkrig/anim/track.h"
#include "inkrig/rig/skeleton.h"

namespace inkrig::anim {

/// A leg for plantFeet().
struct PlantedLeg {
    /// Its joints from the thigh down, each the parent of the next: the first bends at the hip,
    /// the second at the knee, and the joints below keep their world orientation while the foot
    /// is held (the foot stays as the clip turns it). A leg of one joint turns at the hip alone.
    std::vector<int> joints;
    /// The foot's tip, in the last joint's rest frame.
    Eigen::Vector3d tipLocal = Eigen::Vector3d::Zero();
    /// Per frame: whether the foot is down.
    std::vector<bool> down;
};

/// Parameters of plantFeet().
struct PlantParams {
    /// How long a held foot takes to let go (and to take hold), seconds: the correction fades
    /// over this time on each side of a contact.
    double blendSeconds = 0.15;
    /// Hold the joint limits guessed from the drawing too (RetargetParams::respectGuessedLimits);
    /// limits the user set always hold.
    bool respectGuessedLimits = false;
    /// The ground's up direction, model space: a one-joint leg keeps its tip's place along the
    /// ground and lets its height follow the turn.
    Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    /// Hold a foot at the depth (model z) farthest from the sketch plane that the keys give it
    /// over the contact, not at the mean: where layerLimbsInDepth() turned a leg out of the
    /// plane to pass the other, the held foot never comes back into it.
    bool holdDepthFarthest = false;
    /// Hinges whose limits do not hold may turn off their axis too, as layerLimbsInDepth()
    /// turns them (a hinge at the hip tilted out of the plane); false keeps every hinge on it.
    bool tiltHinges = false;
};

/// What plantFeet() did.
struct PlantTally {
    size_t heldSamples = 0;   ///< leg-frames whose foot was held where it was put down
    size_t shortSamples = 0;  ///< of those, where the leg could not reach or a limit stopped it
    size_t contacts = 0;      ///< footfalls (runs of frames with the foot down)
};

/// Keeps feet from sliding while they are down: for each run of frames in which a leg's foot is
/// down, the foot's tip is held at the mean of where the keys put it over the run (moved along
/// the ground towards the hip, keeping its depth with PlantParams::holdDepthFarthest, until
/// the leg reaches it at every frame of the run), by a
/// two-bone inverse kinematics pass at the hip and the knee that keeps the knee bending the way
/// it bends in the clip, the joints below the knee keeping their world orientation. Around each
/// run the correction fades out over PlantParams::blendSeconds, so that the foot lifts and lands
/// without a jump. Hinges turn about their own axis only (unless PlantParams::tiltHinges), and
/// every joint stays within its limits when they hold (the user's always, the guessed ones with
/// PlantParams::respectGuessedLimits); a leg that cannot reach stretches as far as it can.
///
/// `keys`: one track of keys per joint (unit rotations relative to the rest pose, as rig::Pose),
/// the same count for every joint, key f at frame f; the legs' joints' keys change.
/// `rootTranslations`: the root's translation at each frame (as rig::Pose::rootTranslation).
/// Legs whose `down` or joints do not fit the keys are left alone.
PlantTally plantFeet(const rig::Skeleton& skeleton, std::vector<std::vector<RotationKey>>& keys,
                     const std::vector<Eigen::Vector3d>& rootTranslations,
                     const std::vector<PlantedLeg>& legs, double framesPerSecond,
                     const PlantParams& params = {});

}  // namespace inkrig::anim
