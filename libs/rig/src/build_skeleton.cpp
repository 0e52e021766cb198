#include "inkrig/rig/build_skeleton.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace inkrig::rig {
namespace {

const Vec3 kSketchNormal = Vec3::UnitZ();

Vec3 lift(const Vec2& p) {
    return Vec3(p.x(), p.y(), 0.0);
}

// Frames along a path of axis nodes. The chordal axis zig-zags at the scale of the contour
// sampling, so each tangent spans about the part's radius on either side of its node.
std::vector<BoneFrame> framesAlong(const geometry::PrunedAxis& axis,
                                   const std::vector<int>& nodes) {
    const size_t count = nodes.size();
    std::vector<double> arc(count, 0.0);
    for (size_t i = 1; i < count; ++i)
        arc[i] =
            arc[i - 1] + (axis.nodes[nodes[i]].position - axis.nodes[nodes[i - 1]].position).norm();
    std::vector<BoneFrame> frames(count);
    for (size_t i = 0; i < count; ++i) {
        const double window = axis.radius[nodes[i]];
        // behind: the last node at least a window back (else the first), ahead: the first at
        // least a window on (else the last). Found by bisection, not by walking: a wide part
        // has thousands of nodes in its window.
        const auto first = arc.begin();
        const size_t back =
            size_t(std::partition_point(first, first + ptrdiff_t(i) + 1,
                                        [&](double a) { return arc[i] - a >= window; }) -
                   first);
        const size_t behind = back > 0 ? back - 1 : 0;
        const size_t on =
            size_t(std::partition_point(first + ptrdiff_t(i), arc.end(),
                                        [&](double a) { return a - arc[i] < window; }) -
                   first);
        const size_t ahead = std::min(on, count - 1);
        Vec2 direction = axis.nodes[nodes[ahead]].position - axis.nodes[nodes[behind]].position;
        if (!(direction.squaredNorm() > 0.0))
            direction = Vec2(1, 0);  // a bone of one node
        BoneFrame& f = frames[i];
        f.position = lift(axis.nodes[nodes[i]].position);
        f.tangent = lift(direction.normalized());
        f.normal = kSketchNormal;
        f.binormal = f.normal.cross(f.tangent);
        f.arcLength = arc[i];
        f.radius = axis.radius[nodes[i]];
    }
    return frames;
}

// The surface's front vertices in a 2D k-d tree whose nodes know their subtree's box and
// highest point: the highest point within a disc skips each subtree outside the disc or no
// higher than the best so far, and takes a subtree inside the disc whole. A frame of a wide
// part (a radius of thousands of samples) costs about its disc's rim, not its area.
class HeightTree {
public:
    explicit HeightTree(const geometry::Surface& surface) {
        for (const Vec3& p : surface.positions)
            if (p.z() > 0.0)
                m_points.push_back(p);
        m_boxes.resize(m_points.size());
        m_highest.resize(m_points.size());
        build(0, int(m_points.size()), 0);
    }

    /// The highest z of the points within `radius` of `centre` (inclusive); 0 when none.
    double highestWithin(const Vec2& centre, double radius) const {
        double best = 0.0;
        search(0, int(m_points.size()), centre, radius * radius, best);
        return best;
    }

private:
    // Ranges this small are leaves, searched point by point.
    static constexpr int kLeaf = 8;

    void build(int begin, int end, int depth) {
        if (begin >= end)
            return;
        const int middle = (begin + end) / 2;
        if (end - begin <= kLeaf) {
            Eigen::AlignedBox2d box;
            double highest = 0.0;
            for (int i = begin; i < end; ++i) {
                box.extend(m_points[size_t(i)].head<2>());
                highest = std::max(highest, m_points[size_t(i)].z());
            }
            m_boxes[size_t(middle)] = box;
            m_highest[size_t(middle)] = highest;
            return;
        }
        const int axis = depth % 2;
        std::nth_element(m_points.begin() + begin, m_points.begin() + middle,
                         m_points.begin() + end,
                         [axis](const Vec3& a, const Vec3& b) { return a[axis] < b[axis]; });
        build(begin, middle, depth + 1);
        build(middle + 1, end, depth + 1);
        Eigen::AlignedBox2d box(m_points[size_t(middle)].head<2>());
        double highest = m_points[size_t(middle)].z();
        for (const auto& [from, to] : {std::pair{begin, middle}, std::pair{middle + 1, end}})
            if (from < to) {
                box.extend(m_boxes[size_t((from + to) / 2)]);
                highest = std::max(highest, m_highest[size_t((from + to) / 2)]);
            }
        m_boxes[size_t(middle)] = box;
        m_highest[size_t(middle)] = highest;
    }

    void search(int begin, int end, const Vec2& centre, double radius2, double& best) const {
        if (begin >= end)
            return;
        const int middle = (begin + end) / 2;
        const Eigen::AlignedBox2d& box = m_boxes[size_t(middle)];
        if (m_highest[size_t(middle)] <= best || box.squaredExteriorDistance(centre) > radius2)
            return;
        const Vec2 far = (centre - box.min()).cwiseAbs().cwiseMax((centre - box.max()).cwiseAbs());
        if (far.squaredNorm() <= radius2) {
            best = m_highest[size_t(middle)];
            return;
        }
        if (end - begin <= kLeaf) {
            for (int i = begin; i < end; ++i)
                if (const Vec3& p = m_points[size_t(i)];
                    (p.head<2>() - centre).squaredNorm() <= radius2)
                    best = std::max(best, p.z());
            return;
        }
        const Vec3& p = m_points[size_t(middle)];
        if ((p.head<2>() - centre).squaredNorm() <= radius2)
            best = std::max(best, p.z());
        search(begin, middle, centre, radius2, best);
        search(middle + 1, end, centre, radius2, best);
    }

    std::vector<Vec3> m_points;  // reordered into the tree: a range's median is its node
    std::vector<Eigen::AlignedBox2d> m_boxes;  // per node: its subtree's box in the plane
    std::vector<double> m_highest;             // per node: its subtree's highest z
};

// Each frame's thickness: the highest surface point over the frame's point, within half the
// part's radius of it (the surface is symmetric about the sketch plane).
void measureThickness(const geometry::Surface& surface, std::vector<Bone>& bones) {
    const HeightTree tree(surface);
    for (Bone& bone : bones)
        for (BoneFrame& f : bone.frames) {
            const double highest =
                tree.highestWithin(f.position.head<2>(), std::max(0.5 * f.radius, 1e-9));
            f.thickness = highest > 0.0 ? highest : f.radius;
        }
}

}  // namespace

Skeleton buildSkeleton(const geometry::ShapeModel& shape, const SpineTree& tree,
                       const std::vector<JointSite>& sites, const JointTypeParams& params) {
    const geometry::PrunedAxis& axis = shape.prunedAxis;
    Skeleton skeleton;
    std::vector<int> jointAt(axis.nodes.size(), -1);
    for (const JointSite& site : sites) {
        jointAt[site.node] = static_cast<int>(skeleton.joints.size());
        Joint joint;
        joint.node = site.node;
        joint.origin = site.origin;
        joint.position = lift(axis.nodes[site.node].position);
        skeleton.joints.push_back(joint);
    }
    // Parents: the nearest joint up the tree. Sites come in pre-order, so parents come first.
    for (Joint& joint : skeleton.joints) {
        int up = tree.parent[joint.node];
        while (up >= 0 && jointAt[up] < 0)
            up = tree.parent[up];
        joint.parent = up >= 0 ? jointAt[up] : -1;
    }

    // Bones: from each joint down its region to every joint or leaf that ends it.
    for (int j = 0; j < static_cast<int>(skeleton.joints.size()); ++j) {
        std::vector<std::vector<int>> stack{{skeleton.joints[j].node}};
        while (!stack.empty()) {
            std::vector<int> path = std::move(stack.back());
            stack.pop_back();
            // Along a part without a fork the path grows in place: copying it at every node
            // was quadratic in the part's length (minutes for a drawing with long spikes).
            auto ends = [&](int last) {
                return (path.size() > 1 && jointAt[last] >= 0) || tree.children[last].empty();
            };
            while (!ends(path.back()) && tree.children[path.back()].size() == 1)
                path.push_back(tree.children[path.back()].front());
            const int last = path.back();
            if (ends(last)) {
                Bone bone;
                bone.joint = j;
                bone.endJoint = path.size() > 1 ? jointAt[last] : -1;
                bone.frames = framesAlong(axis, path);
                bone.nodes = std::move(path);
                bone.length = bone.frames.back().arcLength;
                skeleton.bones.push_back(std::move(bone));
                continue;
            }
            const auto& children = tree.children[last];
            for (auto it = children.rbegin(); it != children.rend(); ++it) {
                std::vector<int> next = path;
                next.push_back(*it);
                stack.push_back(std::move(next));
            }
        }
    }

    measureThickness(shape.surface, skeleton.bones);
    // Orientation: x along the joint's longest bone, z the sketch normal. The root keeps the
    // model's axes.
    std::vector<double> longest(skeleton.joints.size(), -1.0);
    for (const Bone& bone : skeleton.bones) {
        Joint& joint = skeleton.joints[bone.joint];
        if (joint.parent < 0 || bone.length <= longest[bone.joint] || bone.frames.size() < 2)
            continue;
        longest[bone.joint] = bone.length;
        const Vec3 x = bone.frames.front().tangent;
        Eigen::Matrix3d basis;
        basis.col(0) = x;
        basis.col(1) = kSketchNormal.cross(x);
        basis.col(2) = kSketchNormal;
        joint.orientation = Eigen::Quaterniond(basis).normalized();
    }

    // Types: a long unbranched part is a hinge about the sketch normal (it bends in the
    // drawing, like a finger or a leg); a compact or branching part is a ball joint.
    for (int j = 0; j < static_cast<int>(skeleton.joints.size()); ++j) {
        Joint& joint = skeleton.joints[j];
        if (joint.parent < 0) {
            joint.type = JointType::Ball;
        } else if (joint.origin == JointOrigin::Chain) {
            joint.type = JointType::Hinge;
        } else {
            // The part's length against its mean width, over the joint's bones; a part that
            // forks (several bones) is not a simple finger or leg.
            int bones = 0, nodes = 0;
            double length = 0.0, width = 0.0;
            for (const Bone& bone : skeleton.bones) {
                if (bone.joint != j)
                    continue;
                ++bones;
                length = std::max(length, bone.length);
                for (int n : bone.nodes)
                    width += 2.0 * axis.radius[n];
                nodes += static_cast<int>(bone.nodes.size());
            }
            width /= std::max(nodes, 1);
            const bool longAndThin = bones == 1 && length >= params.hingeAspect * width;
            joint.type = longAndThin ? JointType::Hinge : JointType::Ball;
        }
        if (joint.type == JointType::Hinge) {
            const double range =
                joint.origin == JointOrigin::Chain ? params.chainLimit : params.hingeLimit;
            joint.limits = {-range, range, 0.0, 0.0};
        } else {
            joint.limits = {0.0, 0.0, params.ballSwing, params.ballTwist};
        }
    }

    // Names: the root, then limbs round the body. A joint continues its parent's limb when it
    // is the parent's first child joint; otherwise it starts a new limb.
    std::vector<int> limb(skeleton.joints.size(), 0), index(skeleton.joints.size(), 0);
    std::vector<int> childCount(skeleton.joints.size(), 0);
    int limbs = 0;
    for (int j = 0; j < static_cast<int>(skeleton.joints.size()); ++j) {
        Joint& joint = skeleton.joints[j];
        if (joint.parent < 0) {
            joint.name = "root";
            continue;
        }
        const int p = joint.parent;
        if (skeleton.joints[p].parent < 0 || childCount[p] > 0) {
            limb[j] = ++limbs;
            index[j] = 1;
        } else {
            limb[j] = limb[p];
            index[j] = index[p] + 1;
        }
        ++childCount[p];
        joint.name = "limb_" + std::to_string(limb[j]) + "_joint_" + std::to_string(index[j]);
    }
    return skeleton;
}

std::vector<std::vector<int>> limbChains(const Skeleton& skeleton) {
    const size_t n = skeleton.joints.size();
    std::vector<int> firstChild(n, -1);
    for (size_t j = 1; j < n; ++j) {
        const int p = skeleton.joints[j].parent;
        if (p >= 0 && firstChild[size_t(p)] < 0)
            firstChild[size_t(p)] = int(j);
    }
    std::vector<std::vector<int>> limbs;
    for (size_t j = 1; j < n; ++j) {
        if (skeleton.joints[j].parent != 0)
            continue;
        std::vector<int> chain;
        for (int k = int(j); k >= 0; k = firstChild[size_t(k)])
            chain.push_back(k);
        limbs.push_back(std::move(chain));
    }
    return limbs;
}

std::vector<int> limbOfJoints(const Skeleton& skeleton,
                              const std::vector<std::vector<int>>& limbs) {
    std::vector<int> limb(skeleton.joints.size(), -1);
    for (size_t l = 0; l < limbs.size(); ++l)
        for (int j : limbs[l])
            limb[size_t(j)] = int(l);
    // Parents come first: a branch takes its parent's limb.
    for (size_t j = 1; j < limb.size(); ++j)
        if (limb[j] < 0 && skeleton.joints[j].parent > 0)
            limb[j] = limb[size_t(skeleton.joints[j].parent)];
    return limb;
}

std::vector<double> jointRadii(const Skeleton& skeleton) {
    std::vector<double> radius(skeleton.joints.size(), 0.0);
    for (const Bone& bone : skeleton.bones)
        if (!bone.frames.empty() && bone.joint >= 0 && size_t(bone.joint) < radius.size())
            radius[size_t(bone.joint)] =
                std::max(radius[size_t(bone.joint)], bone.frames.front().radius);
    return radius;
}

std::vector<Vec3> restBoneEnds(const Skeleton& skeleton) {
    std::vector<Vec3> ends(skeleton.joints.size());
    std::vector<double> longest(skeleton.joints.size(), -1.0);
    for (size_t j = 0; j < skeleton.joints.size(); ++j)
        ends[j] = skeleton.joints[j].position;
    for (const Bone& bone : skeleton.bones)
        if (bone.joint >= 0 && size_t(bone.joint) < ends.size() && !bone.frames.empty() &&
            bone.length > longest[size_t(bone.joint)]) {
            longest[size_t(bone.joint)] = bone.length;
            ends[size_t(bone.joint)] = bone.frames.back().position;
        }
    return ends;
}

std::string Skeleton::validate() const {
    if (joints.empty())
        return "the skeleton has no joint";
    std::set<std::string> names;
    for (int j = 0; j < static_cast<int>(joints.size()); ++j) {
        const Joint& joint = joints[j];
        if ((j == 0) != (joint.parent < 0))
            return "joint " + std::to_string(j) + ": only the first joint may be the root";
        if (joint.parent >= j)
            return "joint " + std::to_string(j) + " comes before its parent";
        if (joint.name.empty() || !names.insert(joint.name).second)
            return "joint name '" + joint.name + "' is empty or repeated";
        if (joint.type == JointType::Hinge &&
            !(joint.limits.minAngle <= 0.0 && 0.0 <= joint.limits.maxAngle))
            return "joint " + joint.name + ": hinge limits do not contain 0";
        if (joint.type == JointType::Ball &&
            !(joint.limits.swing >= 0.0 && joint.limits.twist >= 0.0))
            return "joint " + joint.name + ": negative ball limits";
    }
    for (const Bone& bone : bones) {
        if (bone.joint < 0 || bone.joint >= static_cast<int>(joints.size()))
            return "a bone has no valid joint";
        if (bone.endJoint >= 0 && joints[bone.endJoint].parent != bone.joint)
            return "a bone ends at a joint that is not a child of its own";
        if (bone.frames.size() != bone.nodes.size())
            return "a bone's frames do not match its nodes";
        for (const BoneFrame& f : bone.frames) {
            const bool unit = std::abs(f.tangent.norm() - 1) < 1e-9 &&
                              std::abs(f.normal.norm() - 1) < 1e-9 &&
                              std::abs(f.binormal.norm() - 1) < 1e-9;
            const bool orthogonal = std::abs(f.tangent.dot(f.normal)) < 1e-9 &&
                                    std::abs(f.tangent.dot(f.binormal)) < 1e-9;
            if (!unit || !orthogonal)
                return "a bone frame is not orthonormal";
            if (!(f.radius >= 0.0 && f.thickness >= 0.0) || !std::isfinite(f.radius) ||
                !std::isfinite(f.thickness))
                return "a bone frame's radius or thickness is negative or not finite";
        }
    }
    return {};
}

}  // namespace inkrig::rig
