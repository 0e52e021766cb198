#include "layer_model.h"

#include <algorithm>

#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/rig/pose.h"

namespace inkrig::anim::detail {

using Eigen::Quaterniond;
using Eigen::Vector3d;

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
            m.offsetLocal[j] = parent.conjugate() *
                               (joint.position - skeleton.joints[size_t(joint.parent)].position);
        }
    }
    // Limbs, and for every joint the limb and chain joint it hangs from (branches off a limb,
    // like fingers off a hand, go with it).
    const std::vector<CharacterLimb> limbs = findCharacterLimbs(skeleton);
    std::vector<std::vector<int>> chains;
    for (const CharacterLimb& limb : limbs)
        chains.push_back(limb.joints);
    const std::vector<int> limbOf = rig::limbOfJoints(skeleton, chains);
    std::vector<int> chainIndex(n, 0);
    for (const CharacterLimb& limb : limbs)
        for (size_t k = 0; k < limb.joints.size(); ++k)
            chainIndex[size_t(limb.joints[k])] = int(k);
    for (size_t j = 1; j < n; ++j)
        if (limbOf[j] >= 0 && chainIndex[j] == 0 && m.parents[j] > 0 &&
            limbOf[size_t(m.parents[j])] == limbOf[j])
            chainIndex[j] = chainIndex[size_t(m.parents[j])];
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
        // Only the joint at the body turns here: turning a forearm out of the plane for
        // clearance as well would shorten the whole arm in the drawing and put the hand where
        // the performer's is not (a boxer's guard). A folded forearm takes the performer's own
        // turn out of the plane before this (detail::foreshortenJoints()), and keeps it as the
        // first joint turns (keepBelowFirst()).
        for (size_t k = 0; k < limb.chain.size(); ++k) {
            const rig::Joint& joint = skeleton.joints[size_t(limb.chain[k])];
            limb.movable.push_back(k == 0 && !(joint.type == rig::JointType::Hinge &&
                                               (joint.limitsSetByUser || keepHinges)));
        }
        const int last = limb.chain.back();
        limb.tipLocal = m.restWorld[size_t(last)].conjugate() *
                        (limbs[l].tip - skeleton.joints[size_t(last)].position);
    }
    const std::vector<double> jointRadius = rig::jointRadii(skeleton);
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
        const Vector3d ca =
            skeleton.joints[size_t(a.joint)].position + m.restWorld[size_t(a.joint)] * a.local;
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

void pose(const Model& m, const std::vector<std::vector<RotationKey>>& keys, size_t frame,
          Posed& out, bool spheres) {
    const size_t n = m.parents.size();
    out.rotation.resize(n);
    out.position.resize(n);
    for (size_t j = 0; j < n; ++j) {
        const Quaterniond& key = keys[j][frame].value;  // unit: retargeting made them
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
    if (!spheres)
        return;
    // As matrices: a sphere's centre is then 15 flops.
    out.matrix.resize(n);
    for (size_t j = 0; j < n; ++j)
        out.matrix[j] = out.rotation[j].toRotationMatrix();
    for (size_t i = 0; i < m.spheres.size(); ++i) {
        const Sphere& s = m.spheres[i];
        out.centre[i] = out.position[size_t(s.joint)] + out.matrix[size_t(s.joint)] * s.local;
    }
}

bool chordDirection(const Model::Limb& limb, size_t k, const Posed& posed, Vector3d& u) {
    const int last = limb.chain.back();
    const Vector3d tip =
        posed.position[size_t(last)] + posed.rotation[size_t(last)] * limb.tipLocal;
    const Vector3d& from = posed.position[size_t(limb.chain[k])];
    u = tip - from;
    u.z() = 0.0;
    double length = u.norm();
    if (k + 1 < limb.chain.size()) {
        // Folded (the tip back near the joint): towards the next joint instead, smoothly from
        // a chord of 0.8 of the segment's length to 0.4.
        Vector3d segment = posed.position[size_t(limb.chain[k + 1])] - from;
        segment.z() = 0.0;
        const double reach2 = segment.squaredNorm();
        if (length * length < 0.64 * reach2) {  // else unfolded: no root needed
            const double reach = std::sqrt(reach2);
            const double t = std::clamp((0.8 - length / reach) / 0.4, 0.0, 1.0);
            const double w = t * t * (3.0 - 2.0 * t);
            const Vector3d blend =
                (1.0 - w) * (length > 0.0 ? Vector3d(u / length) : Vector3d::Zero()) +
                w * segment / reach;
            u = blend.norm() > 1e-6 ? blend : segment;
            length = u.norm();
        }
    }
    if (!(length > 1e-9))
        return false;
    u /= length;
    return true;
}

void turnBelow(const Model& m, size_t l, size_t k, const Quaterniond& turn, Posed& posed) {
    const Model::Limb& limb = m.limbs[l];
    const Vector3d pivot = posed.position[size_t(limb.chain[k])];
    for (int j : limb.below[k]) {
        posed.rotation[size_t(j)] = turn * posed.rotation[size_t(j)];
        posed.position[size_t(j)] = pivot + turn * (posed.position[size_t(j)] - pivot);
    }
    const Eigen::Matrix3d rotation = turn.toRotationMatrix();
    for (size_t i : limb.spheres)
        if (m.spheres[i].below >= k)
            posed.centre[i] = pivot + rotation * (posed.centre[i] - pivot);
}

double riseBelowFirst(const Model& m, size_t l, const Posed& posed) {
    const Model::Limb& limb = m.limbs[l];
    if (limb.chain.size() < 2)
        return 0.0;
    const int last = limb.chain.back();
    const Quaterniond& turn = posed.rotation[size_t(last)];
    if (turn.x() == 0.0 && turn.y() == 0.0 &&
        posed.position[size_t(last)].z() + limb.tipLocal.z() ==
            posed.position[size_t(limb.chain[1])].z())
        return 0.0;  // in the plane, as every limb of a sketch is until it is turned out of it
    const Vector3d tip = posed.position[size_t(last)] + turn * limb.tipLocal;
    const Vector3d d = tip - posed.position[size_t(limb.chain[1])];
    const double length = d.norm();
    return length > 0.0 ? std::abs(d.z()) / length : 0.0;
}

void keepBelowFirst(const Model& m, size_t l, const Quaterniond& turn, double rise, Posed& posed,
                    std::vector<std::vector<RotationKey>>& keys, size_t frame) {
    const Model::Limb& limb = m.limbs[l];
    if (limb.chain.size() < 2 || !(rise > 0.0))
        return;
    const Quaterniond back = Quaterniond::Identity().slerp(rise, turn.conjugate());
    turnKey(m, posed, limb.chain[1], back, keys[size_t(limb.chain[1])][frame]);
    turnBelow(m, l, 1, back, posed);
}

void turnKey(const Model& m, const Posed& posed, int joint, const Quaterniond& turn,
             RotationKey& key) {
    const int parent = m.parents[size_t(joint)];
    const Quaterniond frame =
        (parent < 0 ? Quaterniond::Identity() : posed.rotation[size_t(parent)]) *
        m.restLocal[size_t(joint)];
    key.value = (frame.conjugate() * turn * frame * key.value).normalized();
}

}  // namespace inkrig::anim::detail
