#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "inkrig/base/error.h"
#include "inkrig/rig/skeleton.h"

namespace inkrig::anim {

/// How a drawing stands, which decides how a clip's limbs reach it.
enum class BodyPlanKind {
    Biped,       ///< two feet on the ground: a person
    Quadruped,   ///< four feet in a front and a hind pair under a horizontal body
    ManyLegged,  ///< five feet or more on the ground, or five legs or more seen from above
    Chain,       ///< no limbs, one, or two pointing apart: an egg, a snake, a worm, a spring
    Object,      ///< an object standing on a base: a desk lamp, a glass
    Other,       ///< anything else: one foot or three, a drawing standing otherwise
};

std::string_view bodyPlanName(BodyPlanKind kind);

/// One leg of a drawing: its joints from the top (the hip or shoulder) down to the foot.
struct DrawnLeg {
    std::vector<int> joints;
    rig::Vec3 foot = rig::Vec3::Zero();  ///< the tip of its last bone, model space
};

/// A drawing's body plan, from its skeleton at rest. A foot is the tip of a leaf joint's bone
/// in the lowest fifth of the drawing's height; its leg is that joint and the run of joints
/// above it whose bones point down (within 50° of straight down), up to the first that does
/// not, never the root. A leg of one joint counts only when its bone points down. Two feet are
/// a biped, unless they stand at least a quarter of the drawing's width apart under a drawing
/// at least 1.2 times as wide as tall: an animal drawn from the side with each pair's far leg
/// hidden, a quadruped with one leg a pair, its head the footless limb covering most of the
/// drawing (its bones' half-widths along their length). Four feet
/// are a quadruped when the widest gap between them (along x) splits them two and two and is
/// at least a tenth of the drawing's width. Otherwise a quadruped drawn from above is looked
/// for: the path between the two tips furthest apart is the body (the head at its end nearer
/// the root), and four branches off it reaching across it (over 45° from its line, shorter than
/// half of it), two on each side, are the legs. Five feet or more are many-legged; so is a
/// body drawn from above whose limbs leave it along a line (the principal axis of where they
/// start) with five or more reaching across it (over 25° from it), at least two on each
/// side, leaving out those more than 1.8 times as long as their median (claws); its head is
/// at the end of the line where more of the other limbs reach (on a tie, away from the
/// longest of them).
///
/// Before all that, an object standing on a base is looked for: two leaf bones reaching apart
/// along the ground (within 40° of level, one to each side, their tips in the lowest fifth and
/// at least a quarter of the drawing's width apart) that branch from a joint other than the
/// root, the base's joint (a lamp's foot, a glass's). After it, a drawing none of these fits is
/// a chain when it has no limbs, one, or two pointing apart by more than 120° (isChainLike()).
struct BodyPlan {
    BodyPlanKind kind = BodyPlanKind::Other;
    std::vector<DrawnLeg> legs;  ///< in joint order
    /// Quadrupeds: the legs (indices into `legs`) of the pair nearer the head and of the other:
    /// drawn from the side, each pair further back (away from the head) first; drawn from
    /// above, each pair the body's left leg first. A pair drawn as one leg has one.
    std::vector<int> frontLegs, hindLegs;
    /// Many-legged bodies: the legs (indices into `legs`) on the body's left and right (seen
    /// from above, the head up), front first. Drawn from the side, where the two sides' legs
    /// overlap, every leg is in `leftLegs`, from the right of the drawing, and `rightLegs` is
    /// empty.
    std::vector<int> leftLegs, rightLegs;
    /// Drawn from above (the legs reach out sideways in the drawing's plane).
    bool topView = false;
    /// Quadrupeds: the unit direction from the tail to the head (±x when drawn from the side).
    rig::Vec3 headDirection = rig::Vec3::UnitX();
    /// Quadrupeds: the limb (rig::limbChains() index) that carries the head: the highest tip
    /// among the limbs without a foot; -1 when there is none.
    int headLimb = -1;
    /// Objects: the joint the base's two ends branch from; the base is that joint's subtree
    /// towards them, and `legs` its two ends (each one joint, its tip the end). -1 otherwise.
    int baseJoint = -1;
    std::string reason;  ///< why, in words ("4 feet, in pairs 120 apart; the head at the front")
};

BodyPlan findBodyPlan(const rig::Skeleton& skeleton);

/// The legs' roles in words, each leg by its top joint's name: a quadruped's "front a, b;
/// hind c, d", a many-legged body's "left a, b, c; right d, e, f (front first)" (from the
/// side: "a, b, c (from the right)"); empty for other plans.
std::string describeLegs(const BodyPlan& plan, const rig::Skeleton& skeleton);

/// The role a user gives a leg, where findBodyPlan() guessed wrong or missed it.
enum class LegRole {
    Front,  ///< a quadruped's front leg
    Hind,   ///< a quadruped's hind leg
    Left,   ///< a many-legged body's leg on its left (seen from above, the head up)
    Right,  ///< on its right
};

inline constexpr std::array<LegRole, 4> kLegRoles = {LegRole::Front, LegRole::Hind, LegRole::Left,
                                                     LegRole::Right};

std::string_view legRoleName(LegRole role);

/// A leg's role by hand: the leg whose top joint (its hip or shoulder) is `joint`.
struct LegRoleEdit {
    std::string joint;
    LegRole role = LegRole::Front;
    bool operator==(const LegRoleEdit&) const = default;
};

/// `plan` (findBodyPlan(skeleton)) with the user's leg roles. An edit names the top joint of
/// a leg the plan found, or of one it missed: then the leg is that joint and its first
/// children down to a tip. Front and hind legs make the drawing a quadruped, left and right
/// legs a many-legged body; the legs no edit names keep the roles the plan gave them when its
/// kind stays, and take none when it changes. Each pair is ordered as findBodyPlan() orders
/// it (drawn from the side, away from the head first: the head is towards the front legs).
/// The reason says which roles are by hand. Fails, naming the edit ("legRoles[2]: …"), when a
/// joint is not in the skeleton or is the root, when two edits name one leg, or when the
/// edits mix front or hind with left or right.
Result<BodyPlan> applyLegRoles(BodyPlan plan, const rig::Skeleton& skeleton,
                               std::span<const LegRoleEdit> roles);

/// The body plan to show: findBodyPlan() with the roles, or as found when they do not apply.
BodyPlan findBodyPlan(const rig::Skeleton& skeleton, std::span<const LegRoleEdit> roles);

}  // namespace inkrig::anim
