#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "inkrig/anim/choose_sketch_views.h"
#include "inkrig/anim/clip.h"
#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/anim/motion.h"
#include "inkrig/anim/sketch_views.h"
#include "inkrig/base/error.h"
#include "inkrig/rig/skeleton.h"

namespace inkrig::anim {

/// Where the retargeted motion may go.
enum class RetargetPlane : std::uint8_t {
    Sketch,  ///< stays in the sketch plane: bone directions are flattened onto it before the
             ///< rotations are computed, and the root moves only in x and y
    Full3D,  ///< keeps the motion's depth (towards and away from the viewer)
};

/// Parameters of retargetMotion().
struct RetargetParams {
    RetargetPlane plane = RetargetPlane::Sketch;
    /// Sketch plane: the view of every limb group (Front, Side), or Auto: each group's own
    /// (chooseSketchViews()). A mapping's per-group views (MotionMapping::views) win over it.
    SketchView view = SketchView::Auto;
    /// Root motion: the hips' motion times (character leg length / mocap leg length), or the
    /// height ratio without legs. false keeps the root where it is drawn.
    bool moveRoot = true;
    /// Sketch plane: a bone whose flattened direction is shorter than this fraction of its
    /// length (it points at the viewer) blends towards holding its rest pose relative to its
    /// parent, fully at half this fraction. In (0, 1).
    double flatThreshold = 0.3;
    /// The limits guessed from the drawing serve hand posing; by default retargeting follows
    /// the performer's range instead (an arm rises above the head), and only limits the user
    /// set (rig::Joint::limitsSetByUser) hold. true holds the guessed ones too.
    bool respectGuessedLimits = false;
    /// Sketch plane: limbs that cross the body or each other in the drawing pass in front of or
    /// behind it (the performer's depth order decides), turned out of the plane just enough
    /// (layerLimbsInDepth()). false leaves every limb in the plane.
    bool layerLimbs = true;
    /// Feet that are down in the clip stay where they were put down: a two-bone inverse
    /// kinematics pass per leg after the transfer (plantFeet()). false lets them slide as the
    /// transferred angles and the scaled root motion put them.
    bool plantFeet = true;

    bool operator==(const RetargetParams&) const = default;
};

/// What a retargeting did, joint by joint and sample by sample.
struct RetargetTally {
    size_t frames = 0;          ///< keys per track
    size_t mappedJoints = 0;    ///< character joints driven by the mocap
    size_t unmappedJoints = 0;  ///< character joints that keep their rest pose
    size_t skippedEntries = 0;  ///< mapping entries that could not be used (see notes)
    size_t clampedSamples = 0;  ///< joint samples moved back into the joint's limits
    size_t heldSamples = 0;     ///< joint samples blended to rest (bone pointing at the viewer)
    size_t layeredSamples = 0;  ///< limb-frames turned out of the plane to pass the body
    double maxLayerTiltDegrees = 0.0;
    /// Joint-frames of arms below their first joint turned out of the plane as far as the
    /// performer's segment points out of the view (foreshortened, not folded flat).
    size_t foreshortenedSamples = 0;
    size_t plantedSamples = 0;    ///< leg-frames whose foot was held where it was put down
    size_t unreachedSamples = 0;  ///< of those, where the leg could not reach (it stretched)
    size_t footfalls = 0;         ///< contacts held, over all legs
    /// A chain-like drawing (isChainLike()), or an object's stem (BodyPlanKind::Object): the
    /// joints a travelling wave bends with the performer's stride, and the stride's period
    /// (0: no stride, no wave).
    size_t wavedJoints = 0;
    double wavePeriodSeconds = 0.0;
    /// An object on a base: the whole figure moved, frame by frame, to keep its base where it
    /// is drawn.
    bool heldBase = false;
    double rootScale = 0.0;  ///< sketch units per mocap unit for the root motion
    /// Sketch plane: the view each limb group was seen from (all resolved); Front in 3D.
    GroupViews views{{SketchView::Front, SketchView::Front, SketchView::Front}};
    /// How the automatic choice saw the clip (chooseSketchViews()), for the printout.
    SketchViewChoice viewChoice;
    /// One line per skipped entry, saying why, and one per limb left at rest because the
    /// mapping gives it no chain of the clip.
    std::vector<std::string> notes;
};

/// A retargeted clip and its tally.
struct RetargetResult {
    Clip clip;
    RetargetTally tally;
};

/// Transfers a motion-capture clip onto a sketched character's skeleton, as an anim::Clip with
/// a Linear key at every mocap frame on every joint (rotations relative to each joint's rest
/// orientation in its rest frame, as rig::Pose) and on the root translation.
///
/// First the clip is prepared: a clip whose rest pose lies down is rebased on its standing
/// frame (rebaseOnStandingFrame()), and in Sketch mode the performer is turned to face
/// forward in every frame (faceRootForward()), so that one who turns round keeps their left
/// limbs on the drawing's left. Then, per frame, from the root down (directions in the sketch
/// frame: the mocap's axes converted by MotionChains::toSketch, flattened onto the sketch
/// plane in Sketch mode):
/// 1. the mapped mocap segment's direction d (MappedJoint: motionJoint → motionEndJoint,
///    mirrored when asked) is the bone's target. A relative entry (MappedJoint::relative)
///    carries it into the character first by the fixed rotation A that takes the segment's
///    rest direction to the character bone's rest direction (x axis of its rest orientation):
///    the target is A·d, so the bone's change from its rest is the mocap segment's change from
///    its own rest, whatever the two rest poses. An absolute entry points the bone's chord
///    (from its joint to the end of the bone, which on a curved bone can differ much from the
///    x axis, the tangent at the joint) where the segment points, so the character takes the
///    performer's pose: A takes the chord's rest direction to the x axis;
/// 2. the joint's rotation is the shortest arc that turns its x axis, under its parent's posed
///    frame, onto the target; a hinge keeps only the turn about its local z; both are then
///    clamped to the joint's limits (rig::clampToLimits' rule) where the user set them, or
///    where RetargetParams::respectGuessedLimits asks for the guessed ones too;
/// 3. the root turns as the hips turn (only about the sketch normal in Sketch mode) and moves
///    as the hips move, scaled (RetargetTally::rootScale), horizontally from frame 0 and
///    vertically from the rest height above the lowest point any joint reaches in the clip. A
///    body drawn from above (BodyPlan::topView) stands on the drawing's plane: it travels where
///    its head points, its up is +z, its root keeps its drawn orientation in Sketch mode and
///    turns as the performer does about their vertical in 3D.
/// Unmapped joints keep their rest pose relative to their parent.
///
/// Fails with EmptyInput when the clip has no frames, InvalidParameter when the clip or the
/// skeleton breaks its invariants or a parameter is out of range. Entries naming unknown
/// joints or segments of zero length (or, relative ones in Sketch mode, perpendicular to the
/// sketch plane at rest) are skipped and noted in the tally. The keys are always finite.
Result<RetargetResult> retargetMotion(const MotionClip& clip, const rig::Skeleton& skeleton,
                                      const MotionMapping& mapping,
                                      const RetargetParams& params = {});

}  // namespace inkrig::anim
