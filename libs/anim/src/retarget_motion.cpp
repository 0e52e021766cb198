#include "inkrig/anim/retarget_motion.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "chain_wave.h"
#include "foreshorten_joints.h"
#include "inkrig/anim/find_body_plan.h"
#include "inkrig/anim/layer_limbs_in_depth.h"
#include "inkrig/anim/plant_feet.h"
#include "inkrig/rig/pose.h"
#include "retarget_plan.h"

namespace inkrig::anim {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// The rotation that turns the joint's aim (x, or its chord: JointPlan::aim) onto the unit
// vector v, within the joint's limits, by rig::clampToLimits' rule: a hinge keeps its turn about
// z, clamped; a ball swings (no twist), its swing angle clamped to the cone. Half-angle
// quaternions throughout: no trigonometry.
Quaterniond jointRotation(const detail::JointPlan& joint, const Vector3d& v, bool& clamped) {
    clamped = false;
    const Vector3d& a = joint.aim;
    if (joint.hinge) {
        // The turn about z that takes a to (v.x, v.y): (1 + cos, sin) normalised is its half
        // angle; within (−π, π], its angle grows with z / w.
        const double n = std::sqrt(v.x() * v.x() + v.y() * v.y());
        if (n < 1e-12)
            return Quaterniond::Identity();
        const double c = a.x() * v.x() + a.y() * v.y(), s = a.x() * v.y() - a.y() * v.x();
        double w = 1.0 + c / n, z = s / n;
        if (w < 1e-12) {  // straight back: a half turn, past either limit
            clamped = true;
            return std::abs(joint.limits.maxAngle) >= std::abs(joint.limits.minAngle)
                       ? joint.maxTurn
                       : joint.minTurn;
        }
        const double norm = std::sqrt(w * w + z * z);
        w /= norm;
        z /= norm;
        if (z * joint.maxTurn.w() > w * joint.maxTurn.z()) {
            clamped = true;
            return joint.maxTurn;
        }
        if (z * joint.minTurn.w() < w * joint.minTurn.z()) {
            clamped = true;
            return joint.minTurn;
        }
        return Quaterniond(w, 0.0, 0.0, z);
    }
    // Swing about a × v.
    const Vector3d axis = a.cross(v);
    const double cosine = a.dot(v);
    if (cosine < joint.cosSwing) {
        clamped = true;
        const double s = axis.norm();  // only clamped swings
        if (s < 1e-12) {               // straight back: swing about z (or y, for an aim along z)
            const Vector3d about = std::abs(a.z()) < 0.9
                                       ? Vector3d(a.cross(Vector3d::UnitZ()).cross(a))
                                       : Vector3d::UnitY();
            const Vector3d u = about.normalized() * joint.sinHalfSwing;
            return Quaterniond(joint.cosHalfSwing, u.x(), u.y(), u.z());
        }
        const Vector3d u = axis * (joint.sinHalfSwing / s);
        return Quaterniond(joint.cosHalfSwing, u.x(), u.y(), u.z());
    }
    const Quaterniond q(1.0 + cosine, axis.x(), axis.y(), axis.z());
    return q.coeffs().squaredNorm() > 1e-24 ? q.normalized() : Quaterniond::Identity();
}

// A turn about z as the unit complex number cos(θ/2) + i sin(θ/2): the quaternion's w and z.
struct Half {
    double w = 1.0, z = 0.0;
};

Half times(Half a, Half b) {
    return {a.w * b.w - a.z * b.z, a.w * b.z + a.z * b.w};
}

// jointRotation() for a vector (vx, vy) of length `length` > 0 in the joint's xy plane: a
// turn about z, as a Half.
Half planarRotation(const detail::JointPlan& joint, double vx, double vy, double length,
                    bool& clamped) {
    clamped = false;
    double w = length + vx, z = vy;
    if (w < 1e-12 * length) {  // straight back: a half turn, past any limit below π
        if (joint.hinge) {
            clamped = true;
            const Quaterniond& limit =
                std::abs(joint.limits.maxAngle) >= std::abs(joint.limits.minAngle) ? joint.maxTurn
                                                                                   : joint.minTurn;
            return {limit.w(), limit.z()};
        }
        if (joint.cosSwing > -1.0) {
            clamped = true;
            return {joint.cosHalfSwing, joint.sinHalfSwing};
        }
        return {0.0, 1.0};
    }
    const double inverse = 1.0 / std::sqrt(w * w + z * z);
    w *= inverse;
    z *= inverse;
    if (joint.hinge) {
        if (z * joint.maxTurn.w() > w * joint.maxTurn.z()) {
            clamped = true;
            return {joint.maxTurn.w(), joint.maxTurn.z()};
        }
        if (z * joint.minTurn.w() < w * joint.minTurn.z()) {
            clamped = true;
            return {joint.minTurn.w(), joint.minTurn.z()};
        }
    } else if (vx < joint.cosSwing * length) {
        clamped = true;
        return {joint.cosHalfSwing, z >= 0.0 ? joint.sinHalfSwing : -joint.sinHalfSwing};
    }
    return {w, z};
}

// The slerp from the identity to the unit turn r by `weight` in [0, 1] (as Eigen's, on the
// shorter arc), for a turn about z: the turn by weight · its angle.
Half planarBlend(Half r, double weight) {
    const double angle = weight * std::atan2(std::abs(r.z), std::abs(r.w));
    const double s = std::sin(angle);
    return {std::cos(angle), r.z * r.w < 0.0 ? -s : s};
}

// Frames are retargeted in blocks, joint by joint within a block: a frame's joints wait on
// their parents, but the frames of a block are independent of each other.
constexpr size_t kBlock = 16;

// What a block of frames shares: the mocap's world rotations and positions (joint j of frame
// first + b at [j · kBlock + b]), and where the keys go.
struct Block {
    size_t first = 0, count = 0;
    double framesPerSecond = 30.0;
    const std::vector<Quaterniond>* motionRotations = nullptr;
    const std::vector<Vector3d>* positions = nullptr;
    std::vector<std::vector<RotationKey>>* keys = nullptr;

    const Vector3d& position(int joint, size_t b) const {
        return (*positions)[size_t(joint) * kBlock + b];
    }
    const Quaterniond& motionRotation(int joint, size_t b) const {
        return (*motionRotations)[size_t(joint) * kBlock + b];
    }
    double time(size_t b) const { return double(first + b) / framesPerSecond; }
    // The character root's turn (detail::rootTurn()).
    Quaterniond rootTurn(const detail::RetargetPlan& plan, size_t b,
                         const Quaterniond& rootRest) const {
        const int hips = plan.rootMotionJoint;
        if (plan.trunkTopJoint < 0)
            return detail::rootTurn(plan, motionRotation(hips, b), nullptr, rootRest);
        const Vector3d spine = position(plan.trunkTopJoint, b) - position(hips, b);
        return detail::rootTurn(plan, motionRotation(hips, b), &spine, rootRest);
    }
};

// A block of a planar plan (RetargetPlan::planar): the same steps as retargetBlock(), with
// every rotation a turn about z. `posed`: each joint's posed frame, joint j of frame b at
// [j · kBlock + b].
void retargetPlanarBlock(const detail::RetargetPlan& plan, const rig::Skeleton& skeleton,
                         const RetargetParams& params, const Block& block, std::vector<Half>& posed,
                         RetargetTally& tally) {
    const double blendStart = 0.5 * params.flatThreshold, blendWidth = 0.5 * params.flatThreshold;
    const double fullWeight2 = params.flatThreshold * params.flatThreshold;
    for (size_t j = 0; j < plan.joints.size(); ++j) {
        const detail::JointPlan& p = plan.joints[j];
        const int parent = skeleton.joints[j].parent;
        Half* out = posed.data() + j * kBlock;
        const Half* parentPosed = parent < 0 ? nullptr : posed.data() + size_t(parent) * kBlock;
        std::vector<RotationKey>& keys = (*block.keys)[j];
        for (size_t b = 0; b < block.count; ++b) {
            Half rotation;
            if (parent < 0) {
                if (plan.rootMotionJoint >= 0) {
                    const Quaterniond turn = block.rootTurn(plan, b, p.restWorld);
                    rotation = {turn.w(), turn.z()};
                }
                out[b] = times({p.restWorld.w(), p.restWorld.z()}, rotation);
            } else {
                const Half frame = times(parentPosed[b], {p.restLocal.w(), p.restLocal.z()});
                if (p.start >= 0) {
                    // The segment in the sketch frame; its flattened part decides the weight,
                    // with no square root unless the bone points at the viewer.
                    Vector3d d = p.toView * (block.position(p.end, b) - block.position(p.start, b));
                    if (p.mirrored)
                        d.x() = -d.x();
                    const double full2 = d.squaredNorm(), length2 = d.x() * d.x() + d.y() * d.y();
                    double weight = 1.0;
                    if (!(length2 >= fullWeight2 * full2))
                        weight =
                            full2 > 0.0
                                ? std::clamp((std::sqrt(length2 / full2) - blendStart) / blendWidth,
                                             0.0, 1.0)
                                : 0.0;
                    if (weight > 0.0) {
                        // The target, not normalised (its length's root is off the chain).
                        const double length = std::sqrt(length2);
                        const double tx = p.alignCos * d.x() - p.alignSin * d.y();
                        const double ty = p.alignSin * d.x() + p.alignCos * d.y();
                        // Full-angle cosine and sine of the frame, to carry the target into it.
                        const double fc = frame.w * frame.w - frame.z * frame.z;
                        const double fs = 2.0 * frame.w * frame.z;
                        bool clamped = false;
                        rotation = planarRotation(p, fc * tx + fs * ty, -fs * tx + fc * ty, length,
                                                  clamped);
                        tally.clampedSamples += clamped;
                        if (weight < 1.0)
                            rotation = planarBlend(rotation, weight);
                    }
                    tally.heldSamples += weight < 1.0;
                }
                out[b] = times(frame, rotation);
            }
            Quaterniond key(rotation.w, 0.0, 0.0, rotation.z);
            if (!key.coeffs().allFinite())
                key = Quaterniond::Identity();
            keys.push_back({block.time(b), key, Interpolation::Linear});
        }
    }
}

// A block of frames of any plan, from the root down (retargetMotion()'s method).
void retargetBlock(const detail::RetargetPlan& plan, const rig::Skeleton& skeleton,
                   const RetargetParams& params, const Block& block,
                   std::vector<Quaterniond>& posed, RetargetTally& tally) {
    const double blendStart = 0.5 * params.flatThreshold, blendWidth = 0.5 * params.flatThreshold;
    for (size_t j = 0; j < plan.joints.size(); ++j) {
        const detail::JointPlan& p = plan.joints[j];
        const int parent = skeleton.joints[j].parent;
        Quaterniond* out = posed.data() + j * kBlock;
        const Quaterniond* parentPosed =
            parent < 0 ? nullptr : posed.data() + size_t(parent) * kBlock;
        std::vector<RotationKey>& keys = (*block.keys)[j];
        for (size_t b = 0; b < block.count; ++b) {
            Quaterniond rotation = Quaterniond::Identity();
            if (parent < 0) {
                if (plan.rootMotionJoint >= 0)
                    rotation = block.rootTurn(plan, b, p.restWorld);
                out[b] = p.restWorld * rotation;
            } else {
                const Quaterniond frame = parentPosed[b] * p.restLocal;
                if (p.start >= 0) {
                    // detail::segmentDirection(), on the block's positions.
                    Vector3d d = p.toView * (block.position(p.end, b) - block.position(p.start, b));
                    if (p.mirrored)
                        d.x() = -d.x();
                    const double full = d.norm();
                    if (plan.flatten)
                        d.z() = 0.0;
                    const double length = plan.flatten ? d.norm() : full;
                    // Unflattened, length / full is exactly 1 (unless full overflowed) and
                    // (1 − blendStart) / blendWidth ≥ 1: full weight, without the divisions.
                    double weight = full > 0.0 ? 1.0 : 0.0;
                    if (plan.flatten || !std::isfinite(full))
                        weight = full > 0.0 ? std::clamp((length / full - blendStart) / blendWidth,
                                                         0.0, 1.0)
                                            : 0.0;
                    if (weight > 0.0) {
                        const Vector3d local = frame.conjugate() * (p.align * (d / length));
                        bool clamped = false;
                        rotation = jointRotation(p, local, clamped);
                        tally.clampedSamples += clamped;
                        if (weight < 1.0)
                            rotation = Quaterniond::Identity().slerp(weight, rotation);
                    }
                    tally.heldSamples += weight < 1.0;
                }
                out[b] = frame * rotation;
            }
            if (!rotation.coeffs().allFinite())
                rotation = Quaterniond::Identity();
            keys.push_back({block.time(b), rotation, Interpolation::Linear});
        }
    }
}

}  // namespace

Result<RetargetResult> retargetMotion(const MotionClip& original, const rig::Skeleton& skeleton,
                                      const MotionMapping& mapping, const RetargetParams& params) {
    const detail::PreparedMotion prepared = detail::prepareMotion(original, params, mapping.views);
    const MotionClip& clip = prepared.standing ? *prepared.standing : original;
    Result<detail::RetargetPlan> planned =
        detail::planPreparedRetarget(original, prepared, skeleton, mapping, params);
    if (!planned)
        return std::unexpected(planned.error());
    const detail::RetargetPlan& plan = *planned;
    const size_t frames = clip.frameCount();
    const size_t joints = skeleton.joints.size();

    RetargetResult result;
    RetargetTally& tally = result.tally;
    tally.frames = frames;
    tally.mappedJoints = plan.mapped;
    tally.unmappedJoints = joints - plan.mapped;
    tally.skippedEntries = plan.skipped;
    tally.notes = plan.notes;
    tally.rootScale = plan.rootScale;
    tally.views = prepared.views;
    tally.viewChoice = prepared.choice;

    const double fps = clip.framesPerSecond;
    result.clip = Clip::forJoints(joints, fps, double(frames - 1) / fps);
    std::vector<std::vector<RotationKey>> keys(joints);
    for (auto& track : keys)
        track.reserve(frames);
    std::vector<Vector3d> rootPositions(frames);
    double ground = 1e300;

    // Sketch plane: limbs pass in front of or behind the body, by the performer's depths.
    // Not for a body drawn from above: its legs reach out beside the body, not across it, and
    // out of the plane is up or down there (a leg turned to pass the body would stand up).
    const bool layer =
        plan.flatten && params.layerLimbs && plan.chains.height > 0.0 && !plan.topView;
    std::vector<std::vector<double>> depths(layer ? plan.limbDepths.size() : 0,
                                            std::vector<double>(frames, 0.0));
    // With it, the joints of an arm below its first (elbows, wrists) that flattening folds back
    // over their parent keep the performer's angle out of the plane (the first joint's is the
    // layering's): a forearm held up in front of the chest is foreshortened as in the view
    // instead of lying on the upper arm, in the body.
    std::vector<int> foreshortened;
    if (layer) {
        const std::vector<CharacterLimb> limbs = findCharacterLimbs(skeleton);
        for (const CharacterLimb& limb : limbs) {
            if (plan.joints[size_t(limb.joints.front())].group != LimbGroup::Arms)
                continue;
            for (size_t k = 1; k < limb.joints.size(); ++k) {
                const rig::Joint& joint = skeleton.joints[size_t(limb.joints[k])];
                const bool keepsAxis = joint.type == rig::JointType::Hinge &&
                                       (joint.limitsSetByUser || params.respectGuessedLimits);
                if (plan.joints[size_t(limb.joints[k])].start >= 0 && !keepsAxis)
                    foreshortened.push_back(limb.joints[k]);
            }
        }
    }
    std::vector<std::vector<double>> sines(foreshortened.size(), std::vector<double>(frames, 0.0));
    // A planar plan's posed frames tell where an arm folds past a right angle; only those
    // frames are foreshortened (a walk's never are).
    std::vector<bool> folding(plan.planar && !foreshortened.empty() ? frames : 0, false);
    std::vector<std::array<double, 2>> chords2;
    if (!folding.empty())
        for (const Vector3d& c : detail::restChords(skeleton))
            chords2.push_back({c.x(), c.y()});
    std::vector<Quaterniond> motionRotations;
    std::vector<Vector3d> positions;
    std::vector<Quaterniond> posed(plan.planar ? 0 : joints * kBlock);
    std::vector<Half> planar(plan.planar ? joints * kBlock : 0);
    const Vector3d up = plan.chains.up;
    const bool plant = params.plantFeet && !plan.legs.empty();
    std::vector<std::vector<Vector3d>> feet(plant ? plan.legs.size() : 0,
                                            std::vector<Vector3d>(frames));
    const size_t motionJoints = clip.joints.size();
    Block block;
    block.framesPerSecond = fps;
    block.motionRotations = &motionRotations;
    block.positions = &positions;
    block.keys = &keys;
    for (size_t first = 0; first < frames; first += kBlock) {
        block.first = first;
        block.count = std::min(kBlock, frames - first);
        detail::motionPositionsBlock(plan, clip, first, block.count, kBlock, motionRotations,
                                     positions);
        for (size_t m = 0; m < motionJoints; ++m)
            for (size_t b = 0; b < block.count; ++b)
                ground = std::min(ground, positions[m * kBlock + b].dot(up));
        for (size_t b = 0; b < block.count; ++b)
            rootPositions[first + b] = plan.rootMotionJoint >= 0
                                           ? block.position(plan.rootMotionJoint, b)
                                           : Vector3d::Zero();
        for (size_t k = 0; k < feet.size(); ++k)
            for (size_t b = 0; b < block.count; ++b)
                feet[k][first + b] = block.position(plan.legs[k].contactJoint, b);
        if (plan.planar)
            retargetPlanarBlock(plan, skeleton, params, block, planar, tally);
        else
            retargetBlock(plan, skeleton, params, block, posed, tally);
        if (!folding.empty())
            for (const int j : foreshortened) {
                const int parent = skeleton.joints[size_t(j)].parent;
                for (size_t b = 0; b < block.count; ++b) {
                    // The chords in the plane: each rest chord turned by its joint's full angle.
                    auto chordOf = [&](int joint) {
                        const Half h = planar[size_t(joint) * kBlock + b];
                        const double c = h.w * h.w - h.z * h.z, s = 2.0 * h.w * h.z;
                        const auto& r = chords2[size_t(joint)];
                        return std::array<double, 2>{c * r[0] - s * r[1], s * r[0] + c * r[1]};
                    };
                    const auto a = chordOf(j), p = chordOf(parent);
                    if (a[0] * p[0] + a[1] * p[1] < 0.0)
                        folding[first + b] = true;
                }
            }
        for (size_t i = 0; i < foreshortened.size(); ++i) {
            const detail::JointPlan& p = plan.joints[size_t(foreshortened[i])];
            for (size_t b = 0; b < block.count; ++b) {
                if (!folding.empty() && !folding[first + b])
                    continue;
                const Vector3d d =
                    p.toView * (block.position(p.end, b) - block.position(p.start, b));
                const double full = d.norm();
                sines[i][first + b] = full > 0.0 ? d.z() / full : 0.0;
            }
        }
        if (layer)
            for (size_t l = 0; l < plan.limbDepths.size(); ++l) {
                const detail::RetargetPlan::LimbDepth& limb = plan.limbDepths[l];
                if (limb.base < 0)
                    continue;
                for (size_t b = 0; b < block.count; ++b) {
                    const Vector3d middle =
                        0.5 * (block.position(limb.base, b) + block.position(limb.end, b));
                    // In heights of the performer, so that the file's units do not matter.
                    depths[l][first + b] =
                        (limb.toView * (middle - block.position(plan.hipsJoint, b))).z() /
                        plan.chains.height;
                }
            }
    }
    // A chain-like drawing (a snake, a worm) has no limbs to take the performer's: their
    // stride runs down it as a travelling wave.
    // An object on a base sways on it the same way, from the root's end of its stem.
    if (const std::vector<CharacterLimb> limbs = findCharacterLimbs(skeleton);
        isChainLike(limbs) || plan.baseJoint > 0) {
        const detail::Stride stride = detail::performerStride(plan, clip);
        std::vector<bool> limits(joints);
        for (size_t j = 0; j < joints; ++j)
            limits[j] = skeleton.joints[j].limitsSetByUser || params.respectGuessedLimits;
        tally.wavedJoints = plan.baseJoint > 0
                                ? detail::swayOnBase(skeleton, plan.baseJoint, stride, limits, keys)
                                : detail::waveAlongChain(skeleton, limbs, stride, limits, keys);
        if (tally.wavedJoints > 0)
            tally.wavePeriodSeconds = stride.periodFrames / fps;
        else if (!(stride.periodFrames > 0.0))
            tally.notes.push_back(std::string(plan.baseJoint > 0 ? "the object" : "the chain") +
                                  " stays as drawn: the clip has no stride (no two legs swinging "
                                  "in turn) to sway it");
    }
    if (layer) {
        // Before the layering, which then sees the forearms where they are.
        tally.foreshortenedSamples =
            detail::foreshortenJoints(skeleton, plan, foreshortened, sines, folding, keys);
        LayerParams layering;
        layering.keepHinges = params.respectGuessedLimits;
        for (int first : plan.limbFirstJoints)
            layering.spreading.push_back(plan.joints[size_t(first)].group == LimbGroup::Arms);
        const LayerTally layered = layerLimbsInDepth(skeleton, keys, depths, fps, layering);
        tally.layeredSamples = layered.tiltedSamples;
        tally.maxLayerTiltDegrees = layered.maxTiltDegrees;
    }

    // The root: horizontally from frame 0, vertically from the rest height above the ground.
    // A body drawn from above has the ground in the drawing's plane: the side view's forward
    // (+x) goes where its head points, up (+y) towards the viewer, the side (+z) across.
    const Vector3d& heading = plan.heading;
    std::vector<Vector3d> moves(frames, Vector3d::Zero());
    const Vector3d origin = rootPositions.front();
    for (size_t f = 0; f < frames; ++f) {
        Vector3d move = Vector3d::Zero();
        if (plan.rootMotionJoint >= 0) {
            Vector3d delta = rootPositions[f] - origin;
            delta -= delta.dot(up) * up;
            delta += (rootPositions[f].dot(up) - ground - plan.restRootHeight) * up;
            move = plan.rootScale * (plan.toView[size_t(LimbGroup::Legs)] * delta);
            if (plan.topView)
                move = move.x() * heading + move.y() * Vector3d::UnitZ() +
                       move.z() * Vector3d(heading.y(), -heading.x(), 0.0);
            if (plan.flatten)
                move.z() = 0.0;
            if (!move.allFinite())
                move = Vector3d::Zero();
        }
        moves[f] = move;
    }
    // The body turns about its hips: the root moves as far as its turn about itself would
    // swing them (unless it is to stay where it is drawn).
    if (plan.hipPoint && params.moveRoot) {
        const Quaterniond rootRest = rig::normalizedOrIdentity(skeleton.joints[0].orientation);
        const Vector3d arm = *plan.hipPoint - skeleton.joints[0].position;
        for (size_t f = 0; f < frames; ++f) {
            const Vector3d turned = rootRest * (keys[0][f].value * (rootRest.conjugate() * arm));
            moves[f] += arm - turned;
            if (plan.flatten)
                moves[f].z() = 0.0;
        }
    }

    // Feet on the ground: held where they are put down while the performer's foot is down (for
    // a body drawn from above, on the drawing's plane, up being +z).
    if (plant) {
        const std::vector<std::vector<bool>> pairs = detail::footDown(plan, feet, fps);
        std::vector<PlantedLeg> legs(plan.legs.size());
        for (size_t k = 0; k < legs.size(); ++k) {
            legs[k].joints = plan.legs[k].joints;
            legs[k].tipLocal = plan.legs[k].tipLocal;
            // A frame is down when either frame pair it is in is.
            legs[k].down.assign(frames, false);
            for (size_t f = 0; f < pairs[k].size(); ++f)
                if (pairs[k][f])
                    legs[k].down[f] = legs[k].down[f + 1] = true;
        }
        PlantParams planting;
        planting.respectGuessedLimits = params.respectGuessedLimits;
        planting.holdDepthFarthest = layer;
        if (plan.topView)
            planting.up = Vector3d::UnitZ();
        // As the layering turns them; drawn from above, so that a leg can put its foot down
        // below the body within its reach.
        planting.tiltHinges = layer || plan.topView;
        const PlantTally planted = plantFeet(skeleton, keys, moves, legs, fps, planting);
        tally.plantedSamples = planted.heldSamples;
        tally.unreachedSamples = planted.shortSamples;
        tally.footfalls = planted.contacts;
    }

    // An object stands where it is drawn, on its base.
    if (plan.baseJoint > 0) {
        detail::holdBase(skeleton, plan.baseJoint, keys, moves);
        tally.heldBase = true;
    }

    for (size_t j = 0; j < joints; ++j)
        result.clip.rotations[j].assign(std::move(keys[j]));
    std::vector<TranslationKey> translations;
    translations.reserve(frames);
    for (size_t f = 0; f < frames; ++f)
        translations.push_back({double(f) / fps, moves[f], Interpolation::Linear});
    result.clip.rootTranslation.assign(std::move(translations));
    return result;
}

}  // namespace inkrig::anim
