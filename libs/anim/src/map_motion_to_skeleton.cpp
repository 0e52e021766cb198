#include "inkrig/anim/map_motion_to_skeleton.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "inkrig/anim/find_body_plan.h"
#include "inkrig/anim/rebase_on_standing_frame.h"

namespace inkrig::anim {
namespace {

using Eigen::Vector3d;

// Smallest difference of two directions, degrees in [0, 180].
double angleBetween(double a, double b) {
    const double d = std::fmod(std::abs(a - b), 360.0);
    return d > 180.0 ? 360.0 - d : d;
}

struct Template {
    ChainKind kind;
    double degrees;
};

ChainKind otherSide(ChainKind kind) {
    switch (kind) {
        case ChainKind::LeftArm:
            return ChainKind::RightArm;
        case ChainKind::RightArm:
            return ChainKind::LeftArm;
        case ChainKind::LeftLeg:
            return ChainKind::RightLeg;
        case ChainKind::RightLeg:
            return ChainKind::LeftLeg;
        default:
            return kind;
    }
}

// Arc-length fractions of a mocap joint list at rest.
std::vector<double> fractions(const MotionClip& clip, const std::vector<int>& joints) {
    std::vector<double> s(joints.size(), 0.0);
    for (size_t i = 1; i < joints.size(); ++i)
        s[i] = s[i - 1] + clip.joints[size_t(joints[i])].offset.norm();
    const double total = s.back();
    for (double& v : s)
        v = total > 0.0 ? v / total : 0.0;
    return s;
}

size_t nearest(const std::vector<double>& s, double t, size_t from, size_t to) {
    size_t best = from;
    for (size_t k = from; k <= to; ++k)
        if (std::abs(s[k] - t) < std::abs(s[best] - t))
            best = k;
    return best;
}

// Entries for a limb following a mocap joint list.
void mapLimb(const MotionClip& clip, const CharacterLimb& limb, const rig::Skeleton& skeleton,
             const std::vector<int>& chain, bool mirrored, bool relative, MotionMapping& mapping) {
    if (chain.size() < 2)
        return;
    const std::vector<double> s = fractions(clip, chain);
    size_t previous = 0;
    for (size_t i = 0; i < limb.joints.size(); ++i) {
        const double t0 = limb.starts[i];
        const double t1 = i + 1 < limb.joints.size() ? limb.starts[i + 1] : 1.0;
        const size_t start = nearest(s, t0, previous, chain.size() - 2);
        const size_t end = i + 1 < limb.joints.size() ? nearest(s, t1, start + 1, chain.size() - 1)
                                                      : chain.size() - 1;
        previous = start;
        mapping.joints.push_back({skeleton.joints[size_t(limb.joints[i])].name,
                                  clip.joints[size_t(chain[start])].name,
                                  clip.joints[size_t(chain[end])].name, mirrored, relative});
    }
}

// The part of a chain a character limb follows: from the limb's real root (past a collarbone
// or a hip offset, MotionChain::limbStart), unless the character has a matching short first
// part there: a first bone under 0.6 of its second one and within a factor of two of the short
// segment's share of the chain.
std::vector<int> followedJoints(const MotionClip& clip, const MotionChain& chain,
                                const CharacterLimb& limb) {
    if (chain.limbStart == 0)
        return chain.joints;
    const std::vector<double> s = fractions(clip, chain.joints);
    const double shortShare = s[chain.limbStart];
    if (limb.starts.size() >= 2) {
        const double first = limb.starts[1];
        const double second = (limb.starts.size() >= 3 ? limb.starts[2] : 1.0) - first;
        if (first < 0.6 * second && first > 0.5 * shortShare && first < 2.0 * shortShare)
            return chain.joints;
    }
    return std::vector<int>(chain.joints.begin() + std::ptrdiff_t(chain.limbStart),
                            chain.joints.end());
}

// Each joint's longest bone: the one that carries its x axis.
std::vector<double> longestBones(const rig::Skeleton& skeleton) {
    std::vector<double> longest(skeleton.joints.size(), 0.0);
    for (const rig::Bone& bone : skeleton.bones)
        if (bone.joint >= 0 && size_t(bone.joint) < longest.size())
            longest[size_t(bone.joint)] = std::max(longest[size_t(bone.joint)], bone.length);
    return longest;
}

// The limb along `joints` (each the parent of the next), its tip where the last one's longest
// bone ends.
CharacterLimb limbAlong(const rig::Skeleton& skeleton, std::vector<int> joints,
                        const std::vector<rig::Vec3>& ends, const std::vector<double>& longest) {
    CharacterLimb limb;
    limb.joints = std::move(joints);
    std::vector<double> arc{0.0};
    for (size_t i = 0; i + 1 < limb.joints.size(); ++i)
        arc.push_back(arc.back() + (skeleton.joints[size_t(limb.joints[i + 1])].position -
                                    skeleton.joints[size_t(limb.joints[i])].position)
                                       .norm());
    const int last = limb.joints.back();
    limb.tip = ends[size_t(last)];
    limb.length = arc.back() + longest[size_t(last)];
    for (double a : arc)
        limb.starts.push_back(limb.length > 0.0 ? a / limb.length : 0.0);
    const rig::Vec3 chord = limb.tip - skeleton.joints[size_t(limb.joints.front())].position;
    limb.directionDegrees = std::atan2(chord.y(), chord.x()) * 180.0 / std::numbers::pi;
    return limb;
}

// Leg `leg` of the drawing follows `chain` (nothing when the clip lacks it: an upper-body
// clip leaves the leg at rest). A quadruped's drawn from the side points where the chain
// points. Any other turns from its rest in the drawing's plane as the performer's leg swings
// in the side view (where forward is +x, a forward swing counter-clockwise), mirrored where
// counter-clockwise would take it away from the head: so the splayed legs of a body drawn from
// above, or an octopus's arms, keep the directions they were drawn in.
// `ends` and `longest`: rig::restBoneEnds() and longestBones() of the skeleton.
void followLeg(const MotionClip& clip, const MotionChain* chain, const rig::Skeleton& skeleton,
               const std::vector<rig::Vec3>& ends, const std::vector<double>& longest,
               const BodyPlan& body, int leg, MotionMapping& mapping) {
    if (!chain)
        return;
    const CharacterLimb limb = limbAlong(skeleton, body.legs[size_t(leg)].joints, ends, longest);
    const std::vector<int> followed = followedJoints(clip, *chain, limb);
    if (!body.topView && body.kind == BodyPlanKind::Quadruped) {
        mapLimb(clip, limb, skeleton, followed, false, false, mapping);
        return;
    }
    const rig::Vec3 out = limb.tip - skeleton.joints[size_t(limb.joints.front())].position;
    const bool mirrored = out.x() * body.headDirection.y() - out.y() * body.headDirection.x() < 0.0;
    mapLimb(clip, limb, skeleton, followed, mirrored, true, mapping);
}

// A quadruped's mapping (after the root's entry): the hind legs follow the performer's legs,
// the front legs the other side's, half a cycle apart as in a walk's diagonal gait; the head
// follows the performer's neck and head from its own rest. The body keeps its drawn
// orientation: its joints are not mapped, so they turn only with the root. (Drawn from above,
// `hindLegs` and `frontLegs` are left then right, and the head is part of the body.)
void mapQuadruped(const MotionClip& clip, const MotionChains& chains, const rig::Skeleton& skeleton,
                  const BodyPlan& body, MotionMapping& mapping) {
    const std::vector<rig::Vec3> ends = rig::restBoneEnds(skeleton);
    const std::vector<double> longest = longestBones(skeleton);
    const MotionChain* left = chains.find(ChainKind::LeftLeg);
    const MotionChain* right = chains.find(ChainKind::RightLeg);
    // A pair drawn as one leg (its far leg hidden) takes the pair's first chain: the hind leg
    // the left, the front leg the right, still half a cycle apart.
    for (size_t k = 0; k < body.hindLegs.size(); ++k)
        followLeg(clip, k == 0 ? left : right, skeleton, ends, longest, body, body.hindLegs[k],
                  mapping);
    for (size_t k = 0; k < body.frontLegs.size(); ++k)
        followLeg(clip, k == 0 ? right : left, skeleton, ends, longest, body, body.frontLegs[k],
                  mapping);
    const MotionChain* head = chains.find(ChainKind::Head);
    if (head && body.headLimb >= 0) {
        const std::vector<std::vector<int>> limbs = rig::limbChains(skeleton);
        const CharacterLimb limb = limbAlong(skeleton, limbs[size_t(body.headLimb)], ends, longest);
        mapLimb(clip, limb, skeleton, head->joints, false, true, mapping);
    }
}

// A many-legged body's mapping (after the root's entry): the legs on each side follow the
// performer's leg on that side and the other in turn, front to back (a wave gait: each leg
// half a cycle from its neighbours and from the leg across from it). Its other limbs turn
// from their drawn rest as the performer's head does (claws, antennae: those reaching towards
// the head) or the spine (a tail); the body turns only with the root.
void mapManyLegged(const MotionClip& clip, const MotionChains& chains,
                   const rig::Skeleton& skeleton, const BodyPlan& body, MotionMapping& mapping) {
    const std::vector<rig::Vec3> ends = rig::restBoneEnds(skeleton);
    const std::vector<double> longest = longestBones(skeleton);
    const MotionChain* left = chains.find(ChainKind::LeftLeg);
    const MotionChain* right = chains.find(ChainKind::RightLeg);
    for (size_t k = 0; k < body.leftLegs.size(); ++k)
        followLeg(clip, k % 2 == 0 ? left : right, skeleton, ends, longest, body, body.leftLegs[k],
                  mapping);
    for (size_t k = 0; k < body.rightLegs.size(); ++k)
        followLeg(clip, k % 2 == 0 ? right : left, skeleton, ends, longest, body, body.rightLegs[k],
                  mapping);
    const MotionChain* head = chains.find(ChainKind::Head);
    const MotionChain* spine = chains.find(ChainKind::Spine);
    std::vector<bool> leg(skeleton.joints.size(), false);
    for (const DrawnLeg& drawn : body.legs)
        leg[size_t(drawn.joints.front())] = true;
    for (const CharacterLimb& limb : findCharacterLimbs(skeleton)) {
        if (leg[size_t(limb.joints.front())])
            continue;
        const rig::Vec3 out = limb.tip - skeleton.joints[size_t(limb.joints.front())].position;
        const MotionChain* chain = out.dot(body.headDirection) > 0.0 ? head : spine;
        if (chain)
            mapLimb(clip, limb, skeleton, chain->joints, false, true, mapping);
    }
}

}  // namespace

const MappedJoint* MotionMapping::find(std::string_view joint) const {
    for (const MappedJoint& entry : joints)
        if (entry.joint == joint)
            return &entry;
    return nullptr;
}

bool isChainLike(const std::vector<CharacterLimb>& limbs) {
    return limbs.size() == 1 ||
           (limbs.size() == 2 &&
            angleBetween(limbs[0].directionDegrees, limbs[1].directionDegrees) > 120.0);
}

std::vector<CharacterLimb> findCharacterLimbs(const rig::Skeleton& skeleton) {
    const std::vector<rig::Vec3> ends = rig::restBoneEnds(skeleton);
    const std::vector<double> longest = longestBones(skeleton);
    std::vector<CharacterLimb> limbs;
    for (std::vector<int>& chain : rig::limbChains(skeleton))
        limbs.push_back(limbAlong(skeleton, std::move(chain), ends, longest));
    return limbs;
}

Result<MotionMapping> mapMotionToSkeleton(const MotionClip& original, const rig::Skeleton& skeleton,
                                          const MappingParams& params) {
    if (std::string problem = skeleton.validate(); !problem.empty())
        return fail(ErrorCode::InvalidParameter, "skeleton: " + problem);
    Result<MotionChains> found = findMotionChains(original);
    if (!found)
        return std::unexpected(found.error());
    const std::optional<MotionClip> standing = rebaseOnStandingFrame(original, *found);
    const MotionClip& clip = standing ? *standing : original;
    if (standing)
        found = findMotionChains(clip);
    if (!found)
        return std::unexpected(found.error());
    const MotionChains& chains = *found;
    auto planned = applyLegRoles(findBodyPlan(skeleton), skeleton, params.legRoles);
    if (!planned)
        return std::unexpected(planned.error());
    const BodyPlan& body = *planned;
    const std::vector<CharacterLimb> limbs = findCharacterLimbs(skeleton);
    MotionMapping mapping;
    mapping.legRoles = params.legRoles;
    if (limbs.empty())
        return mapping;
    // The root turns and moves with the hips (not a file's root joint on the ground below).
    mapping.joints.push_back({skeleton.joints[0].name,
                              clip.joints[size_t(findHipsJoint(clip, chains))].name, "", false,
                              false});

    if (body.kind == BodyPlanKind::Quadruped) {
        mapQuadruped(clip, chains, skeleton, body, mapping);
        return mapping;
    }
    if (body.kind == BodyPlanKind::ManyLegged) {
        mapManyLegged(clip, chains, skeleton, body, mapping);
        return mapping;
    }
    if (body.kind == BodyPlanKind::Object)
        return mapping;  // it stays on its base and sways with the stride (retargetMotion())
    const MotionChain* spine = chains.find(ChainKind::Spine);
    const MotionChain* head = chains.find(ChainKind::Head);
    if (isChainLike(limbs)) {
        // The spine above the hips and the head, as one chain.
        std::vector<int> body(spine->joints.begin() + 1, spine->joints.end());
        if (head)
            body.insert(body.end(), head->joints.begin(), head->joints.end());
        if (body.size() < 2)
            body = spine->joints;
        for (const CharacterLimb& limb : limbs)
            mapLimb(clip, limb, skeleton, body, false, true, mapping);
        return mapping;
    }

    // 1: the human templates, closest pair first.
    std::vector<Template> templates;
    auto addTemplate = [&](ChainKind kind, double degrees) {
        if (chains.find(kind))
            templates.push_back({kind, degrees});
    };
    addTemplate(ChainKind::Head, params.headDegrees);
    addTemplate(ChainKind::LeftArm, params.armDegrees);
    addTemplate(ChainKind::RightArm, 180.0 - params.armDegrees);
    addTemplate(ChainKind::LeftLeg, params.legDegrees);
    addTemplate(ChainKind::RightLeg, -180.0 - params.legDegrees);
    std::vector<int> assigned(limbs.size(), -1);  // template index per limb
    std::vector<bool> used(templates.size(), false);
    for (;;) {
        double best = params.maxAngleDegrees;
        int bestLimb = -1, bestTemplate = -1;
        for (size_t l = 0; l < limbs.size(); ++l) {
            if (assigned[l] >= 0)
                continue;
            for (size_t k = 0; k < templates.size(); ++k) {
                const double angle = angleBetween(limbs[l].directionDegrees, templates[k].degrees);
                if (!used[k] && angle <= best) {
                    best = angle;
                    bestLimb = int(l);
                    bestTemplate = int(k);
                }
            }
        }
        if (bestLimb < 0)
            break;
        assigned[size_t(bestLimb)] = bestTemplate;
        used[size_t(bestTemplate)] = true;
    }
    struct Follow {
        const MotionChain* chain = nullptr;
        bool mirrored = false;
        bool relative = false;
    };
    std::vector<Follow> follow(limbs.size());
    for (size_t l = 0; l < limbs.size(); ++l)
        if (assigned[l] >= 0)
            follow[l] = {chains.find(templates[size_t(assigned[l])].kind), false, false};
    // A clip without legs (an upper-body clip) leaves the drawing's legs at rest: an arm's
    // swing copied onto a leg is no motion anyone did.
    const bool clipHasLegs = chains.find(ChainKind::LeftLeg) || chains.find(ChainKind::RightLeg);
    std::vector<bool> keepAtRest(limbs.size(), false);
    for (size_t l = 0; l < limbs.size() && !clipHasLegs; ++l)
        for (const DrawnLeg& leg : body.legs)
            keepAtRest[l] =
                keepAtRest[l] ||
                std::ranges::find_first_of(limbs[l].joints, leg.joints) != limbs[l].joints.end();

    // 2: a tail.
    if (const MotionChain* tail = chains.find(ChainKind::Tail)) {
        int longest = -1;
        for (size_t l = 0; l < limbs.size(); ++l)
            if (!follow[l].chain && !keepAtRest[l] && limbs[l].directionDegrees < 0.0 &&
                (longest < 0 || limbs[l].length > limbs[size_t(longest)].length))
                longest = int(l);
        if (longest >= 0)
            follow[size_t(longest)] = {tail, false, true};
    }

    // 3: copies of the nearest chain, alternately mirrored.
    std::vector<int> copies(size_t(ChainKind::Other) + 1, 0);
    for (size_t l = 0; l < limbs.size(); ++l) {
        if (follow[l].chain || keepAtRest[l] || templates.empty())
            continue;
        size_t nearestTemplate = 0;
        for (size_t k = 1; k < templates.size(); ++k)
            if (angleBetween(limbs[l].directionDegrees, templates[k].degrees) <
                angleBetween(limbs[l].directionDegrees, templates[nearestTemplate].degrees))
                nearestTemplate = k;
        const ChainKind kind = templates[nearestTemplate].kind;
        const ChainKind mirror = otherSide(kind);
        const bool mirrored =
            mirror != kind && chains.find(mirror) && copies[size_t(kind)] % 2 == 0;
        ++copies[size_t(kind)];
        follow[l] = {mirrored ? chains.find(mirror) : chains.find(kind), mirrored, true};
    }
    for (size_t l = 0; l < limbs.size(); ++l)
        if (follow[l].chain)
            mapLimb(clip, limbs[l], skeleton, followedJoints(clip, *follow[l].chain, limbs[l]),
                    follow[l].mirrored, follow[l].relative, mapping);
    return mapping;
}

}  // namespace inkrig::anim
