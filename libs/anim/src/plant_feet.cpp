#include "inkrig/anim/plant_feet.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "inkrig/rig/pose.h"

namespace inkrig::anim {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// A leg and the joints above it, as plantFeet() poses them: the path from the root to the
// leg's last joint, each joint's rest rotation against its parent and its offset in the
// parent's rest frame.
struct Chain {
    std::vector<int> path;  // root first; the leg's joints are the last `legJoints`
    size_t legJoints = 0;
    std::vector<Quaterniond> restLocal;
    std::vector<Vector3d> offset;  // path[0]: its rest position
    Vector3d tipLocal = Vector3d::Zero();
    // Per leg joint: whether its limits hold, and whether it turns about its own axis only.
    std::vector<bool> limited, onAxis;
};

// A chain posed at the frames asked for: world rotations and positions along the path (path
// joint i of frame f at [f · path size + i]), and the tip.
struct Posed {
    size_t joints = 0;
    std::vector<Quaterniond> rotations;
    std::vector<Vector3d> positions, tips;
};

// One frame of a Posed.
struct PosedFrame {
    const Quaterniond* rotation;
    const Vector3d* position;
    const Vector3d& tip;
};

Posed pose(const Chain& c, const std::vector<std::vector<RotationKey>>& keys,
           const std::vector<Vector3d>& rootTranslations, const std::vector<bool>& wanted) {
    const size_t n = c.path.size(), frames = rootTranslations.size();
    Posed out;
    out.joints = n;
    out.rotations.resize(n * frames);
    out.positions.resize(n * frames);
    out.tips.resize(frames);
    for (size_t f = 0; f < frames; ++f) {
        if (!wanted[f])
            continue;
        Quaterniond* rotation = out.rotations.data() + f * n;
        Vector3d* position = out.positions.data() + f * n;
        // The keys are unit (as retargeting makes them).
        rotation[0] = c.restLocal[0] * keys[size_t(c.path[0])][f].value;
        position[0] = c.offset[0] + rootTranslations[f];
        for (size_t i = 1; i < n; ++i) {
            rotation[i] = rotation[i - 1] * (c.restLocal[i] * keys[size_t(c.path[i])][f].value);
            position[i] = position[i - 1] + rotation[i - 1] * c.offset[i];
        }
        out.tips[f] = position[n - 1] + rotation[n - 1] * c.tipLocal;
    }
    return out;
}

// The angle about the unit axis n that turns a onto b, both taken in the plane across n.
double angleAbout(const Vector3d& n, const Vector3d& a, const Vector3d& b) {
    const Vector3d pa = a - a.dot(n) * n, pb = b - b.dot(n) * n;
    return std::atan2(n.dot(pa.cross(pb)), pa.dot(pb));
}

// key · (a turn by `angle` about the world axis n, as seen from a joint whose world rotation is
// `world`): the joint then turns about n in the world.
Quaterniond turnedKey(const Quaterniond& key, const Quaterniond& world, const Vector3d& n,
                      double angle) {
    const Vector3d local = (world.conjugate() * n).normalized();
    return (key * Quaterniond(Eigen::AngleAxisd(angle, local))).normalized();
}

// Leg joint i's new key as its joint allows it: about its axis only (its turn about z) and
// within its limits when they hold. True when the key had to move.
bool settle(const Chain& c, size_t i, const rig::Joint& joint, Quaterniond& key) {
    const Quaterniond before = key;
    if (c.onAxis[i]) {
        const double norm = std::hypot(key.w(), key.z());
        key = norm > 1e-12 ? Quaterniond(key.w() / norm, 0.0, 0.0, key.z() / norm)
                           : Quaterniond::Identity();
    }
    if (c.limited[i])
        key = rig::clampJointToLimits(joint, key);
    return std::abs(before.dot(key)) < 1.0 - 1e-12;
}

// The weight of a contact's correction at frame f: 1 within [first, last], fading with a
// smoothstep to 0 at `blend` frames outside it.
double contactWeight(size_t f, size_t first, size_t last, size_t blend) {
    if (f >= first && f <= last)
        return 1.0;
    const size_t away = f < first ? first - f : f - last;
    if (away > blend || blend == 0)
        return 0.0;
    const double t = 1.0 - double(away) / double(blend + 1);
    return t * t * (3.0 - 2.0 * t);
}

// Where a contact holds its foot so that the leg can reach it at every frame of the contact:
// `hold` moved along the ground (across `up`) towards the leg's anchors, the points the foot's
// place must stay within `reach` of (the hip, or the hip shifted by the foot's offset below the
// end of a two-bone leg). A one-joint leg reaches any point within its length along the ground
// (it lifts or lowers the foot for the rest: `alongGround`); a two-bone one in 3D. A body that
// travels a stride over a contact would otherwise stretch the leg at the contact's ends and drag
// the foot (a leg drawn reaching out sideways, as seen from above, most of all). `keepDepth`:
// the hold keeps its depth (model z), where layering put a leg out of the plane to pass the
// other (pulled back into the plane, the legs would run into each other).
Vector3d withinReach(Vector3d hold, const std::vector<Vector3d>& anchors, double reach,
                     bool alongGround, const Vector3d& up, bool keepDepth) {
    // A leg that reaches its place exactly (a straight leg at rest) is left as it is.
    const double allowed = reach * (1.0 - 1e-6);
    for (int pass = 0; pass < 8; ++pass) {
        double worst = reach * (1.0 + 1e-6);
        const Vector3d* far = nullptr;
        for (const Vector3d& a : anchors) {
            const Vector3d d = hold - a;
            const double distance = alongGround ? (d - d.dot(up) * up).norm() : d.norm();
            if (distance > worst) {
                worst = distance;
                far = &a;
            }
        }
        if (far == nullptr)
            break;
        const Vector3d d = hold - *far;
        // The part of the offset along the ground the hold may change (not its depth when it
        // is kept), and the distance the rest leaves: the kept depth, and the height for a leg
        // that reaches in 3D.
        const Vector3d ground = d - d.dot(up) * up;
        Vector3d moved = ground;
        if (keepDepth)
            moved.z() = 0.0;
        const double height = alongGround ? 0.0 : d.dot(up);
        const double fixed2 = (ground - moved).squaredNorm() + height * height;
        const double m = moved.norm();
        if (!(fixed2 < allowed * allowed) || !(m > 0.0))
            break;  // too far above, below or out of the plane: no place along the ground
        const double wanted = std::sqrt(allowed * allowed - fixed2) * (1.0 - 1e-6);
        if (!(wanted < m))
            break;
        hold -= moved * (1.0 - wanted / m);
    }
    return hold;
}

// The chain of a leg that fits the skeleton: the root down to the leg's last joint.
Chain chainOf(const rig::Skeleton& skeleton, const PlantedLeg& leg, const PlantParams& params) {
    Chain c;
    for (int j = skeleton.joints[size_t(leg.joints.front())].parent; j >= 0;
         j = skeleton.joints[size_t(j)].parent)
        c.path.push_back(j);
    std::reverse(c.path.begin(), c.path.end());
    c.path.insert(c.path.end(), leg.joints.begin(), leg.joints.end());
    c.legJoints = leg.joints.size();
    for (size_t i = 0; i < c.path.size(); ++i) {
        const rig::Joint& joint = skeleton.joints[size_t(c.path[i])];
        const Quaterniond world = rig::normalizedOrIdentity(joint.orientation);
        if (i == 0) {
            c.restLocal.push_back(world);
            c.offset.push_back(joint.position);
        } else {
            const rig::Joint& parent = skeleton.joints[size_t(c.path[i - 1])];
            const Quaterniond parentWorld = rig::normalizedOrIdentity(parent.orientation);
            c.restLocal.push_back(parentWorld.conjugate() * world);
            c.offset.push_back(parentWorld.conjugate() * (joint.position - parent.position));
        }
    }
    c.tipLocal = leg.tipLocal;
    for (int j : leg.joints) {
        const rig::Joint& joint = skeleton.joints[size_t(j)];
        const bool holds = joint.limitsSetByUser || params.respectGuessedLimits;
        c.limited.push_back(holds);
        c.onAxis.push_back(joint.type == rig::JointType::Hinge && (holds || !params.tiltHinges));
    }
    return c;
}

}  // namespace

PlantTally plantFeet(const rig::Skeleton& skeleton, std::vector<std::vector<RotationKey>>& keys,
                     const std::vector<Vector3d>& rootTranslations,
                     const std::vector<PlantedLeg>& legs, double framesPerSecond,
                     const PlantParams& params) {
    PlantTally tally;
    const size_t joints = skeleton.joints.size();
    if (keys.size() != joints || keys.empty() || !(framesPerSecond > 0.0))
        return tally;
    const size_t frames = keys.front().size();
    for (const auto& track : keys)
        if (track.size() != frames)
            return tally;
    if (rootTranslations.size() != frames || frames == 0)
        return tally;
    const size_t blend = size_t(std::lround(std::max(params.blendSeconds, 0.0) * framesPerSecond));
    const Vector3d up = params.up.norm() > 0.0 ? params.up.normalized() : Vector3d::UnitY();

    for (const PlantedLeg& leg : legs) {
        if (leg.joints.empty() || leg.down.size() != frames)
            continue;
        bool fits = true;
        for (size_t k = 0; k < leg.joints.size(); ++k)
            fits = fits && leg.joints[k] > 0 && size_t(leg.joints[k]) < joints &&
                   (k == 0 || skeleton.joints[size_t(leg.joints[k])].parent == leg.joints[k - 1]);
        if (!fits)
            continue;

        const Chain c = chainOf(skeleton, leg, params);
        const size_t hipAt = c.path.size() - c.legJoints;
        const int hip = leg.joints[0];
        const int knee = leg.joints.size() > 1 ? leg.joints[1] : -1;
        const int below = leg.joints.size() > 2 ? leg.joints[2] : -1;

        // The frames solved: every frame of a clip of up to 2 500 frames; of a longer one
        // evenly spaced frames (at least ten a second), the frames between turning by the same
        // change interpolated. The chain is posed there and where contacts start and end.
        const size_t step = std::max<size_t>(
            1, std::min(size_t(std::floor(framesPerSecond / 10.0)), (frames + 2499) / 2500));
        std::vector<bool> solved(frames, false), wanted(frames, false);
        for (size_t f = 0; f < frames; ++f) {
            solved[f] = f % step == 0 || f + 1 == frames;
            wanted[f] = solved[f] || (leg.down[f] && (f == 0 || !leg.down[f - 1])) ||
                        (leg.down[f] && (f + 1 == frames || !leg.down[f + 1]));
        }

        // Where the keys put the foot, and which way the knee bends over the clip.
        const Posed all = pose(c, keys, rootTranslations, wanted);
        const std::vector<Vector3d>& tips = all.tips;
        const auto frameOf = [&](size_t f) {
            return PosedFrame{all.rotations.data() + f * all.joints,
                              all.positions.data() + f * all.joints, all.tips[f]};
        };
        // How far the leg reaches: a one-joint leg its tip's distance from the hip; a two-bone
        // one its thigh and shin (to the joint below the knee, or the tip) end to end.
        const auto reachOf = [&](const PosedFrame& posed) {
            const Vector3d& h = posed.position[hipAt];
            if (knee < 0)
                return (posed.tip - h).norm();
            const Vector3d& k = posed.position[hipAt + 1];
            const Vector3d& e = below >= 0 ? posed.position[hipAt + 2] : posed.tip;
            return (k - h).norm() + (e - k).norm();
        };
        double bend = 0.0;
        for (size_t f = 0; f < frames; f += step) {
            const PosedFrame posed = frameOf(f);
            if (knee >= 0) {
                const Vector3d n = posed.rotation[hipAt + 1] * Vector3d::UnitZ();
                const Vector3d end = below >= 0 ? posed.position[hipAt + 2] : posed.tip;
                bend += n.dot((posed.position[hipAt + 1] - posed.position[hipAt])
                                  .cross(end - posed.position[hipAt + 1]));
            }
        }
        const double bendSign = bend >= 0.0 ? 1.0 : -1.0;

        // The contacts: runs of frames with the foot down; each holds the foot at the mean of
        // its tips (at the posed frames). Per solved frame, the correction is the contacts'
        // offsets, faded around them.
        std::vector<Vector3d> correction(frames, Vector3d::Zero());
        std::vector<Vector3d> anchors;  // a contact's, for withinReach()
        std::vector<bool> held(frames, false);
        for (size_t f = 0; f < frames;) {
            if (!leg.down[f]) {
                ++f;
                continue;
            }
            size_t last = f;
            while (last + 1 < frames && leg.down[last + 1])
                ++last;
            Vector3d hold = Vector3d::Zero();
            double count = 0.0, depth = 0.0;
            for (size_t g = f; g <= last; ++g)
                if (wanted[g]) {
                    hold += tips[g];
                    count += 1.0;
                    if (std::abs(tips[g].z()) > std::abs(depth))
                        depth = tips[g].z();
                }
            hold /= count;  // the run's first frame is posed
            if (params.holdDepthFarthest)
                hold.z() = depth;
            anchors.clear();
            for (size_t g = f; g <= last; ++g)
                if (wanted[g]) {
                    const PosedFrame posed = frameOf(g);
                    const Vector3d& h = posed.position[hipAt];
                    const Vector3d& e = below >= 0 ? posed.position[hipAt + 2] : posed.tip;
                    anchors.push_back(knee < 0 ? h : Vector3d(h + (posed.tip - e)));
                }
            hold = withinReach(hold, anchors, reachOf(frameOf(f)), knee < 0, up,
                               params.holdDepthFarthest);
            ++tally.contacts;
            const size_t from = f > blend ? f - blend : 0, to = std::min(frames - 1, last + blend);
            for (size_t g = from; g <= to; ++g) {
                held[g] = held[g] || (g >= f && g <= last);
                if (!solved[g])
                    continue;
                const Vector3d offset = hold - tips[g < f ? f : (g > last ? last : g)];
                correction[g] += contactWeight(g, f, last, blend) * offset;
            }
            f = last + 1;
        }

        // Each corrected frame: turn the hip and the knee so that the foot reaches its place.
        // `shortAt` counts the solved frames the leg could not reach.
        size_t shortAt = 0;
        const auto solve = [&](size_t f) {
            // The keys above the leg do not change, nor this frame's before it is corrected.
            const PosedFrame posed = frameOf(f);
            const Vector3d target = posed.tip + correction[f];
            const Vector3d& h = posed.position[hipAt];
            RotationKey& hipKey = keys[size_t(hip)][f];
            bool reached = true;
            if (knee < 0) {
                // One joint: the leg swings at the hip so that its tip is where it was put down
                // along the ground, at the height the leg's length leaves it (below the hip,
                // where a foot on the ground is); about the hip's own axis only, when it is a
                // hinge whose limits hold.
                const Vector3d reach = posed.tip - h;
                const double r = reach.norm();
                const Vector3d toTarget = target - h;
                const Vector3d ground = toTarget - toTarget.dot(up) * up;
                const double g = ground.norm();
                if (!(r > 0.0))
                    return;
                Vector3d want = ground * (r / std::max(g, 1e-300));
                if (g <= r)
                    want = ground - std::sqrt(r * r - g * g) * up;
                else
                    reached = false;
                Quaterniond swing = Quaterniond::FromTwoVectors(reach, want);
                if (c.onAxis[0]) {
                    const Vector3d axis = (posed.rotation[hipAt] * Vector3d::UnitZ()).normalized();
                    swing = Quaterniond(Eigen::AngleAxisd(angleAbout(axis, reach, want), axis));
                }
                const Quaterniond hipWorld = posed.rotation[hipAt];
                hipKey.value =
                    (hipKey.value * (hipWorld.conjugate() * swing * hipWorld)).normalized();
                if (settle(c, 0, skeleton.joints[size_t(hip)], hipKey.value))
                    reached = false;
                shortAt += held[f] && !reached;
                return;
            }
            // Two bones: the hip H, the knee K and the end E (the joint below the knee, or the
            // tip), E moved with the foot. The knee bends about its axis to make the leg as long
            // as H to E's place, the way it bends in the clip; then the hip swings the leg onto
            // it (about its own axis only, when it is a hinge whose limits hold).
            const Vector3d n = (posed.rotation[hipAt + 1] * Vector3d::UnitZ()).normalized();
            const Vector3d& k = posed.position[hipAt + 1];
            const Vector3d e = below >= 0 ? posed.position[hipAt + 2] : posed.tip;
            const Vector3d endTarget = e + (target - posed.tip);
            const double a = (k - h).norm(), b = (e - k).norm();
            double d = (endTarget - h).norm();
            if (!(a > 0.0) || !(b > 0.0) || !(d > 0.0))
                return;
            const double longest = (a + b) * (1.0 - 1e-9),
                         shortest = std::abs(a - b) * (1.0 + 1e-9);
            if (d > longest || d < shortest) {
                reached = false;
                d = std::clamp(d, shortest, longest);
            }
            // The knee's inner angle for that length, on the side the knee bends to: the angle
            // about n from K→H to K→E is −bendSign times it.
            const double inner =
                std::acos(std::clamp((a * a + b * b - d * d) / (2.0 * a * b), -1.0, 1.0));
            double kneeTurn = -bendSign * inner - angleAbout(n, h - k, e - k);
            kneeTurn = std::remainder(kneeTurn, 2.0 * std::numbers::pi);
            const Quaterniond kneeRotation(Eigen::AngleAxisd(kneeTurn, n));
            const Vector3d bent = k + kneeRotation * (e - k);
            Quaterniond swing = Quaterniond::FromTwoVectors(bent - h, endTarget - h);
            if (c.onAxis[0]) {
                const Vector3d axis = (posed.rotation[hipAt] * Vector3d::UnitZ()).normalized();
                swing =
                    Quaterniond(Eigen::AngleAxisd(angleAbout(axis, bent - h, endTarget - h), axis));
            }
            const Quaterniond hipWorld = posed.rotation[hipAt];
            hipKey.value = (hipKey.value * (hipWorld.conjugate() * swing * hipWorld)).normalized();
            RotationKey& kneeKey = keys[size_t(knee)][f];
            kneeKey.value = turnedKey(kneeKey.value, posed.rotation[hipAt + 1], n, kneeTurn);
            if (settle(c, 1, skeleton.joints[size_t(knee)], kneeKey.value))
                reached = false;
            if (settle(c, 0, skeleton.joints[size_t(hip)], hipKey.value))
                reached = false;
            if (below >= 0) {
                // The joint below the knee keeps its world orientation.
                const Quaterniond kneeWorld = swing * kneeRotation * posed.rotation[hipAt + 1];
                keys[size_t(below)][f].value = (c.restLocal[hipAt + 2].conjugate() *
                                                kneeWorld.conjugate() * posed.rotation[hipAt + 2])
                                                   .normalized();
                settle(c, 2, skeleton.joints[size_t(below)], keys[size_t(below)][f].value);
            }
            shortAt += held[f] && !reached;
        };
        std::vector<size_t> at;  // the solved frames, in order
        std::vector<std::array<Quaterniond, 3>> change;
        for (size_t f = 0; f < frames; ++f) {
            tally.heldSamples += held[f];
            if (!solved[f])
                continue;
            std::array<Quaterniond, 3> before;
            for (size_t i = 0; i < 3; ++i)
                before[i] = i < leg.joints.size() ? keys[size_t(leg.joints[i])][f].value
                                                  : Quaterniond::Identity();
            if (correction[f].squaredNorm() != 0.0)
                solve(f);
            std::array<Quaterniond, 3>& turned = change.emplace_back();
            for (size_t i = 0; i < 3; ++i)
                turned[i] =
                    i < leg.joints.size()
                        ? Quaterniond(keys[size_t(leg.joints[i])][f].value * before[i].conjugate())
                        : Quaterniond::Identity();
            at.push_back(f);
        }
        for (size_t s = 0; s + 1 < at.size(); ++s) {
            if (correction[at[s]].squaredNorm() == 0.0 &&
                correction[at[s + 1]].squaredNorm() == 0.0)
                continue;  // no change at either end
            for (size_t f = at[s] + 1; f < at[s + 1]; ++f) {
                const double t = double(f - at[s]) / double(at[s + 1] - at[s]);
                for (size_t i = 0; i < leg.joints.size() && i < 3; ++i) {
                    const Quaterniond& a = change[s][i];
                    Quaterniond b = change[s + 1][i];
                    if (a.dot(b) < 0.0)
                        b.coeffs() = -b.coeffs();
                    // Close and small: a normalised lerp is as good as a slerp.
                    Quaterniond between(((1.0 - t) * a.coeffs() + t * b.coeffs()).eval());
                    between.normalize();
                    Quaterniond& key = keys[size_t(leg.joints[i])][f].value;
                    key = between * key;  // unit to rounding; the track normalises it
                }
            }
        }
        tally.shortSamples += shortAt * step;
    }
    return tally;
}

}  // namespace inkrig::anim
