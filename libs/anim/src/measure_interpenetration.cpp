#include "inkrig/anim/measure_interpenetration.h"

#include <algorithm>
#include <cmath>

#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/geometry/winding_tree.h"
#include "inkrig/rig/pose.h"
#include "inkrig/rig/skin_mesh.h"

namespace inkrig::anim {

Result<Interpenetration> measureInterpenetration(const geometry::Surface& surface,
                                                 const rig::ShapeRig& rig, const Clip& clip,
                                                 const InterpenetrationParams& params) {
    const rig::Skeleton& skeleton = rig.skeleton;
    if (std::string problem = skeleton.validate(); !problem.empty())
        return fail(ErrorCode::InvalidParameter, "skeleton: " + problem);
    if (std::string problem = clip.validate(skeleton.joints.size()); !problem.empty())
        return fail(ErrorCode::InvalidParameter, "clip: " + problem);
    if (rig.weights.joints.size() != surface.positions.size())
        return fail(ErrorCode::InvalidParameter, "the weights do not fit the surface");
    if (params.frameStride < 1 || !(params.insideAbove > 0.0 && params.insideAbove < 1.5) ||
        !(params.jointRadii >= 0.0))
        return fail(ErrorCode::InvalidParameter, "interpenetration parameters out of range");

    // The limb of each joint, and each joint's radius (its bone's at the joint).
    const size_t joints = skeleton.joints.size();
    const std::vector<CharacterLimb> limbs = findCharacterLimbs(skeleton);
    std::vector<std::vector<int>> chains;
    for (const CharacterLimb& limb : limbs)
        chains.push_back(limb.joints);
    const std::vector<int> part = rig::limbOfJoints(skeleton, chains);
    const std::vector<double> jointRadius = rig::jointRadii(skeleton);

    std::vector<int> counted, countedLimb;
    for (size_t v = 0; v < surface.positions.size(); ++v) {
        const auto& w = rig.weights.weights[v];
        const size_t strongest = size_t(std::max_element(w.begin(), w.end()) - w.begin());
        const int joint = rig.weights.joints[v][strongest];
        if (joint < 0 || size_t(joint) >= joints || part[size_t(joint)] < 0)
            continue;
        bool nearJoint = false;
        for (int limbJoint : limbs[size_t(part[size_t(joint)])].joints)
            nearJoint = nearJoint || (surface.positions[v] - skeleton.joints[size_t(limbJoint)].position)
                                             .norm() < params.jointRadii * jointRadius[size_t(limbJoint)];
        if (!nearJoint) {
            counted.push_back(int(v));
            countedLimb.push_back(part[size_t(joint)]);
        }
    }

    Interpenetration result;
    result.limbVertices = counted.size();
    result.limbWorst.assign(limbs.size(), 0.0);
    result.limbWorstTime.assign(limbs.size(), 0.0);
    std::vector<size_t> limbCounted(limbs.size(), 0), limbInside(limbs.size(), 0);
    for (int l : countedLimb)
        ++limbCounted[size_t(l)];
    const rig::SkinningMesh mesh = rig::SkinningMesh::from(surface, rig.weights);
    std::vector<rig::Vec3> positions(surface.positions.begin(), surface.positions.end());
    geometry::WindingTree tree(surface.triangles);
    tree.build(positions);
    std::vector<float> skinned(mesh.positions.size());
    const std::vector<bool> hinge = hingeJoints(skeleton);
    rig::Pose pose;
    const size_t frames = size_t(std::floor(clip.length * clip.framesPerSecond + 1e-9)) + 1;
    double sum = 0.0;
    for (size_t f = 0; f < frames; f += params.frameStride) {
        const double time = double(f) / clip.framesPerSecond;
        samplePose(clip, hinge, time, pose);
        const auto matrices = rig::skinningMatrices(skeleton, pose);
        rig::skinLinear(mesh, matrices, skinned.data());
        for (size_t v = 0; v < positions.size(); ++v)
            positions[v] = rig::Vec3(skinned[3 * v], skinned[3 * v + 1], skinned[3 * v + 2]);
        tree.refit(positions);
        size_t inside = 0;
        std::fill(limbInside.begin(), limbInside.end(), 0);
        for (size_t k = 0; k < counted.size(); ++k)
            if (tree.windingNumber(positions[size_t(counted[k])]) > params.insideAbove) {
                ++inside;
                ++limbInside[size_t(countedLimb[k])];
            }
        for (size_t l = 0; l < limbs.size(); ++l)
            if (limbCounted[l] > 0 &&
                double(limbInside[l]) / double(limbCounted[l]) > result.limbWorst[l]) {
                result.limbWorst[l] = double(limbInside[l]) / double(limbCounted[l]);
                result.limbWorstTime[l] = time;
            }
        const double share = counted.empty() ? 0.0 : double(inside) / double(counted.size());
        result.times.push_back(time);
        result.inside.push_back(share);
        sum += share;
        if (share > result.worst || result.inside.size() == 1) {
            result.worst = share;
            result.worstTime = time;
        }
    }
    result.mean = result.inside.empty() ? 0.0 : sum / double(result.inside.size());
    return result;
}

}  // namespace inkrig::anim
