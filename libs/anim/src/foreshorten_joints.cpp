#include "foreshorten_joints.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "inkrig/rig/pose.h"

namespace inkrig::anim::detail {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

std::vector<Vector3d> restChords(const rig::Skeleton& skeleton) {
    const std::vector<Vector3d> ends = rig::restBoneEnds(skeleton);
    std::vector<Vector3d> chords(skeleton.joints.size());
    for (size_t j = 0; j < chords.size(); ++j) {
        const rig::Joint& joint = skeleton.joints[j];
        chords[j] =
            rig::normalizedOrIdentity(joint.orientation).conjugate() * (ends[j] - joint.position);
    }
    return chords;
}

size_t foreshortenJoints(const rig::Skeleton& skeleton, const RetargetPlan& plan,
                         const std::vector<int>& joints,
                         const std::vector<std::vector<double>>& sines,
                         const std::vector<bool>& folding,
                         std::vector<std::vector<RotationKey>>& keys) {
    const size_t n = skeleton.joints.size();
    if (joints.empty() || keys.size() != n || plan.joints.size() != n ||
        sines.size() != joints.size())
        return 0;
    const size_t frames = keys.front().size();
    // Per joint: which entry of `joints` it is (−1: none).
    std::vector<int> entry(n, -1);
    for (size_t i = 0; i < joints.size(); ++i)
        if (joints[i] > 0 && size_t(joints[i]) < n && sines[i].size() == frames)
            entry[size_t(joints[i])] = int(i);
    const std::vector<Vector3d> chord = restChords(skeleton);
    // Only the listed joints and those above them are posed.
    std::vector<bool> needed(n, false);
    for (size_t j = 0; j < n; ++j)
        if (entry[j] >= 0)
            for (int k = int(j); k >= 0 && !needed[size_t(k)];
                 k = skeleton.joints[size_t(k)].parent)
                needed[size_t(k)] = true;
    const double maxAngle = kMaxForeshortenDegrees * std::numbers::pi / 180.0;
    // The fold's weight runs over the cosine of the bend, from 0 at a right angle to
    // cos(kFullFoldDegrees): no arc cosine per frame.
    const double fullFold = -std::cos(kFullFoldDegrees * std::numbers::pi / 180.0);
    size_t turned = 0;
    std::vector<Quaterniond> world(n);
    for (size_t f = 0; f < frames; ++f) {
        if (!folding.empty() && !(f < folding.size() && folding[f]))
            continue;
        for (size_t j = 0; j < n; ++j) {
            if (!needed[j])
                continue;
            const int parent = skeleton.joints[j].parent;
            RotationKey& key = keys[j][f];
            const Quaterniond& restLocal = plan.joints[j].restLocal;
            const Quaterniond frame = parent < 0 ? plan.joints[j].restWorld
                                                 : Quaterniond(world[size_t(parent)] * restLocal);
            world[j] = frame * key.value;
            if (entry[j] < 0 || parent < 0)
                continue;
            const double sine = sines[size_t(entry[j])][f];
            const Vector3d along = world[j] * chord[j];
            const double length = along.norm();
            const Eigen::Vector2d u(along.x(), along.y());
            const Vector3d before = world[size_t(parent)] * chord[size_t(parent)];
            const Eigen::Vector2d p(before.x(), before.y());
            const double lengths = u.norm() * p.norm();
            if (!std::isfinite(sine) || !(lengths > 1e-18 * length * before.norm()))
                continue;
            // How far the bone folds back over its parent's in the drawing.
            const double t = std::clamp(-u.dot(p) / lengths / fullFold, 0.0, 1.0);
            const double weight = t * t * (3.0 - 2.0 * t);
            if (weight == 0.0 && std::abs(along.z()) <= 1e-9 * length)
                continue;  // unfolded and in the plane: it stays
            // From the chord's angle out of the plane now to the performer's, in the plane
            // through the chord and the view axis.
            const double now = std::asin(std::clamp(along.z() / length, -1.0, 1.0));
            const double target =
                weight * std::clamp(std::asin(std::clamp(sine, -1.0, 1.0)), -maxAngle, maxAngle);
            const double angle = target - now;
            if (!(std::abs(angle) > 1e-6))
                continue;
            // About z × u by −angle: u goes towards +z.
            const Vector3d axis = Vector3d::UnitZ().cross(Vector3d(u.x(), u.y(), 0.0).normalized());
            const Quaterniond turn(AngleAxisd(-angle, axis));
            key.value = (frame.conjugate() * turn * frame * key.value).normalized();
            world[j] = frame * key.value;
            ++turned;
        }
    }
    return turned;
}

}  // namespace inkrig::anim::detail
