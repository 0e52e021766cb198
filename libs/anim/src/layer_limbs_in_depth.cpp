#include "inkrig/anim/layer_limbs_in_depth.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/rig/pose.h"

namespace inkrig::anim {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// A sphere of a limb, in its joint's rest frame.
struct Sphere {
    int joint = -1;
    int limb = -1;
    size_t below = 0;  // the index along its limb's chain of the joint it hangs from
    Vector3d local;
    double radius = 0.0, thickness = 0.0;
    bool excluded = false;  // near one of its own limb's joints, or in the body at rest
    // How far from the body's outline it must stay: its radius, or less where it lies closer
    // at rest (limb and body are one surface there).
    double clearance = 0.0;
    // Spheres of other limbs it overlaps at rest, where the two are one surface: no clash
    // between them counts.
    std::vector<size_t> touchingAtRest;
    bool touches(size_t other) const {
        return std::find(touchingAtRest.begin(), touchingAtRest.end(), other) !=
               touchingAtRest.end();
    }
};

// The skeleton as the layering poses it.
struct Model {
    std::vector<int> parents;
    std::vector<Quaterniond> restWorld, restLocal;
    std::vector<Vector3d> offsetLocal;  // joint position in its parent's rest frame
    Vector3d rootPosition = Vector3d::Zero();
    std::vector<Sphere> spheres;
    struct Limb {
        std::vector<int> chain;                // its joints, from the one at the body down
        std::vector<std::vector<int>> below;   // per chain joint: it and every joint under it
        std::vector<bool> movable;             // per chain joint: may be turned out of the plane
        Vector3d tipLocal;                     // the tip, in the last chain joint's rest frame
        std::vector<size_t> spheres;
    };
    std::vector<Limb> limbs;
    const rig::BodyField* body = nullptr;
    Vector3d bodyCentre = Vector3d::Zero();  // at rest: the centre of the body's cells
};

Model modelOf(const rig::Skeleton& skeleton, bool keepHinges) {
    Model m;
    const size_t n = skeleton.joints.size();
    m.parents.resize(n);
    m.restWorld.resize(n);
    m.restLocal.resize(n);
    m.offsetLocal.resize(n);
    for (size_t j = 0; j < n; ++j) {
        const rig::Joint& joint = skeleton.joints[j];
        m.parents[j] = joint.parent;
        m.restWorld[j] = rig::normalizedOrIdentity(joint.orientation);
        if (joint.parent < 0) {
            m.restLocal[j] = m.restWorld[j];
            m.rootPosition = joint.position;
        } else {
            const Quaterniond& parent = m.restWorld[size_t(joint.parent)];
            m.restLocal[j] = parent.conjugate() * m.restWorld[j];
            m.offsetLocal[j] =
                parent.conjugate() * (joint.position - skeleton.joints[size_t(joint.parent)].position);
        }
    }
    // Limbs, and for every joint the limb and chain joint it hangs from (branches off a limb,
    // like fingers off a hand, go with it).
    const std::vector<CharacterLimb> limbs = findCharacterLimbs(skeleton);
    std::vector<int> limbOf(n, -1), chainIndex(n, 0);
    for (size_t l = 0; l < limbs.size(); ++l)
        for (size_t k = 0; k < limbs[l].joints.size(); ++k) {
            limbOf[size_t(limbs[l].joints[k])] = int(l);
            chainIndex[size_t(limbs[l].joints[k])] = int(k);
        }
    for (size_t j = 1; j < n; ++j)
        if (limbOf[j] < 0 && m.parents[j] > 0) {
            limbOf[j] = limbOf[size_t(m.parents[j])];
            chainIndex[j] = chainIndex[size_t(m.parents[j])];
        }
    m.limbs.resize(limbs.size());
    const std::vector<Vector3d> ends = rig::restBoneEnds(skeleton);
    for (size_t l = 0; l < limbs.size(); ++l) {
        Model::Limb& limb = m.limbs[l];
        limb.chain = limbs[l].joints;
        limb.below.resize(limb.chain.size());
        for (size_t j = 0; j < n; ++j)
            if (limbOf[j] == int(l))
                for (size_t k = 0; k <= size_t(chainIndex[j]) && k < limb.chain.size(); ++k)
                    limb.below[k].push_back(int(j));
        for (int j : limb.chain) {
            const rig::Joint& joint = skeleton.joints[size_t(j)];
            limb.movable.push_back(!(joint.type == rig::JointType::Hinge &&
                                     (joint.limitsSetByUser || keepHinges)));
        }
        const int last = limb.chain.back();
        limb.tipLocal = m.restWorld[size_t(last)].conjugate() *
                        (limbs[l].tip - skeleton.joints[size_t(last)].position);
    }
    // Each joint's radius: its bone's at the joint.
    std::vector<double> jointRadius(n, 0.0);
    for (const rig::Bone& bone : skeleton.bones)
        if (!bone.frames.empty())
            jointRadius[size_t(bone.joint)] =
                std::max(jointRadius[size_t(bone.joint)], bone.frames.front().radius);
    for (const rig::Bone& bone : skeleton.bones) {
        const size_t j = size_t(bone.joint);
        if (limbOf[j] < 0)
            continue;  // the body is a field
        double last = -1e300;
        for (size_t k = 0; k < bone.frames.size(); ++k) {
            const rig::BoneFrame& f = bone.frames[k];
            if (!(f.radius > 0.0))
                continue;
            if (k + 1 < bone.frames.size() && f.arcLength - last < f.radius)
                continue;
            last = f.arcLength;
            Sphere s;
            s.joint = int(j);
            s.limb = limbOf[j];
            s.below = size_t(chainIndex[j]);
            s.local = m.restWorld[j].conjugate() * (f.position - skeleton.joints[j].position);
            s.radius = f.radius;
            s.thickness = f.thickness > 0.0 ? f.thickness : f.radius;
            s.clearance = s.radius;
            for (int limbJoint : limbs[size_t(s.limb)].joints)
                if ((f.position - skeleton.joints[size_t(limbJoint)].position).norm() <
                    1.5 * jointRadius[size_t(limbJoint)])
                    s.excluded = true;
            if (!skeleton.body.empty()) {
                const double distance =
                    skeleton.body.distanceAt(rig::Vec2(f.position.x(), f.position.y()));
                s.clearance = std::min(s.radius, distance);
                // In the junction at rest: where the limb grows out of the body.
                if (s.clearance < 0.5 * s.radius)
                    s.excluded = true;
            }
            m.spheres.push_back(s);
        }
    }
    for (size_t i = 0; i < m.spheres.size(); ++i)
        m.limbs[size_t(m.spheres[i].limb)].spheres.push_back(i);
    for (size_t i = 0; i < m.spheres.size(); ++i) {
        const Sphere& a = m.spheres[i];
        const Vector3d ca = skeleton.joints[size_t(a.joint)].position + m.restWorld[size_t(a.joint)] * a.local;
        for (size_t k = 0; k < m.spheres.size(); ++k) {
            const Sphere& b = m.spheres[k];
            if (a.limb == b.limb)
                continue;
            const Vector3d d = ca - (skeleton.joints[size_t(b.joint)].position +
                                     m.restWorld[size_t(b.joint)] * b.local);
            const double reach = a.radius + b.radius;
            if (d.x() * d.x() + d.y() * d.y() < reach * reach)
                m.spheres[i].touchingAtRest.push_back(k);
        }
    }
    if (!skeleton.body.empty()) {
        m.body = &skeleton.body;
        const rig::BodyField& body = skeleton.body;
        double count = 0.0;
        for (int r = 0; r < body.rows; ++r)
            for (int c = 0; c < body.columns; ++c)
                if (body.height[size_t(r) * size_t(body.columns) + size_t(c)] > 0.0f) {
                    m.bodyCentre.head<2>() += body.origin + body.cell * rig::Vec2(c, r);
                    count += 1.0;
                }
        if (count > 0.0)
            m.bodyCentre /= count;
    }
    return m;
}

// One frame posed: joints' world rotations and positions, and the spheres' centres.
struct Posed {
    std::vector<Quaterniond> rotation;
    std::vector<Vector3d> position;
    std::vector<Vector3d> centre;
};

void pose(const Model& m, const std::vector<std::vector<RotationKey>>& keys, size_t frame,
          Posed& out) {
    const size_t n = m.parents.size();
    out.rotation.resize(n);
    out.position.resize(n);
    for (size_t j = 0; j < n; ++j) {
        const Quaterniond key = rig::normalizedOrIdentity(keys[j][frame].value);
        const int parent = m.parents[j];
        if (parent < 0) {
            out.rotation[j] = m.restWorld[j] * key;
            out.position[j] = m.rootPosition;
        } else {
            const Quaterniond& p = out.rotation[size_t(parent)];
            out.rotation[j] = p * m.restLocal[j] * key;
            out.position[j] = out.position[size_t(parent)] + p * m.offsetLocal[j];
        }
    }
    out.centre.resize(m.spheres.size());
    for (size_t i = 0; i < m.spheres.size(); ++i) {
        const Sphere& s = m.spheres[i];
        out.centre[i] = out.position[size_t(s.joint)] + out.rotation[size_t(s.joint)] * s.local;
    }
}

// The unit in-plane direction from chain joint k of a limb to its tip, or false when it points
// at the viewer.
bool chordDirection(const Model::Limb& limb, size_t k, const Posed& posed, Vector3d& u) {
    const int last = limb.chain.back();
    const Vector3d tip = posed.position[size_t(last)] + posed.rotation[size_t(last)] * limb.tipLocal;
    u = tip - posed.position[size_t(limb.chain[k])];
    u.z() = 0.0;
    const double length = u.norm();
    if (!(length > 1e-9))
        return false;
    u /= length;
    return true;
}

// Turns chain joint k of a limb, and all below it, by `turn` (model space, about the joint) in
// the posed frame.
void turnBelow(const Model& m, size_t l, size_t k, const Quaterniond& turn, Posed& posed) {
    const Model::Limb& limb = m.limbs[l];
    const Vector3d pivot = posed.position[size_t(limb.chain[k])];
    for (int j : limb.below[k]) {
        posed.rotation[size_t(j)] = turn * posed.rotation[size_t(j)];
        posed.position[size_t(j)] = pivot + turn * (posed.position[size_t(j)] - pivot);
    }
    for (size_t i : limb.spheres)
        if (m.spheres[i].below >= k)
            posed.centre[i] = pivot + turn * (posed.centre[i] - pivot);
}

// A joint's key changed so that the joint (and all below it) turns by `turn`, a rotation in
// model space about the joint, on top of its posed rotation.
void turnKey(const Model& m, const Posed& posed, int joint, const Quaterniond& turn,
             RotationKey& key) {
    const int parent = m.parents[size_t(joint)];
    const Quaterniond frame =
        (parent < 0 ? Quaterniond::Identity() : posed.rotation[size_t(parent)]) *
        m.restLocal[size_t(joint)];
    key.value = (frame.conjugate() * turn * frame * key.value).normalized();
}

// The turn out of the plane, about the in-plane axis across `u`, that lifts the far side of
// the limb towards the viewer (side +1) or away (−1) by `angle`.
Quaterniond tiltAbout(const Vector3d& u, double side, double angle) {
    return Quaterniond(Eigen::AngleAxisd(-side * angle, Vector3d::UnitZ().cross(u)));
}

// How far apart out of the plane two spheres must be, 0 when they do not overlap in it.
double neededGap(const Sphere& a, const Vector3d& ca, const Sphere& b, const Vector3d& cb,
                 double margin) {
    const double dx = ca.x() - cb.x(), dy = ca.y() - cb.y();
    const double reach = a.radius + b.radius;
    const double d2 = dx * dx + dy * dy;
    if (d2 >= reach * reach)
        return 0.0;
    return (a.thickness + b.thickness) * (1.0 + margin) * std::sqrt(1.0 - d2 / (reach * reach));
}

// The body's rest frame of a posed frame: the body turns and moves with the root.
struct BodyFrame {
    Quaterniond toRest;
    Vector3d root;
    Vector3d rootRest;
    rig::Vec2 operator()(const Vector3d& p) const {
        const Vector3d q = rootRest + toRest * (p - root);
        return {q.x(), q.y()};
    }
};

// What chain joint k of limb l needs, in the posed frame, to clear the body: the turn in the
// plane away from it (only k = 0, up to `maxSpread`, `outwards` its sign) and then the sine
// of the turn out of the plane. Spheres already lifted out of the plane by the joints above
// count that far.
std::pair<double, double> bodyNeed(const Model& m, size_t l, size_t k, const Posed& posed,
                                   const BodyFrame& atRest, double maxSpread, double outwards,
                                   double margin) {
    const Model::Limb& limb = m.limbs[l];
    Vector3d u;
    if (!chordDirection(limb, k, posed, u))
        return {0.0, 0.0};
    const Vector3d& pivot = posed.position[size_t(limb.chain[k])];
    auto turned = [&](const Vector3d& c, double angle) {
        const Vector3d rel = c - pivot;
        const double cs = std::cos(angle), sn = std::sin(angle);
        return Vector3d(pivot.x() + cs * rel.x() - sn * rel.y(), pivot.y() + sn * rel.x() + cs * rel.y(),
                        c.z());
    };
    const double minStep = 0.2 * std::numbers::pi / 180.0;
    double turn = 0.0;
    if (k == 0 && maxSpread > 0.0)
        for (size_t i : limb.spheres) {
            const Sphere& s = m.spheres[i];
            const Vector3d& c = posed.centre[i];
            const double rho = std::hypot(c.x() - pivot.x(), c.y() - pivot.y());
            if (s.excluded || !((c - pivot).dot(u) > s.radius) || !(rho > 0.0))
                continue;
            // Each sphere in the way turns out until it is its clearance from the outline (the
            // distance changes at most as fast as the sphere moves).
            double angle = 0.0;
            for (int step = 0; step < 8 && angle < maxSpread; ++step) {
                const double distance = m.body->distanceAt(atRest(turned(c, outwards * angle)));
                if (distance >= s.clearance)
                    break;
                angle = std::min(maxSpread, angle + std::max((s.clearance - distance) / rho, minStep));
            }
            turn = std::max(turn, angle);
        }
    // Out of the plane: the body's height under the sphere and the sphere's own thickness,
    // less as it only grazes the outline, less what it is lifted already.
    double sine = 0.0;
    for (size_t i : limb.spheres) {
        const Sphere& s = m.spheres[i];
        if (s.below < k)
            continue;
        const double a = (posed.centre[i] - pivot).dot(u);
        if (s.excluded || !(a > s.radius))
            continue;
        const Vector3d c = turned(posed.centre[i], outwards * turn);
        const rig::Vec2 q = atRest(c);
        const double distance = m.body->distanceAt(q);
        if (distance >= s.clearance)
            continue;
        const double ratio = std::max(distance, 0.0) / s.clearance;
        const double graze = std::sqrt(1.0 - ratio * ratio);
        const double reach = 0.7 * s.radius;
        double height = m.body->heightAt(q);
        for (const rig::Vec2& offset : {rig::Vec2(reach, 0), rig::Vec2(-reach, 0),
                                        rig::Vec2(0, reach), rig::Vec2(0, -reach)})
            height = std::max(height, m.body->heightAt(q + offset));
        const double gap = (height + s.thickness) * (1.0 + margin) * graze - std::abs(c.z());
        if (gap > 0.0)
            sine = std::max(sine, gap / a);
    }
    return {outwards * turn, sine};
}

// The largest over ±reach frames, then its mean over the same window: a clearance changes
// smoothly and never drops for a single frame.
void smooth(double* v, size_t frames, size_t reach) {
    if (reach == 0)
        return;
    std::vector<double> peak(frames);
    for (size_t f = 0; f < frames; ++f) {
        const size_t from = f > reach ? f - reach : 0, to = std::min(frames, f + reach + 1);
        double best = 0.0;
        for (size_t k = from; k < to; ++k)
            best = std::abs(v[k]) > std::abs(best) ? v[k] : best;
        peak[f] = best;
    }
    for (size_t f = 0; f < frames; ++f) {
        const size_t from = f > reach ? f - reach : 0, to = std::min(frames, f + reach + 1);
        double sum = 0.0;
        for (size_t k = from; k < to; ++k)
            sum += peak[k];
        v[f] = sum / double(to - from);
    }
}

}  // namespace

LayerTally layerLimbsInDepth(const rig::Skeleton& skeleton,
                             std::vector<std::vector<RotationKey>>& keys,
                             const std::vector<std::vector<double>>& depths,
                             double framesPerSecond, const LayerParams& params) {
    LayerTally tally;
    if (keys.size() != skeleton.joints.size() || keys.empty() || !(framesPerSecond > 0.0))
        return tally;
    const size_t frames = keys.front().size();
    for (const auto& track : keys)
        if (track.size() != frames)
            return tally;
    const Model m = modelOf(skeleton, params.keepHinges);
    const size_t limbs = m.limbs.size();
    if (frames == 0 || limbs == 0 || m.spheres.empty())
        return tally;
    for (const Model::Limb& limb : m.limbs)
        tally.fixedLimbs += !limb.movable.front();
    const double maxSine =
        std::sin(std::clamp(params.maxTiltDegrees, 1.0, 89.0) * std::numbers::pi / 180.0);
    const double maxSpread =
        std::clamp(params.maxSpreadDegrees, 0.0, 45.0) * std::numbers::pi / 180.0;
    auto depthOf = [&](size_t l, size_t f) {
        return l < depths.size() && f < depths[l].size() && std::isfinite(depths[l][f])
                   ? depths[l][f]
                   : 0.0;
    };
    // needs[l][k · frames + f]: the sine of chain joint k's turn out of the plane at frame f;
    // spread[l][f] the first joint's turn in it.
    std::vector<std::vector<double>> needs(limbs), spread(limbs, std::vector<double>(frames, 0.0));
    for (size_t l = 0; l < limbs; ++l)
        needs[l].assign(m.limbs[l].chain.size() * frames, 0.0);

    // 1: what clears the body, frame by frame, joint by joint down each limb (each joint's
    // need with the turns above it made, lifting towards the viewer: the side comes later and
    // only flips the sign).
    Posed posed;
    for (size_t f = 0; f < frames && m.body; ++f) {
        pose(m, keys, f, posed);
        const BodyFrame atRest{m.restWorld[0] * posed.rotation[0].conjugate(), posed.position[0],
                               m.rootPosition};
        const Vector3d bodyCentre =
            posed.position[0] +
            posed.rotation[0] * (m.restWorld[0].conjugate() * (m.bodyCentre - m.rootPosition));
        for (size_t l = 0; l < limbs; ++l) {
            const Model::Limb& limb = m.limbs[l];
            for (size_t k = 0; k < limb.chain.size(); ++k) {
                Vector3d u;
                if (!limb.movable[k] || !chordDirection(limb, k, posed, u))
                    continue;
                const Vector3d& pivot = posed.position[size_t(limb.chain[k])];
                const double outwards =
                    Vector3d::UnitZ().cross(u).dot(pivot - bodyCentre) >= 0.0 ? 1.0 : -1.0;
                const bool spreads = l >= params.spreading.size() || params.spreading[l];
                const auto [turn, sine] = bodyNeed(m, l, k, posed, atRest,
                                                   spreads ? maxSpread : 0.0, outwards, params.margin);
                if (k == 0 && turn != 0.0) {
                    spread[l][f] = turn;
                    turnBelow(m, l, 0, Quaterniond(Eigen::AngleAxisd(turn, Vector3d::UnitZ())),
                              posed);
                    chordDirection(limb, 0, posed, u);
                }
                const double clamped = std::min(sine, maxSine);
                needs[l][k * frames + f] = clamped;
                if (clamped > 0.0)
                    turnBelow(m, l, k, tiltAbout(u, 1.0, std::asin(clamped)), posed);
            }
        }
    }
    const size_t reach = size_t(std::lround(0.05 * framesPerSecond));
    for (size_t l = 0; l < limbs; ++l) {
        smooth(spread[l].data(), frames, reach);
        for (size_t k = 0; k < m.limbs[l].chain.size(); ++k)
            smooth(needs[l].data() + k * frames, frames, reach);
    }

    // 2: sides. Over a stretch of frames in which the limb crosses the body, the side of its
    // mean depth there; elsewhere the side of its depth averaged over a quarter second each way.
    std::vector<double> side(limbs * frames, 1.0), depthMagnitude(limbs * frames, 0.0);
    const size_t window = std::max<size_t>(1, size_t(std::lround(0.25 * framesPerSecond)));
    for (size_t l = 0; l < limbs; ++l) {
        std::vector<double> prefix(frames + 1, 0.0);
        for (size_t f = 0; f < frames; ++f)
            prefix[f + 1] = prefix[f] + depthOf(l, f);
        auto crossing = [&](size_t f) {
            for (size_t k = 0; k < m.limbs[l].chain.size(); ++k)
                if (needs[l][k * frames + f] > 0.0)
                    return true;
            return false;
        };
        for (size_t f = 0; f < frames; ++f) {
            const size_t from = f > window ? f - window : 0, to = std::min(frames, f + window + 1);
            const double mean = (prefix[to] - prefix[from]) / double(to - from);
            side[l * frames + f] = mean >= -1e-6 ? 1.0 : -1.0;
            depthMagnitude[l * frames + f] = std::abs(mean);
        }
        for (size_t f = 0; f < frames;) {
            if (!crossing(f)) {
                ++f;
                continue;
            }
            size_t end = f;
            while (end < frames && crossing(end))
                ++end;
            const double mean = (prefix[end] - prefix[f]) / double(end - f);
            for (size_t k = f; k < end; ++k)
                side[l * frames + k] = mean >= -1e-6 ? 1.0 : -1.0;
            f = end;
        }
    }

    // 3: the turns into the keys, joint by joint down each limb; then limbs crossing each
    // other pass on their own sides, or the deeper one outside the other, by turning their
    // first joints further.
    std::vector<Eigen::AlignedBox2d> extent(limbs);
    std::vector<double> extra(limbs);
    std::vector<Vector3d> direction(limbs, Vector3d::UnitX());
    for (size_t f = 0; f < frames; ++f) {
        pose(m, keys, f, posed);
        for (size_t l = 0; l < limbs; ++l) {
            const Model::Limb& limb = m.limbs[l];
            const double s = side[l * frames + f];
            for (size_t k = 0; k < limb.chain.size(); ++k) {
                if (!limb.movable[k])
                    continue;
                RotationKey& key = keys[size_t(limb.chain[k])][f];
                if (k == 0 && spread[l][f] != 0.0) {
                    const Quaterniond turn(Eigen::AngleAxisd(spread[l][f], Vector3d::UnitZ()));
                    turnKey(m, posed, limb.chain[0], turn, key);
                    turnBelow(m, l, 0, turn, posed);
                    ++tally.spreadSamples;
                    tally.maxSpreadDegrees = std::max(
                        tally.maxSpreadDegrees, std::abs(spread[l][f]) * 180.0 / std::numbers::pi);
                }
                const double sine = needs[l][k * frames + f];
                Vector3d u;
                if (!(sine > 0.0) || !chordDirection(limb, k, posed, u))
                    continue;
                const double angle = std::asin(std::min(sine, 1.0));
                const Quaterniond tilt = tiltAbout(u, s, angle);
                turnKey(m, posed, limb.chain[k], tilt, key);
                turnBelow(m, l, k, tilt, posed);
                if (k == 0)
                    ++tally.tiltedSamples;
                tally.maxTiltDegrees = std::max(tally.maxTiltDegrees, angle * 180.0 / std::numbers::pi);
            }
        }
        // Each limb's extent this frame, to skip pairs that cannot meet.
        for (size_t l = 0; l < limbs; ++l) {
            chordDirection(m.limbs[l], 0, posed, direction[l]);
            Eigen::AlignedBox2d box;
            for (size_t i : m.limbs[l].spheres) {
                const rig::Vec2 c = posed.centre[i].head<2>();
                box.extend(c - rig::Vec2::Constant(m.spheres[i].radius));
                box.extend(c + rig::Vec2::Constant(m.spheres[i].radius));
            }
            extent[l] = box;
        }
        std::fill(extra.begin(), extra.end(), 0.0);
        for (size_t l = 0; l < limbs; ++l)
            for (size_t k = l + 1; k < limbs; ++k) {
                if (extent[l].isEmpty() || extent[k].isEmpty() || !extent[l].intersects(extent[k]))
                    continue;
                const bool opposite = side[l * frames + f] != side[k * frames + f];
                const size_t outer =
                    depthMagnitude[l * frames + f] >= depthMagnitude[k * frames + f] ? l : k;
                for (const auto& [a, b] : {std::pair{l, k}, std::pair{k, l}})
                    for (size_t i : m.limbs[a].spheres) {
                        if (m.spheres[i].excluded)
                            continue;
                        for (size_t o : m.limbs[b].spheres) {
                            if (m.spheres[i].touches(o))
                                continue;
                            const double gap = neededGap(m.spheres[i], posed.centre[i],
                                                         m.spheres[o], posed.centre[o],
                                                         params.margin);
                            if (gap <= 0.0)
                                continue;
                            // `out` must be `gap` further along its side than the other.
                            const size_t out = opposite ? a : outer;
                            const double s = side[out * frames + f];
                            const double zOut = out == a ? posed.centre[i].z() : posed.centre[o].z();
                            const double zIn = out == a ? posed.centre[o].z() : posed.centre[i].z();
                            const double deficit = gap - s * (zOut - zIn);
                            if (deficit <= 0.0)
                                continue;
                            // Opposite sides: each moves half the way; on one side the outer
                            // one moves. As more sine at the limb's first joint.
                            for (const auto& [who, sphere] : {std::pair{a, i}, std::pair{b, o}}) {
                                if (!opposite && who != out)
                                    continue;
                                const double along = (posed.centre[sphere] -
                                                      posed.position[size_t(m.limbs[who].chain[0])])
                                                         .dot(direction[who]);
                                if (m.limbs[who].movable.front() && along > m.spheres[sphere].radius)
                                    extra[who] = std::max(extra[who],
                                                          (opposite ? 0.5 : 1.0) * deficit / along);
                            }
                        }
                    }
            }
        for (size_t l = 0; l < limbs; ++l) {
            if (!(extra[l] > 0.0))
                continue;
            const Model::Limb& limb = m.limbs[l];
            Vector3d u;
            if (!chordDirection(limb, 0, posed, u))
                continue;
            // On top of the turn it has, never past the largest.
            const double before = std::asin(std::min(needs[l][f], 1.0));
            const double after = std::asin(std::min(maxSine, needs[l][f] + extra[l]));
            if (!(after > before))
                continue;
            const Quaterniond tilt = tiltAbout(u, side[l * frames + f], after - before);
            turnKey(m, posed, limb.chain[0], tilt, keys[size_t(limb.chain[0])][f]);
            turnBelow(m, l, 0, tilt, posed);
            tally.tiltedSamples += needs[l][f] == 0.0;
            tally.maxTiltDegrees = std::max(tally.maxTiltDegrees, after * 180.0 / std::numbers::pi);
        }
    }
    return tally;
}

}  // namespace inkrig::anim
