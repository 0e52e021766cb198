#include "inkrig/rig/compute_weights.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "heat_weights.h"

namespace inkrig::rig {
namespace {

double smoothstep(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

double segmentDistance(const Vec2& a, const Vec2& b, const Vec2& p, double* t = nullptr) {
    const Vec2 ab = b - a;
    const double l2 = ab.squaredNorm();
    const double s = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    if (t)
        *t = s;
    return (a + s * ab - p).norm();
}

// Per-node facts about the joints around it.
struct JointMap {
    std::vector<int> jointAt;           // node → joint index or -1
    std::vector<int> driving;           // node → nearest joint at or above it
    std::vector<int> childJoint;        // node → nearest joint strictly below it, or -1
    std::vector<double> childDistance;  // arc length from the node down to childJoint
};

JointMap mapJoints(const SpineTree& tree, const Skeleton& skeleton) {
    const size_t N = tree.parent.size();
    JointMap map;
    map.jointAt.assign(N, -1);
    map.driving.assign(N, 0);
    map.childJoint.assign(N, -1);
    map.childDistance.assign(N, std::numeric_limits<double>::infinity());
    for (int j = 0; j < static_cast<int>(skeleton.joints.size()); ++j)
        map.jointAt[skeleton.joints[j].node] = j;
    for (int n : tree.order) {
        const int p = tree.parent[n];
        map.driving[n] = map.jointAt[n] >= 0 ? map.jointAt[n] : p >= 0 ? map.driving[p] : 0;
    }
    for (auto it = tree.order.rbegin(); it != tree.order.rend(); ++it) {
        const int n = *it;
        for (int c : tree.children[n]) {
            const double edge = tree.distance[c] - tree.distance[n];
            const int joint = map.jointAt[c] >= 0 ? map.jointAt[c] : map.childJoint[c];
            const double distance = map.jointAt[c] >= 0 ? edge : map.childDistance[c] + edge;
            if (joint >= 0 && distance < map.childDistance[n]) {
                map.childJoint[n] = joint;
                map.childDistance[n] = distance;
            }
        }
    }
    return map;
}

// Where a bound point sits relative to the joints: the joint carrying it, the one above and
// the nearest one below, with arc-length distances to both.
struct Placement {
    int joint = 0;
    int above = -1;
    double fromJoint = 0.0;  // down from `joint`
    int below = -1;
    double toBelow = std::numeric_limits<double>::infinity();
};

Placement place(const Binding& b, const SpineTree& tree, const Skeleton& skeleton,
                const JointMap& map) {
    Placement p;
    const int d = b.node;
    const bool aboveJointAtNode =
        map.jointAt[d] >= 0 && b.arc < tree.distance[d] && tree.parent[d] >= 0;
    if (aboveJointAtNode) {
        p.joint = map.driving[tree.parent[d]];
        p.below = map.jointAt[d];
        p.toBelow = tree.distance[d] - b.arc;
    } else {
        p.joint = map.driving[d];
        p.below = map.childJoint[d];
        p.toBelow = map.childDistance[d] + (tree.distance[d] - b.arc);
    }
    p.above = skeleton.joints[p.joint].parent;
    p.fromJoint = std::max(0.0, b.arc - tree.distance[skeleton.joints[p.joint].node]);
    return p;
}

}  // namespace

std::vector<Binding> bindToSpine(const geometry::ShapeModel& shape, const SpineTree& tree,
                                 const Skeleton& skeleton) {
    const geometry::PrunedAxis& axis = shape.prunedAxis;
    const geometry::Surface& surface = shape.surface;
    const int P = static_cast<int>(shape.triangulation.points.size());
    // Contour samples have no node of their own: they take the nearest node joined to them.
    std::vector<int> contourNode(P, -1);
    for (const auto& t : axis.spineTriangles) {
        for (int a : t) {
            if (a >= P)
                continue;
            for (int v : t) {
                if (v < P)
                    continue;
                const int n = v - P;
                const Vec2& c = shape.triangulation.points[a];
                if (contourNode[a] < 0 ||
                    (axis.nodes[n].position - c).squaredNorm() <
                        (axis.nodes[contourNode[a]].position - c).squaredNorm())
                    contourNode[a] = n;
            }
        }
    }
    const JointMap map = mapJoints(tree, skeleton);
    std::vector<Binding> bindings(surface.positions.size());
    for (size_t v = 0; v < bindings.size(); ++v) {
        const geometry::VertexOrigin& origin = surface.origins[v];
        int n = origin.axisNode >= 0 ? origin.axisNode : contourNode[origin.contourPoint];
        if (n < 0)
            n = tree.root;
        const Vec2 p = surface.positions[v].head<2>();
        // The closest point on the tree edges at the node.
        Binding best{n, tree.distance[n], 0};
        double bestDistance = (axis.nodes[n].position - p).norm();
        auto tryEdge = [&](int upper, int lower) {
            double t = 0.0;
            const double d =
                segmentDistance(axis.nodes[upper].position, axis.nodes[lower].position, p, &t);
            if (d < bestDistance) {
                bestDistance = d;
                best.node = lower;
                best.arc = tree.distance[upper] + t * (tree.distance[lower] - tree.distance[upper]);
            }
        };
        if (tree.parent[n] >= 0)
            tryEdge(tree.parent[n], n);
        for (int c : tree.children[n])
            tryEdge(n, c);
        best.joint = place(best, tree, skeleton, map).joint;
        bindings[v] = best;
    }
    return bindings;
}

SkinWeights computeWeights(const geometry::ShapeModel& shape, const SpineTree& tree,
                           const Skeleton& skeleton, const std::vector<Binding>& bindings,
                           const WeightParams& params, std::shared_ptr<const HeatSystem>* heat) {
    if (params.method == WeightMethod::Heat) {
        std::shared_ptr<const HeatSystem> once;
        // A surface the solver cannot factorise (none the pipeline makes) keeps the falloff.
        if (SkinWeights weights =
                computeHeatWeights(shape, tree, skeleton, bindings, heat ? *heat : once);
            !weights.joints.empty())
            return weights;
    }
    const geometry::PrunedAxis& axis = shape.prunedAxis;
    const JointMap map = mapJoints(tree, skeleton);
    const int J = static_cast<int>(skeleton.joints.size());

    // Blend half-width at each joint: the part's radius there × blend, at most half the way to
    // the neighbouring joints, so the zones of two joints never overlap.
    std::vector<double> halfWidth(J, 0.0);
    for (int j = 1; j < J; ++j) {
        const Joint& joint = skeleton.joints[j];
        const double up =
            tree.distance[joint.node] - tree.distance[skeleton.joints[joint.parent].node];
        const double down = map.childDistance[joint.node];
        halfWidth[j] = std::min({params.blend * axis.radius[joint.node], 0.5 * up, 0.5 * down});
    }
    // The paper's rule measures the distance to each joint's bones.
    std::vector<std::vector<std::pair<Vec2, Vec2>>> boneSegments(J);
    if (params.method == WeightMethod::Paper) {
        for (const Bone& bone : skeleton.bones)
            for (size_t i = 0; i + 1 < bone.nodes.size(); ++i)
                boneSegments[bone.joint].push_back(
                    {axis.nodes[bone.nodes[i]].position, axis.nodes[bone.nodes[i + 1]].position});
    }
    auto boneDistance = [&](int joint, const Vec2& p) {
        double best = (skeleton.joints[joint].position.head<2>() - p).norm();
        for (const auto& [a, b] : boneSegments[joint])
            best = std::min(best, segmentDistance(a, b, p));
        return best;
    };

    SkinWeights result;
    result.joints.resize(bindings.size());
    result.weights.resize(bindings.size());
    for (size_t v = 0; v < bindings.size(); ++v) {
        const Placement p = place(bindings[v], tree, skeleton, map);
        double wAbove = 0.0, wBelow = 0.0;
        const bool nearAbove = p.above >= 0 && p.fromJoint < halfWidth[p.joint];
        const bool nearBelow = p.below >= 0 && p.toBelow < halfWidth[p.below];
        if (params.method != WeightMethod::Paper) {
            if (nearAbove)
                wAbove = 1.0 - smoothstep((p.fromJoint + halfWidth[p.joint]) /
                                          (2.0 * halfWidth[p.joint]));
            if (nearBelow)
                wBelow = smoothstep((halfWidth[p.below] - p.toBelow) / (2.0 * halfWidth[p.below]));
        } else if (nearAbove || nearBelow) {
            const Vec2 q = shape.surface.positions[v].head<2>();
            const int other = nearAbove ? p.above : p.below;
            const double own = boneDistance(p.joint, q), theirs = boneDistance(other, q);
            const double share = own + theirs > 0.0 ? own / (own + theirs) : 0.5;
            (nearAbove ? wAbove : wBelow) = share;
        }
        // Weights are multiples of 2⁻¹⁶, exact in float, and the carrying joint takes what is
        // left: the sum is exactly 1 in any order. Largest first.
        std::array<std::pair<float, int>, 3> influences{
            {{0.0f, p.joint},
             {quantizeWeight(wAbove), std::max(p.above, 0)},
             {quantizeWeight(wBelow), std::max(p.below, 0)}}};
        influences[0].first = 1.0f - influences[1].first - influences[2].first;
        std::sort(influences.begin(), influences.end(),
                  [](const auto& a, const auto& b) { return a.first > b.first; });
        auto& joints = result.joints[v];
        auto& weights = result.weights[v];
        joints.fill(0);
        weights.fill(0.0f);
        for (int k = 0; k < 3; ++k) {
            if (influences[k].first <= 0.0f)
                continue;
            joints[k] = static_cast<std::uint16_t>(influences[k].second);
            weights[k] = influences[k].first;
        }
    }
    return result;
}

std::vector<float> SkinWeights::of(int joint) const {
    std::vector<float> result(joints.size(), 0.0f);
    for (size_t v = 0; v < joints.size() && v < weights.size(); ++v)
        for (size_t k = 0; k < size_t(kMaxInfluences); ++k)
            if (joints[v][k] == joint && weights[v][k] > 0.0f)
                result[v] += weights[v][k];
    return result;
}

std::string SkinWeights::validate(int jointCount) const {
    if (joints.size() != weights.size())
        return "joints and weights differ in length";
    for (size_t v = 0; v < weights.size(); ++v) {
        float sum = 0.0f;
        for (int k = 0; k < kMaxInfluences; ++k) {
            const float w = weights[v][k];
            if (!(w >= 0.0f))
                return "vertex " + std::to_string(v) + " has a negative weight";
            if (joints[v][k] >= jointCount)
                return "vertex " + std::to_string(v) + " names a joint that does not exist";
            if (k > 0 && w > weights[v][k - 1])
                return "vertex " + std::to_string(v) + " weights are not sorted";
            if (w == 0.0f && joints[v][k] != 0)
                return "vertex " + std::to_string(v) + " has an unused slot with a joint";
            sum += w;
        }
        if (sum != 1.0f)
            return "vertex " + std::to_string(v) + " weights sum to " + std::to_string(sum);
    }
    return {};
}

WeightJumps measureWeightJumps(const std::vector<geometry::Tri>& triangles,
                               const SkinWeights& weights) {
    WeightJumps jumps;
    for (const geometry::Tri& t : triangles)
        for (int k = 0; k < 3; ++k) {
            const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
            // A closed surface holds each edge once in each direction.
            if (a >= b || size_t(b) >= weights.joints.size())
                continue;
            std::array<std::pair<int, double>, 2 * kMaxInfluences> difference{};
            int used = 0;
            auto add = [&](int joint, double w) {
                for (int i = 0; i < used; ++i)
                    if (difference[size_t(i)].first == joint) {
                        difference[size_t(i)].second += w;
                        return;
                    }
                difference[size_t(used++)] = {joint, w};
            };
            for (int i = 0; i < kMaxInfluences; ++i) {
                add(weights.joints[size_t(a)][size_t(i)], weights.weights[size_t(a)][size_t(i)]);
                add(weights.joints[size_t(b)][size_t(i)],
                    -double(weights.weights[size_t(b)][size_t(i)]));
            }
            double l1 = 0.0;
            for (int i = 0; i < used; ++i)
                l1 += std::abs(difference[size_t(i)].second);
            const double jump = 0.5 * l1;
            ++jumps.edges;
            jumps.largest = std::max(jumps.largest, jump);
            jumps.overHalf += jump > 0.5;
            jumps.overNineTenths += jump > 0.9;
        }
    return jumps;
}

}  // namespace inkrig::rig
