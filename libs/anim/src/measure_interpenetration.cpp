#include "inkrig/anim/measure_interpenetration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/rig/pose.h"
#include "inkrig/rig/skin_mesh.h"

namespace inkrig::anim {
namespace {

using Eigen::Vector3d;

// A bounding-volume tree over the triangles, built once at rest; each frame refits what a
// node sums up of its triangles: the area-weighted normal (a dipole's moment), the
// area-weighted centre, and a radius about that centre that holds them all.
class WindingTree {
public:
    explicit WindingTree(const std::vector<std::array<int, 3>>& triangles) : m_triangles(triangles) {
        m_order.resize(triangles.size());
        for (size_t t = 0; t < triangles.size(); ++t)
            m_order[t] = int(t);
    }

    // Rest positions give the tree its shape; positions then change, the shape stays.
    void build(const std::vector<Vector3d>& positions) {
        std::vector<Vector3d> centres(m_triangles.size());
        for (size_t t = 0; t < m_triangles.size(); ++t)
            centres[t] = (positions[size_t(m_triangles[t][0])] + positions[size_t(m_triangles[t][1])] +
                          positions[size_t(m_triangles[t][2])]) /
                         3.0;
        m_nodes.clear();
        m_nodes.reserve(2 * m_triangles.size() / kLeaf + 2);
        split(0, int(m_triangles.size()), centres);
    }

    void refit(const std::vector<Vector3d>& positions) {
        m_positions = &positions;
        for (size_t n = m_nodes.size(); n-- > 0;) {
            Node& node = m_nodes[n];
            if (node.left < 0) {
                node.normal.setZero();
                Vector3d centre = Vector3d::Zero();
                double area = 0.0;
                for (int k = node.first; k < node.first + node.count; ++k) {
                    const auto& t = m_triangles[size_t(m_order[size_t(k)])];
                    const Vector3d& a = positions[size_t(t[0])];
                    const Vector3d& b = positions[size_t(t[1])];
                    const Vector3d& c = positions[size_t(t[2])];
                    const Vector3d n2 = 0.5 * (b - a).cross(c - a);
                    const double w = n2.norm();
                    node.normal += n2;
                    centre += w * (a + b + c) / 3.0;
                    area += w;
                }
                node.area = area;
                node.centre = area > 0.0 ? Vector3d(centre / area)
                                         : positions[size_t(m_triangles[size_t(m_order[size_t(node.first)])][0])];
                double radius = 0.0;
                for (int k = node.first; k < node.first + node.count; ++k)
                    for (int v : m_triangles[size_t(m_order[size_t(k)])])
                        radius = std::max(radius, (positions[size_t(v)] - node.centre).norm());
                node.radius = radius;
            } else {
                const Node& l = m_nodes[size_t(node.left)];
                const Node& r = m_nodes[size_t(node.right)];
                node.normal = l.normal + r.normal;
                node.area = l.area + r.area;
                node.centre = node.area > 0.0 ? Vector3d((l.area * l.centre + r.area * r.centre) / node.area)
                                              : Vector3d(0.5 * (l.centre + r.centre));
                node.radius = std::max(l.radius + (l.centre - node.centre).norm(),
                                       r.radius + (r.centre - node.centre).norm());
            }
        }
    }

    // The generalized winding number at q: 1 inside a closed, outward surface, 0 outside.
    double windingNumber(const Vector3d& q) const {
        double sum = 0.0;
        int stack[128];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& node = m_nodes[size_t(stack[--top])];
            const Vector3d d = node.centre - q;
            const double distance = d.norm();
            if (distance > kFar * node.radius && node.radius > 0.0) {
                // Far: the cluster as a dipole.
                sum += d.dot(node.normal) / (distance * distance * distance);
                continue;
            }
            if (node.left < 0 || top + 2 > 128) {
                for (int k = node.first; k < node.first + node.count; ++k)
                    sum += solidAngle(m_triangles[size_t(m_order[size_t(k)])], q);
                continue;
            }
            stack[top++] = node.left;
            stack[top++] = node.right;
        }
        return sum / (4.0 * std::numbers::pi);
    }

private:
    static constexpr int kLeaf = 8;
    static constexpr double kFar = 1.5;

    struct Node {
        int first = 0, count = 0;
        int left = -1, right = -1;
        Vector3d normal = Vector3d::Zero();
        Vector3d centre = Vector3d::Zero();
        double area = 0.0;
        double radius = 0.0;
    };

    int split(int first, int count, const std::vector<Vector3d>& centres) {
        const int index = int(m_nodes.size());
        m_nodes.push_back({first, count, -1, -1});
        if (count <= kLeaf)
            return index;
        Eigen::AlignedBox3d box;
        for (int k = first; k < first + count; ++k)
            box.extend(centres[size_t(m_order[size_t(k)])]);
        Eigen::Index axis = 0;
        box.sizes().maxCoeff(&axis);
        const int middle = first + count / 2;
        std::nth_element(m_order.begin() + first, m_order.begin() + middle,
                         m_order.begin() + first + count, [&](int a, int b) {
                             return centres[size_t(a)][axis] < centres[size_t(b)][axis];
                         });
        const int left = split(first, middle - first, centres);
        const int right = split(middle, first + count - middle, centres);
        m_nodes[size_t(index)].left = left;
        m_nodes[size_t(index)].right = right;
        return index;
    }

    // The signed solid angle of a triangle seen from q (Van Oosterom and Strackee).
    double solidAngle(const std::array<int, 3>& t, const Vector3d& q) const {
        const Vector3d a = (*m_positions)[size_t(t[0])] - q;
        const Vector3d b = (*m_positions)[size_t(t[1])] - q;
        const Vector3d c = (*m_positions)[size_t(t[2])] - q;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double det = a.dot(b.cross(c));
        const double div = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
        if (det == 0.0 && div == 0.0)
            return 0.0;
        return 2.0 * std::atan2(det, div);
    }

    const std::vector<std::array<int, 3>>& m_triangles;
    std::vector<int> m_order;
    std::vector<Node> m_nodes;
    const std::vector<Vector3d>* m_positions = nullptr;
};

}  // namespace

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
    std::vector<Vector3d> positions(surface.positions.begin(), surface.positions.end());
    WindingTree tree(surface.triangles);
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
            positions[v] = Vector3d(skinned[3 * v], skinned[3 * v + 1], skinned[3 * v + 2]);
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
