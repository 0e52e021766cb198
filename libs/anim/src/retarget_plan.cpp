#include "retarget_plan.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "inkrig/anim/find_body_plan.h"
#include "inkrig/rig/pose.h"

namespace inkrig::anim::detail {

using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

// A turn about z taking the in-plane direction a to b; the shortest arc otherwise. Antiparallel
// directions in the plane turn about z, never out of it.
Quaterniond turnBetween(const Vector3d& a, const Vector3d& b, bool planar) {
    if (planar) {
        const double angle = std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x());
        return Quaterniond(Eigen::AngleAxisd(angle, Vector3d::UnitZ()));
    }
    return Quaterniond::FromTwoVectors(a, b);
}

bool isDescendant(const std::vector<int>& parents, int joint, int ancestor) {
    for (int j = parents[size_t(joint)]; j >= 0; j = parents[size_t(j)])
        if (j == ancestor)
            return true;
    return false;
}

}  // namespace

// The group of the chain a mocap joint is in; fingers and toes go with their arm or leg.
LimbGroup limbGroupOf(const MotionChains& chains, const std::vector<int>& parents, int joint) {
    for (int depth = 0; joint >= 0 && depth < 64; ++depth) {
        const MotionChain* owner = nullptr;
        for (const MotionChain& chain : chains.chains)
            if (std::find(chain.joints.begin(), chain.joints.end(), joint) != chain.joints.end())
                owner = &chain;
        if (!owner)
            return LimbGroup::Body;
        switch (owner->kind) {
            case ChainKind::LeftArm:
            case ChainKind::RightArm:
                return LimbGroup::Arms;
            case ChainKind::LeftLeg:
            case ChainKind::RightLeg:
                return LimbGroup::Legs;
            case ChainKind::Finger:
                joint = parents[size_t(owner->joints.front())];
                continue;
            default:
                return LimbGroup::Body;
        }
    }
    return LimbGroup::Body;
}

void motionPositions(const RetargetPlan& plan, const MotionClip& clip, size_t frame,
                     std::vector<Quaterniond>& rotations, std::vector<Vector3d>& positions) {
    const size_t n = clip.joints.size();
    rotations.resize(n);
    positions.resize(n);
    const Quaterniond* r = clip.rotations.data() + frame * n;
    const Vector3d* t = clip.translations.data() + frame * n;
    for (size_t j = 0; j < n; ++j) {
        const int parent = plan.motionParents[j];
        if (parent < 0) {
            rotations[j] = plan.root ? plan.root->rotations[frame] : r[j];
            positions[j] = plan.root ? plan.root->translations[frame] : t[j];
        } else {
            rotations[j] = rotations[size_t(parent)] * r[j];
            positions[j] = positions[size_t(parent)] + rotations[size_t(parent)] * t[j];
        }
    }
}

void motionPositionsBlock(const RetargetPlan& plan, const MotionClip& clip, size_t first,
                          size_t count, size_t stride, std::vector<Quaterniond>& rotations,
                          std::vector<Vector3d>& positions) {
    const size_t n = clip.joints.size();
    rotations.resize(n * stride);
    positions.resize(n * stride);
    // Frame by frame, reading the clip in order; the block's scratch stays in the cache.
    for (size_t b = 0; b < count; ++b) {
        const Quaterniond* r = clip.rotations.data() + (first + b) * n;
        const Vector3d* t = clip.translations.data() + (first + b) * n;
        for (size_t j = 0; j < n; ++j) {
            const int parent = plan.motionParents[j];
            if (parent < 0) {
                rotations[j * stride + b] = plan.root ? plan.root->rotations[first + b] : r[j];
                positions[j * stride + b] = plan.root ? plan.root->translations[first + b] : t[j];
                continue;
            }
            const Quaterniond& parentRotation = rotations[size_t(parent) * stride + b];
            positions[j * stride + b] =
                positions[size_t(parent) * stride + b] + parentRotation * t[j];
            if (plan.motionRotationNeeded[j])
                rotations[j * stride + b] = parentRotation * r[j];
        }
    }
}

Vector3d segmentDirection(const RetargetPlan& plan, const JointPlan& joint,
                          const std::vector<Vector3d>& positions, double* full) {
    Vector3d d = joint.toView * (positions[size_t(joint.end)] - positions[size_t(joint.start)]);
    if (joint.mirrored)
        d.x() = -d.x();
    if (full)
        *full = d.norm();
    if (plan.flatten)
        d.z() = 0.0;
    return d;
}

Quaterniond rootTurn(const RetargetPlan& plan, const Quaterniond& hipsWorld, const Vector3d* spine,
                     const Quaterniond& rootRest) {
    if (plan.topView && plan.flatten)
        return Quaterniond::Identity();
    const bool trunk = plan.trunkTopJoint >= 0 && spine && spine->squaredNorm() > 0.0;
    const Quaterniond toDrawing = plan.viewToDrawing * plan.toViewRotation[size_t(LimbGroup::Body)];
    Quaterniond turn = toDrawing * hipsWorld * toDrawing.conjugate();
    if (!plan.flatten) {
        if (trunk)  // the hips' turn, then the spine to where it is
            turn = Quaterniond::FromTwoVectors(toDrawing * (hipsWorld * plan.trunkRest),
                                               toDrawing * *spine) *
                   turn;
    } else {
        // The twist about the sketch normal.
        Quaterniond twist(turn.w(), 0.0, 0.0, turn.z());
        turn = twist.norm() > 1e-12 ? twist.normalized() : Quaterniond::Identity();
        if (trunk) {
            // What the viewer sees of the trunk is its spine's turn in the plane: the twist of
            // the 3D turn also counts a lean carried round by a turn about the vertical (a
            // performer turned sideways and leaning back would lean aside). The twist takes
            // over as the spine points at the viewer, as a bone's rest does.
            const Vector3d rest = toDrawing * plan.trunkRest, now = toDrawing * *spine;
            const double restFlat = std::hypot(rest.x(), rest.y());
            const double nowFlat = std::hypot(now.x(), now.y());
            const double weight =
                restFlat > 0.0 ? std::clamp((nowFlat / now.norm() - 0.5 * plan.flatThreshold) /
                                                (0.5 * plan.flatThreshold),
                                            0.0, 1.0)
                               : 0.0;
            // The turn from the rest line to the frame's, in the plane, by its half angle:
            // (|r||n| + r·n, r × n) normalised.
            Quaterniond seen(restFlat * nowFlat + rest.x() * now.x() + rest.y() * now.y(), 0.0, 0.0,
                             rest.x() * now.y() - rest.y() * now.x());
            if (weight > 0.0 && seen.norm() > 1e-12 * restFlat * nowFlat) {
                seen.normalize();
                turn = weight < 1.0 ? turn.slerp(weight, seen) : seen;
            }
        }
    }
    return (rootRest.conjugate() * turn * rootRest).normalized();
}

Result<RetargetPlan> planRetarget(const MotionClip& clip, const rig::Skeleton& skeleton,
                                  const MotionMapping& mapping, const RetargetParams& params,
                                  const GroupViews& views, const MotionChains* knownChains) {
    if (!(params.flatThreshold > 0.0 && params.flatThreshold < 1.0))
        return fail(ErrorCode::InvalidParameter, "the flat threshold must be in (0, 1)");
    if (std::string problem = skeleton.validate(); !problem.empty())
        return fail(ErrorCode::InvalidParameter, "skeleton: " + problem);
    // Finding the chains validates the clip; chains already found were found on a valid one.
    Result<MotionChains> chains =
        knownChains ? Result<MotionChains>(*knownChains) : findMotionChains(clip);
    if (!chains)
        return std::unexpected(chains.error());
    if (clip.frameCount() == 0)
        return fail(ErrorCode::EmptyInput, "the motion clip has no frames");

    RetargetPlan plan;
    plan.chains = std::move(*chains);
    plan.flatThreshold = params.flatThreshold;
    for (LimbGroup group : kLimbGroups) {
        // Side: a quarter turn about the sketch's up takes the performer's forward (+z, towards
        // the viewer) to +x and their left to −z (away from the viewer).
        Eigen::Matrix3d view = Eigen::Matrix3d::Identity();
        if (views[group] == SketchView::Side)
            view << 0, 0, 1, 0, 1, 0, -1, 0, 0;
        plan.toView[size_t(group)] = view * plan.chains.toSketch;
        plan.toViewRotation[size_t(group)] = Quaterniond(plan.toView[size_t(group)]).normalized();
    }
    plan.flatten = params.plane == RetargetPlane::Sketch;
    const BodyPlan body = findBodyPlan(skeleton);
    plan.baseJoint = body.kind == BodyPlanKind::Object ? body.baseJoint : -1;
    if (body.topView) {
        plan.topView = true;
        plan.heading = body.headDirection.normalized();
        const double heading = std::atan2(plan.heading.y(), plan.heading.x());
        plan.viewToDrawing =
            Quaterniond(Eigen::AngleAxisd(heading, Vector3d::UnitZ())) *
            Quaterniond(Eigen::AngleAxisd(0.5 * std::numbers::pi, Vector3d::UnitX()));
    }
    for (const MotionJoint& joint : clip.joints)
        plan.motionParents.push_back(joint.parent);

    std::unordered_map<std::string, int> motionIndex, characterIndex;
    for (size_t j = 0; j < clip.joints.size(); ++j)
        motionIndex.emplace(clip.joints[j].name, int(j));
    for (size_t j = 0; j < skeleton.joints.size(); ++j)
        characterIndex.emplace(skeleton.joints[j].name, int(j));

    const std::vector<Vector3d> rest = motionRestPositions(clip);
    plan.joints.resize(skeleton.joints.size());
    for (size_t j = 0; j < skeleton.joints.size(); ++j) {
        const rig::Joint& joint = skeleton.joints[j];
        JointPlan& p = plan.joints[j];
        p.restWorld = rig::normalizedOrIdentity(joint.orientation);
        p.restLocal = joint.parent < 0
                          ? p.restWorld
                          : plan.joints[size_t(joint.parent)].restWorld.conjugate() * p.restWorld;
        p.hinge = joint.parent >= 0 && joint.type == rig::JointType::Hinge;
        p.limits = joint.limits;
        if (!params.respectGuessedLimits && !joint.limitsSetByUser)
            p.limits = {-std::numbers::pi, std::numbers::pi, std::numbers::pi, std::numbers::pi};
        p.minTurn = Quaterniond(Eigen::AngleAxisd(p.limits.minAngle, Vector3d::UnitZ()));
        p.maxTurn = Quaterniond(Eigen::AngleAxisd(p.limits.maxAngle, Vector3d::UnitZ()));
        p.cosSwing = std::cos(p.limits.swing);
        p.cosHalfSwing = std::cos(0.5 * p.limits.swing);
        p.sinHalfSwing = std::sin(0.5 * p.limits.swing);
    }

    const std::vector<Vector3d> boneEnds = rig::restBoneEnds(skeleton);
    auto skip = [&](const MappedJoint& entry, const std::string& why) {
        ++plan.skipped;
        plan.notes.push_back(entry.joint + " → " + entry.motionJoint + ": " + why);
    };
    std::vector<bool> seen(skeleton.joints.size(), false);
    for (const MappedJoint& entry : mapping.joints) {
        const auto character = characterIndex.find(entry.joint);
        const auto start = motionIndex.find(entry.motionJoint);
        if (character == characterIndex.end()) {
            skip(entry, "the character has no such joint");
            continue;
        }
        if (start == motionIndex.end()) {
            skip(entry, "the motion has no such joint");
            continue;
        }
        const size_t j = size_t(character->second);
        if (seen[j]) {
            skip(entry, "the joint is mapped twice");
            continue;
        }
        if (skeleton.joints[j].parent < 0) {
            seen[j] = true;
            plan.rootMotionJoint = start->second;
            ++plan.mapped;
            continue;
        }
        const auto end = motionIndex.find(entry.motionEndJoint);
        if (end == motionIndex.end() ||
            !isDescendant(plan.motionParents, end->second, start->second)) {
            skip(entry, "\"" + entry.motionEndJoint + "\" is not a joint below it");
            continue;
        }
        JointPlan& p = plan.joints[j];
        p.start = start->second;
        p.end = end->second;
        p.mirrored = entry.mirrored;
        p.group = limbGroupOf(plan.chains, plan.motionParents, p.start);
        p.toView = plan.toView[size_t(p.group)];
        double full = 0.0;
        const Vector3d d = segmentDirection(plan, p, rest, &full);
        // A relative entry turns from the segment's rest direction, which must then show in
        // the sketch plane; an absolute one only needs the segment to have a length.
        if (!(full > 1e-9 * std::max(plan.chains.height, 1e-300)) ||
            (entry.relative && d.norm() < 0.5 * params.flatThreshold * full)) {
            p.start = p.end = -1;
            skip(entry, full > 0.0 ? "the segment points at the viewer at rest"
                                   : "the segment has no length at rest");
            continue;
        }
        p.restSegmentLength = full;
        Vector3d bone = p.restWorld * Vector3d::UnitX();
        if (plan.flatten)
            bone.z() = 0.0;
        if (bone.norm() < 1e-9) {
            p.start = p.end = -1;
            skip(entry, "the character bone points at the viewer");
            continue;
        }
        // Relative: the segment's rest direction goes to the bone's. Absolute: the bone's chord
        // (its joint to its end, which a curved bone's x axis, the tangent at the joint, can
        // miss by much: a head on a bent neck) goes where the segment points.
        Vector3d chord = boneEnds[j] - skeleton.joints[j].position;
        if (plan.flatten)
            chord.z() = 0.0;
        // In the plane turns commute, so aiming x at the target turned by the chord's angle
        // aims the chord at the target; in 3D the chord itself is aimed.
        if (entry.relative)
            p.align = turnBetween(d.normalized(), bone.normalized(), plan.flatten);
        else if (!(chord.norm() > 1e-9 * std::max(bone.norm(), 1.0)))
            p.align = Quaterniond::Identity();
        else if (plan.flatten)
            p.align = turnBetween(chord.normalized(), bone.normalized(), true);
        else
            p.aim = (p.restWorld.conjugate() * chord).normalized();
        p.alignCos = p.align.w() * p.align.w() - p.align.z() * p.align.z();
        p.alignSin = 2.0 * p.align.w() * p.align.z();
        seen[j] = true;
        ++plan.mapped;
    }

    // The root of an upright person turns as the performer's trunk does when no character
    // joint follows the performer's spine above the joint it follows. (A horizontal body does
    // not take the performer's lean: a person bending to jump is no animal rearing.)
    if (const MotionChain* spine = plan.chains.find(ChainKind::Spine);
        spine && body.kind == BodyPlanKind::Biped && plan.rootMotionJoint >= 0 &&
        spine->joints.back() != plan.rootMotionJoint &&
        isDescendant(plan.motionParents, spine->joints.back(), plan.rootMotionJoint)) {
        const Vector3d axis =
            rest[size_t(spine->joints.back())] - rest[size_t(plan.rootMotionJoint)];
        bool spineFollowed = false;
        for (const JointPlan& p : plan.joints)
            spineFollowed = spineFollowed || (p.start >= 0 && p.start != plan.rootMotionJoint &&
                                              std::find(spine->joints.begin(), spine->joints.end(),
                                                        p.start) != spine->joints.end());
        if (!spineFollowed && axis.norm() > 1e-9 * plan.chains.height) {
            plan.trunkTopJoint = spine->joints.back();
            plan.trunkRest = axis.normalized();
        }
    }

    plan.motionRotationNeeded.assign(clip.joints.size(), false);
    for (size_t j = 0; j < clip.joints.size(); ++j)
        if (plan.motionParents[j] >= 0)
            plan.motionRotationNeeded[size_t(plan.motionParents[j])] = true;
    if (plan.rootMotionJoint >= 0)
        plan.motionRotationNeeded[size_t(plan.rootMotionJoint)] = true;

    auto aboutZ = [](const Quaterniond& q) {
        return std::abs(q.x()) < 1e-12 && std::abs(q.y()) < 1e-12;
    };
    plan.planar = plan.flatten;
    for (const JointPlan& p : plan.joints)
        plan.planar = plan.planar && aboutZ(p.restLocal) && aboutZ(p.restWorld) && aboutZ(p.align);

    // Root motion scale: leg lengths, else heights.
    const std::vector<CharacterLimb> limbs = findCharacterLimbs(skeleton);
    plan.hipsJoint = findHipsJoint(clip, plan.chains);
    // (An object's limbs follow no chain: its stem sways, the rest keeps its shape.)
    for (const CharacterLimb& limb : limbs)
        if (plan.joints[size_t(limb.joints.front())].start < 0 && plan.baseJoint < 0)
            plan.notes.push_back(skeleton.joints[size_t(limb.joints.front())].name +
                                 ": stays at rest (the mapping gives it no chain of the clip)");
    for (const CharacterLimb& limb : limbs) {
        RetargetPlan::LimbDepth depth;
        const JointPlan& first = plan.joints[size_t(limb.joints.front())];
        if (first.start >= 0)
            for (const MotionChain& chain : plan.chains.chains)
                if (std::find(chain.joints.begin(), chain.joints.end(), first.start) !=
                    chain.joints.end()) {
                    depth.base = chain.joints[chain.limbStart];
                    depth.end = chain.joints.back();
                    depth.toView = first.toView;
                }
        plan.limbDepths.push_back(depth);
        plan.limbFirstJoints.push_back(limb.joints.front());
    }
    // Legs: the limbs whose first mapped joint follows a leg from its thigh (or its chain's
    // first joint), from that joint down, with the leg's contact joint. The root motion's scale
    // is the mean length of those that follow from their own first joint, unmirrored.
    double legSum = 0.0;
    int legs = 0;
    for (const CharacterLimb& limb : limbs) {
        const auto mapped = std::find_if(limb.joints.begin(), limb.joints.end(),
                                         [&](int j) { return plan.joints[size_t(j)].start >= 0; });
        if (mapped == limb.joints.end())
            continue;
        const JointPlan& first = plan.joints[size_t(*mapped)];
        for (ChainKind kind : {ChainKind::LeftLeg, ChainKind::RightLeg}) {
            const MotionChain* chain = plan.chains.find(kind);
            if (!chain || (chain->joints.front() != first.start &&
                           chain->joints[chain->limbStart] != first.start))
                continue;
            if (mapped == limb.joints.begin() && !first.mirrored) {
                legSum += limb.length;
                ++legs;
            }
            if (chain->contactJoint < 0)
                continue;
            RetargetPlan::Leg leg;
            leg.joints.assign(mapped, limb.joints.end());
            leg.contactJoint = chain->contactJoint;
            const int last = limb.joints.back();
            leg.tipLocal =
                rig::normalizedOrIdentity(skeleton.joints[size_t(last)].orientation).conjugate() *
                (boneEnds[size_t(last)] - skeleton.joints[size_t(last)].position);
            plan.legs.push_back(std::move(leg));
        }
    }
    if (plan.trunkTopJoint >= 0 && !plan.legs.empty()) {
        Vector3d sum = Vector3d::Zero();
        for (const RetargetPlan::Leg& leg : plan.legs)
            sum += skeleton.joints[size_t(leg.joints.front())].position;
        plan.hipPoint = sum / double(plan.legs.size());
    }
    if (legs > 0 && plan.chains.legLength > 0.0) {
        plan.characterLegLength = legSum / legs;
        plan.rootScale = plan.characterLegLength / plan.chains.legLength;
    } else if (plan.chains.height > 0.0) {
        double low = 1e300, high = -1e300;
        for (const rig::Joint& joint : skeleton.joints) {
            low = std::min(low, joint.position.y());
            high = std::max(high, joint.position.y());
        }
        for (const rig::Bone& bone : skeleton.bones)
            for (const rig::BoneFrame& frame : bone.frames) {
                low = std::min(low, frame.position.y());
                high = std::max(high, frame.position.y());
            }
        plan.rootScale = high > low ? (high - low) / plan.chains.height : 0.0;
    }
    if (!params.moveRoot || !std::isfinite(plan.rootScale))
        plan.rootScale = 0.0;
    double lowest = 1e300;
    for (const Vector3d& p : rest)
        lowest = std::min(lowest, p.dot(plan.chains.up));
    // The height of the joint the root follows (the hips), as the frames measure it.
    const size_t rootMotion = plan.rootMotionJoint >= 0 ? size_t(plan.rootMotionJoint) : 0;
    plan.restRootHeight = rest[rootMotion].dot(plan.chains.up) - lowest;
    return plan;
}

std::vector<std::vector<bool>> footDown(const RetargetPlan& plan,
                                        const std::vector<std::vector<Vector3d>>& feet,
                                        double framesPerSecond) {
    const Vector3d up = plan.chains.up;
    const double legLength = plan.chains.legLength;
    std::vector<std::vector<bool>> down(feet.size());
    for (size_t k = 0; k < feet.size(); ++k) {
        const std::vector<Vector3d>& foot = feet[k];
        double lowest = 1e300;
        for (const Vector3d& p : foot)
            lowest = std::min(lowest, p.dot(up));
        down[k].assign(foot.empty() ? 0 : foot.size() - 1, false);
        for (size_t f = 0; f + 1 < foot.size(); ++f) {
            Vector3d step = foot[f + 1] - foot[f];
            step -= step.dot(up) * up;
            const bool low =
                std::max(foot[f].dot(up), foot[f + 1].dot(up)) - lowest < 0.1 * legLength;
            down[k][f] = low && step.norm() * framesPerSecond < 0.5 * legLength;
        }
    }
    return down;
}

}  // namespace inkrig::anim::detail
