#include "inkrig/anim/layer_limbs_in_depth.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "layer_model.h"

namespace inkrig::anim {
namespace {

using namespace detail;

using Eigen::Quaterniond;
using Eigen::Vector3d;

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
    auto turned = [&](const Vector3d& c, double cs, double sn) {
        const Vector3d rel = c - pivot;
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
                const double distance =
                    m.body->distanceAt(atRest(step == 0 ? c
                                                        : turned(c, std::cos(angle),
                                                                 outwards * std::sin(angle))));
                if (distance >= s.clearance)
                    break;
                angle = std::min(maxSpread, angle + std::max((s.clearance - distance) / rho, minStep));
            }
            turn = std::max(turn, angle);
        }
    // Out of the plane: the body's height under the sphere and the sphere's own thickness,
    // less as it only grazes the outline, less what it is lifted already.
    double sine = 0.0;
    const double cs = std::cos(turn), sn = outwards * std::sin(turn);
    // Below the next joint the limb keeps its orientation as this one turns (keepsBelow):
    // it rises as far as that joint does.
    const double rise = k == 0 ? riseBelowFirst(m, l, posed) : 0.0;
    const double lever = rise > 0.0 ? (posed.position[size_t(limb.chain[1])] - pivot).dot(u) : 0.0;
    for (size_t i : limb.spheres) {
        const Sphere& s = m.spheres[i];
        if (s.below < k)
            continue;
        const double along = (posed.centre[i] - pivot).dot(u);
        if (s.excluded || !(along > s.radius))
            continue;
        const double a = s.below > k ? rise * lever + (1.0 - rise) * along : along;
        if (!(a > 0.0))
            continue;
        const Vector3d c = turn == 0.0 ? posed.centre[i] : turned(posed.centre[i], cs, sn);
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

    // Depths averaged over windows, from prefix sums per limb.
    std::vector<std::vector<double>> prefix(limbs, std::vector<double>(frames + 1, 0.0));
    for (size_t l = 0; l < limbs; ++l)
        for (size_t f = 0; f < frames; ++f) {
            const double d = l < depths.size() && f < depths[l].size() && std::isfinite(depths[l][f])
                                 ? depths[l][f]
                                 : 0.0;
            prefix[l][f + 1] = prefix[l][f] + d;
        }
    auto meanDepth = [&](size_t l, size_t from, size_t to) {
        from = std::min(from, frames - 1);
        to = std::clamp(to, from + 1, frames);
        return (prefix[l][to] - prefix[l][from]) / double(to - from);
    };
    const size_t quarter = std::max<size_t>(1, size_t(std::lround(0.25 * framesPerSecond)));

    // The joints whose keys change, and each change (a rotation in the joint's frame) at the
    // measured frames; the frames between take it interpolated.
    std::vector<int> changed;
    for (const Model::Limb& limb : m.limbs)
        for (size_t k = 0; k < limb.chain.size(); ++k)
            if (limb.movable[k] || (k == 1 && limb.movable[0]))
                changed.push_back(limb.chain[k]);
    std::vector<std::vector<Quaterniond>> change(changed.size());
    std::vector<size_t> measured;
    std::vector<Quaterniond> before(changed.size());
    // Every frame of a short clip; of a long one at most 2 500 frames, but never fewer than ten
    // a second.
    const size_t step = std::max<size_t>(
        1, std::min(size_t(std::floor(framesPerSecond / 10.0)), (frames + 2499) / 2500));

    // Per limb: whether it crossed the body at the last measured frame, and on which side.
    std::vector<bool> crossing(limbs, false);
    std::vector<double> side(limbs, 1.0), sine(limbs), extra(limbs);
    std::vector<Eigen::AlignedBox2d> extent(limbs);
    std::vector<Vector3d> direction(limbs, Vector3d::UnitX());
    Posed posed;
    for (size_t f = 0; f < frames; ++f) {
        if (f % step != 0 && f + 1 != frames)
            continue;
        measured.push_back(f);
        for (size_t c = 0; c < changed.size(); ++c)
            before[c] = keys[size_t(changed[c])][f].value;
        pose(m, keys, f, posed);
        const BodyFrame atRest{m.restWorld[0] * posed.rotation[0].conjugate(), posed.position[0],
                               m.rootPosition};
        const Vector3d bodyCentre =
            posed.position[0] +
            posed.rotation[0] * (m.restWorld[0].conjugate() * (m.bodyCentre - m.rootPosition));

        // 1: each limb against the body, joint by joint down it: the turn in the plane away
        // from it (the first joint of a spreading limb), then out of the plane on its side.
        for (size_t l = 0; l < limbs; ++l) {
            const Model::Limb& limb = m.limbs[l];
            bool crossesNow = false;
            sine[l] = 0.0;
            for (size_t k = 0; k < limb.chain.size() && m.body; ++k) {
                Vector3d u;
                if (!limb.movable[k] || !chordDirection(limb, k, posed, u))
                    continue;
                const Vector3d& pivot = posed.position[size_t(limb.chain[k])];
                const double outwards =
                    Vector3d::UnitZ().cross(u).dot(pivot - bodyCentre) >= 0.0 ? 1.0 : -1.0;
                const bool spreads = l >= params.spreading.size() || params.spreading[l];
                const auto [turn, need] = bodyNeed(m, l, k, posed, atRest,
                                                   spreads ? maxSpread : 0.0, outwards, params.margin);
                RotationKey& key = keys[size_t(limb.chain[k])][f];
                if (k == 0 && turn != 0.0) {
                    const Quaterniond inPlane(Eigen::AngleAxisd(turn, Vector3d::UnitZ()));
                    turnKey(m, posed, limb.chain[0], inPlane, key);
                    turnBelow(m, l, 0, inPlane, posed);
                    chordDirection(limb, 0, posed, u);
                    ++tally.spreadSamples;
                    tally.maxSpreadDegrees =
                        std::max(tally.maxSpreadDegrees, std::abs(turn) * 180.0 / std::numbers::pi);
                }
                if (!(need > 0.0))
                    continue;
                // The side: kept while the limb crosses the body, so that it never jumps through
                // it halfway; chosen where a crossing starts, by the depth over the next half
                // second (the performer's depth order: the near limb in front).
                if (!crossesNow && !crossing[l])
                    side[l] = meanDepth(l, f, f + 2 * quarter) >= -1e-6 ? 1.0 : -1.0;
                crossesNow = true;
                const double clamped = std::min(need, maxSine);
                if (k == 0)
                    sine[l] = clamped;
                const Quaterniond tilt = tiltAbout(u, side[l], std::asin(clamped));
                const double rise = k == 0 ? riseBelowFirst(m, l, posed) : 0.0;
                turnKey(m, posed, limb.chain[k], tilt, key);
                turnBelow(m, l, k, tilt, posed);
                keepBelowFirst(m, l, tilt, rise, posed, keys, f);
                tally.maxTiltDegrees =
                    std::max(tally.maxTiltDegrees, std::asin(clamped) * 180.0 / std::numbers::pi);
            }
            tally.tiltedSamples += crossesNow;
            crossing[l] = crossesNow;
            if (!crossesNow)
                side[l] = meanDepth(l, f > quarter ? f - quarter : 0, f + quarter + 1) >= -1e-6 ? 1.0 : -1.0;
        }

        // 2: limbs crossing each other pass on their own sides, or the deeper one outside the
        // other, by more turn out of the plane at their first joints (as more sine).
        for (size_t l = 0; l < limbs; ++l) {
            chordDirection(m.limbs[l], 0, posed, direction[l]);
            Eigen::AlignedBox2d box;
            for (size_t i : m.limbs[l].spheres) {
                const rig::Vec2 c = posed.centre[i].head<2>();
                box.extend(c - rig::Vec2::Constant(m.spheres[i].radius));
                box.extend(c + rig::Vec2::Constant(m.spheres[i].radius));
            }
            extent[l] = box;
            extra[l] = 0.0;
        }
        auto depthNow = [&](size_t l) {
            return std::abs(meanDepth(l, f > quarter ? f - quarter : 0, f + quarter + 1));
        };
        for (size_t l = 0; l < limbs; ++l)
            for (size_t k = l + 1; k < limbs; ++k) {
                if (extent[l].isEmpty() || extent[k].isEmpty() || !extent[l].intersects(extent[k]))
                    continue;
                const bool opposite = side[l] != side[k];
                const size_t outer = depthNow(l) >= depthNow(k) ? l : k;
                for (const auto& [a, b] : {std::pair{l, k}, std::pair{k, l}})
                    for (size_t i : m.limbs[a].spheres) {
                        if (m.spheres[i].excluded)
                            continue;
                        const rig::Vec2 c = posed.centre[i].head<2>();
                        const rig::Vec2 r = rig::Vec2::Constant(m.spheres[i].radius);
                        if (!extent[b].intersects(Eigen::AlignedBox2d(c - r, c + r)))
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
                            const double zOut = out == a ? posed.centre[i].z() : posed.centre[o].z();
                            const double zIn = out == a ? posed.centre[o].z() : posed.centre[i].z();
                            const double deficit = gap - side[out] * (zOut - zIn);
                            if (deficit <= 0.0)
                                continue;
                            // Opposite sides: each moves half the way; on one side the outer
                            // one moves.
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
            // On top of the turn it has against the body, never past the largest.
            const double more = std::min(maxSine, sine[l] + extra[l]);
            if (!(more > sine[l]) || !m.limbs[l].movable.front())
                continue;
            const double angle = std::asin(std::min(more, 1.0)) - std::asin(std::min(sine[l], 1.0));
            const int first = m.limbs[l].chain.front();
            const Quaterniond tilt = tiltAbout(direction[l], side[l], angle);
            const double rise = riseBelowFirst(m, l, posed);
            turnKey(m, posed, first, tilt, keys[size_t(first)][f]);
            if (rise > 0.0) {  // the posed frame is needed no further than for this
                turnBelow(m, l, 0, tilt, posed);
                keepBelowFirst(m, l, tilt, rise, posed, keys, f);
            }
            tally.tiltedSamples += !crossing[l];
            tally.maxTiltDegrees =
                std::max(tally.maxTiltDegrees, std::asin(more) * 180.0 / std::numbers::pi);
        }
        for (size_t c = 0; c < changed.size(); ++c) {
            const Quaterniond& after = keys[size_t(changed[c])][f].value;
            change[c].push_back(after.coeffs() == before[c].coeffs()
                                    ? Quaterniond::Identity()
                                    : Quaterniond(after * before[c].conjugate()));
        }
    }

    // 3: the frames between the measured ones take each key's change interpolated.
    for (size_t s = 0; s + 1 < measured.size(); ++s)
        for (size_t f = measured[s] + 1; f < measured[s + 1]; ++f) {
            const double t = double(f - measured[s]) / double(measured[s + 1] - measured[s]);
            for (size_t c = 0; c < changed.size(); ++c) {
                const Quaterniond& a = change[c][s];
                Quaterniond b = change[c][s + 1];
                if (a.w() == 1.0 && b.w() == 1.0)
                    continue;  // no change at either end
                if (a.dot(b) < 0.0)
                    b.coeffs() = -b.coeffs();
                // The changes are small and close: a normalised lerp is as good as a slerp.
                Quaterniond between(((1.0 - t) * a.coeffs() + t * b.coeffs()).eval());
                between.normalize();
                RotationKey& key = keys[size_t(changed[c])][f];
                key.value = between * key.value;  // unit to rounding; the track normalises it
            }
        }
    // The tally counts limb-frames: scale the measured frames' counts up.
    const double scale = double(frames) / double(measured.size());
    tally.tiltedSamples = size_t(std::lround(double(tally.tiltedSamples) * scale));
    tally.spreadSamples = size_t(std::lround(double(tally.spreadSamples) * scale));
    return tally;
}

}  // namespace inkrig::anim
