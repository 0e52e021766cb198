#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "inkrig/anim/clip.h"
#include "inkrig/anim/retarget_motion.h"
#include "inkrig/geometry/inflation_params.h"
#include "inkrig/geometry/types.h"
#include "inkrig/rig/build_rig.h"
#include "inkrig/rig/pose.h"

namespace inkrig::document {

/// A stroke's identity: stable while the stroke exists, never reused within a document.
using StrokeId = std::uint32_t;

/// One outline the user drew (or imported), with its identity.
struct Stroke {
    StrokeId id = 0;
    geometry::Outline outline;

    bool operator==(const Stroke&) const = default;  ///< to the bit
};

/// Where the animation came from when it was retargeted from motion capture, so that it can be
/// retargeted again with the same choices: the file, the mapping (automatic or edited) and
/// the transfer's parameters. Empty: the animation was not retargeted.
struct MotionSource {
    std::string clipPath;  ///< the motion file as the user chose it
    anim::MotionMapping mapping;
    anim::RetargetParams params;

    bool empty() const { return clipPath.empty() && mapping.joints.empty(); }
    bool operator==(const MotionSource&) const = default;
};

/// What the user made: everything a project file holds. The document derives the surface, the
/// skeleton and the weights from it, deterministically.
///
/// Invariants (stateOfProject() checks them): stroke ids are unique and not 0, and below
/// nextStrokeId unless it is 0; the parameters
/// are within their documented ranges; poses and animation frames have one rotation per name
/// in jointNames (or per joint of the skeleton, when there are no names), and the animation one
/// rotation track per name of the first shape (or none at all).
struct Project {
    std::vector<Stroke> strokes;
    /// The id the next stroke drawn gets: above every id the document has used, so that an
    /// erased stroke's id never comes back. 0: one above the largest id in `strokes`.
    StrokeId nextStrokeId = 0;
    geometry::InflationParams inflation;
    rig::RigParams rig;
    std::vector<rig::JointEdit> jointEdits;  ///< in the order they were made
    std::vector<rig::PieceEdit> pieceEdits;  ///< where pieces hang, as the user chose
    std::vector<rig::Pose> poses;            ///< one per shape, or empty for the rest pose
    /// The key-framed clip of the first shape's joints; a clip with no tracks is no animation.
    anim::Clip animation;
    /// How the animation was last retargeted (empty when it was not).
    MotionSource motion;
    /// Per shape, the names of the joints the rotations of its pose (and, for the first shape,
    /// the animation's tracks) belong to, in their order. Empty: the skeleton's own order.
    /// A file keeps them so that poses survive a skeleton whose joints come out in another
    /// order (a later version of the joint rule).
    std::vector<std::vector<std::string>> jointNames;
};

}  // namespace inkrig::document
