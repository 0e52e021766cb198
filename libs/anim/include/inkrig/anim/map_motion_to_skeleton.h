#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "inkrig/anim/find_body_plan.h"
#include "inkrig/anim/find_motion_chains.h"
#include "inkrig/anim/sketch_views.h"
#include "inkrig/base/error.h"
#include "inkrig/rig/skeleton.h"

namespace inkrig::anim {

/// One character joint and the part of the motion-capture skeleton it follows.
struct MappedJoint {
    std::string joint;        ///< character joint ("root", "limb_2_joint_1")
    std::string motionJoint;  ///< mocap joint where the followed segment starts ("LeftUpLeg")
    /// Mocap joint where the segment ends, a descendant of motionJoint (may be an End Site):
    /// the character bone points the way motionJoint → motionEndJoint does. Empty for the
    /// root, which turns as motionJoint (the hips) turns and carries the root motion.
    std::string motionEndJoint;
    /// The motion mirrored left ↔ right (the sketch's x negated): an extra limb copying the
    /// other side's chain, so that it moves in the opposite phase.
    bool mirrored = false;
    /// How the bone follows the segment. false: it points where the segment points (in the
    /// sketch frame), so the character takes the performer's pose whatever either was drawn or
    /// captured in: a T-pose clip and an A-pose clip give the same result. true: it turns as
    /// the segment turns from its rest direction, keeping the angle it was drawn at (an extra
    /// limb copying a chain, a tail, a snake's body following a spine).
    bool relative = false;

    bool operator==(const MappedJoint&) const = default;
};

/// Which mocap joints drive which character joints: a plain value, saved with a project.
/// At most one entry per character joint; a joint without an entry keeps its rest pose
/// relative to its parent. An empty mapping moves nothing.
struct MotionMapping {
    std::vector<MappedJoint> joints;
    /// Sketch plane: the view of a limb group chosen by hand (Front, Side), or Auto to leave it
    /// to RetargetParams::view and the automatic choice. The automatic mapping leaves all Auto.
    GroupViews views;
    /// The legs' roles given by hand (applyLegRoles()), with which the automatic mapping was
    /// made; empty: the roles findBodyPlan() found.
    std::vector<LegRoleEdit> legRoles;

    /// The entry of a character joint, or nullptr.
    const MappedJoint* find(std::string_view joint) const;
    bool operator==(const MotionMapping&) const = default;
};

/// Parameters of mapMotionToSkeleton(). Angles are in the sketch plane, degrees, 0 along +x,
/// 90 up.
struct MappingParams {
    /// A limb takes a human chain only when its direction is within this of the chain's
    /// template direction; otherwise it copies the nearest chain.
    double maxAngleDegrees = 80.0;
    double headDegrees = 90.0;  ///< template direction of the head
    double armDegrees = 0.0;    ///< of the character's left arm (right arm: 180 − this)
    double legDegrees = -70.0;  ///< of the character's left leg (right leg: −180 − this)
    /// Roles by hand for the drawing's legs (applyLegRoles()): the mapping follows them
    /// instead of the roles findBodyPlan() found, and keeps them (MotionMapping::legRoles).
    std::vector<LegRoleEdit> legRoles;

    bool operator==(const MappingParams&) const = default;
};

/// The automatic mapping. The rule (the README quotes it):
///
/// Sides. The character is drawn facing the viewer, so its own left is on the viewer's right
/// (+x in the sketch). A mocap chain named Left is the performer's own left, so it drives the
/// limb on the viewer's right: the mocap's left goes to +x, up to +y and forward to +z
/// (towards the viewer); see MotionChains::toSketch.
///
/// Limbs. A limb is a chain of joints from a child of the root, following each joint's first
/// child (the names "limb_k_joint_j" count them). Its direction is the chord from its first
/// joint to its tip (the end of its last bone), in the sketch plane. With three or more limbs:
/// 1. the head (template 90°), the left arm (0°), the right arm (180°), the left leg (−70°)
///    and the right leg (−110°), when the mocap has them, take the limbs nearest in
///    direction, the closest pair first, each template and each limb used once, none more
///    than maxAngleDegrees off;
/// 2. if the mocap has a tail, the longest remaining limb pointing downward takes it;
///    These point where their chain points (MappedJoint::relative is false);
/// 3. every other limb copies the human chain nearest in direction, turning as it turns from
///    its rest (relative), so that it keeps the direction it was drawn in. Copies of a sided chain
///    alternate, counting the limb that took it in step 1 as the first: the first copy takes
///    the other side's chain mirrored (it points the same way but moves in the opposite
///    phase), the next the chain itself, and so on, so that an octopus's extra arms swing in
///    both phases. The head has no other side: its copies all copy it.
/// Tails follow relatively too. A clip without legs (an upper-body clip) leaves the drawing's
/// legs (findBodyPlan()) at rest instead of copying an arm onto them. With one limb, or two
/// pointing apart (more than 120°; a snake, a worm), every limb follows the mocap spine from above
/// the hips to the head tip, relatively. A skeleton without limbs (an egg, a stone) gets an empty
/// mapping. The root follows the hips whenever the mapping has a limb.
///
/// Joints along a limb. An arm or a leg is followed from where the performer's limb itself
/// starts, at the upper arm or the thigh (MotionChain::limbStart: past a collarbone or a hip
/// offset, which hardly move), unless the character has a matching short first part: a first
/// bone shorter than 0.6 of its second and within a factor of two of the short segment's
/// share of the chain. A character joint at arc-length fraction t of its limb (its bone
/// spanning [t, t′]) follows the mocap segment from the chain joint nearest fraction t to the
/// one nearest t′ (later than the first), fractions measured along the followed part of the
/// mocap chain at rest.
///
/// Fails with InvalidParameter when the clip breaks its invariants (findMotionChains()), the
/// skeleton breaks its own, or a leg role does not apply (applyLegRoles(), naming the role).
Result<MotionMapping> mapMotionToSkeleton(const MotionClip& clip, const rig::Skeleton& skeleton,
                                          const MappingParams& params = {});

/// A limb of a character skeleton, as the mapping sees it.
struct CharacterLimb {
    std::vector<int> joints;            ///< from the limb's first joint (a child of the root) down
    std::vector<double> starts;         ///< arc-length fraction of each joint along the limb
    rig::Vec3 tip = rig::Vec3::Zero();  ///< end of the last bone, model space
    double length = 0.0;                ///< arc length, sketch units
    double directionDegrees = 0.0;      ///< chord first joint → tip, 0 along +x, 90 up
};

/// The limbs of a skeleton in joint order (see mapMotionToSkeleton()).
std::vector<CharacterLimb> findCharacterLimbs(const rig::Skeleton& skeleton);

/// Whether limbs (findCharacterLimbs()) make a chain: one limb, or two pointing apart by more
/// than 120° (a snake, a worm, a snail).
bool isChainLike(const std::vector<CharacterLimb>& limbs);

}  // namespace inkrig::anim
