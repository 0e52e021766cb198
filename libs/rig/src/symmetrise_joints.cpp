#include "inkrig/rig/symmetrise_joints.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "inkrig/geometry/nearest_sample_tree.h"

namespace inkrig::rig {
namespace {

Vec2 mirrored(const Vec2& p, double x) {
    return {2.0 * x - p.x(), p.y()};
}

// The limbs of a skeleton: from each child of the root along first children (the joint names'
// rule), with the end of the last bone as the tip.
struct Limb {
    std::vector<int> joints;
    Vec2 tip;
};

std::vector<Limb> limbsOf(const Skeleton& skeleton) {
    const std::vector<Vec3> ends = restBoneEnds(skeleton);
    std::vector<Limb> limbs;
    for (std::vector<int>& chain : limbChains(skeleton)) {
        const Vec2 tip = ends[size_t(chain.back())].head<2>();
        limbs.push_back({std::move(chain), tip});
    }
    return limbs;
}

double diagonal(const geometry::Shape& shape) {
    Eigen::AlignedBox2d box;
    for (const auto& loop : shape.loops)
        for (const Vec2& p : loop)
            box.extend(p);
    return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

// Mirrored limbs: pairs (a, b) whose tips mirror each other, each the other's nearest.
std::vector<std::pair<size_t, size_t>> mirroredLimbs(const std::vector<Limb>& limbs, double axis,
                                                     double reach) {
    std::vector<int> nearest(limbs.size(), -1);
    for (size_t a = 0; a < limbs.size(); ++a) {
        double best = reach;
        for (size_t b = 0; b < limbs.size(); ++b) {
            if (a == b)
                continue;
            const double d = (mirrored(limbs[a].tip, axis) - limbs[b].tip).norm();
            if (d < best) {
                best = d;
                nearest[a] = int(b);
            }
        }
    }
    std::vector<std::pair<size_t, size_t>> pairs;
    for (size_t a = 0; a < limbs.size(); ++a)
        if (nearest[a] > int(a) && nearest[size_t(nearest[a])] == int(a))
            pairs.emplace_back(a, size_t(nearest[a]));
    return pairs;
}

}  // namespace

MirrorAxis findMirrorAxis(const geometry::Shape& shape) {
    MirrorAxis axis;
    if (shape.loops.empty() || shape.loops.front().size() < 3)
        return axis;
    const std::vector<Vec2>& outline = shape.loops.front();
    const double size = diagonal(shape);
    if (!(size > 0.0))
        return axis;
    // The outline's area centroid.
    double area = 0.0, cx = 0.0, low = 1e300, high = -1e300;
    for (size_t i = 0; i < outline.size(); ++i) {
        const Vec2& a = outline[i];
        const Vec2& b = outline[(i + 1) % outline.size()];
        const double cross = a.x() * b.y() - b.x() * a.y();
        area += cross;
        cx += (a.x() + b.x()) * cross;
        low = std::min(low, a.x());
        high = std::max(high, a.x());
    }
    if (std::abs(area) < 1e-12)
        return axis;
    cx /= 3.0 * area;
    // A k-d tree: a mirrored point can land far from the outline (a comb's teeth mirrored
    // onto its back), where a uniform grid scans ring after ring of empty cells.
    const geometry::NearestSampleTree tree(outline);
    const double width = high - low;
    // The candidates from the centroid outwards, so that the best is found early and the others
    // stop as soon as their sum passes it; ties go to the lower step, as in a scan from −10.
    // A sum above the mean tolerance's cannot be symmetric, so no candidate goes on past it
    // (an asymmetric outline of 44 000 samples stops early instead of measuring every point).
    double bestSum = kMirrorMeanTolerance * double(outline.size()) * size;
    int bestStep = 0;
    axis.x = cx;
    axis.meanError = axis.maxError = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 20; ++k) {
        const int step = k % 2 == 0 ? k / 2 : -(k + 1) / 2;  // 0, −1, 1, −2, 2, …
        const double x = cx + 0.005 * width * step;
        double sum = 0.0, worst = 0.0;
        // The previous point's distance plus the step to this one bounds this one's (the
        // slack keeps the bound from rounding below it), which lets the search skip most of
        // the tree.
        double previous = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < outline.size(); ++i) {
            const Vec2& p = outline[i];
            const double bound =
                i == 0 ? previous : (previous + (p - outline[i - 1]).norm()) * (1.0 + 1e-9);
            const double d = previous = tree.distance(mirrored(p, x), bound);
            sum += d;
            worst = std::max(worst, d);
            if (sum > bestSum)
                break;
        }
        if (sum < bestSum || (sum == bestSum && step < bestStep) ||
            (sum == bestSum && !std::isfinite(axis.meanError))) {
            bestSum = sum;
            bestStep = step;
            axis.x = x;
            axis.meanError = sum / double(outline.size()) / size;
            axis.maxError = worst / size;
        }
    }
    axis.symmetric = axis.meanError <= kMirrorMeanTolerance && axis.maxError <= kMirrorMaxTolerance;
    return axis;
}

std::vector<JointSite> symmetriseJointSites(const geometry::ShapeModel& shape,
                                            const MirrorAxis& axis, const SpineTree& tree,
                                            std::vector<JointSite> sites,
                                            const JointTypeParams& types) {
    if (!axis.symmetric || tree.rigid || sites.size() < 3)
        return sites;
    const geometry::PrunedAxis& pruned = shape.prunedAxis;
    const Skeleton trial = buildSkeleton(shape, tree, sites, types);
    const std::vector<Limb> limbs = limbsOf(trial);
    const double reach = 0.06 * diagonal(shape.shape);
    std::vector<bool> isSite(pruned.nodes.size(), false);
    for (const JointSite& site : sites)
        isSite[size_t(site.node)] = true;
    for (const auto& [first, second] : mirroredLimbs(limbs, axis.x, reach))
        for (const auto& [from, to] : {std::pair{first, second}, std::pair{second, first}}) {
            // The nodes of the limb a joint is mirrored onto.
            std::vector<int> nodes;
            for (const Bone& bone : trial.bones)
                if (std::find(limbs[to].joints.begin(), limbs[to].joints.end(), bone.joint) !=
                    limbs[to].joints.end())
                    nodes.insert(nodes.end(), bone.nodes.begin(), bone.nodes.end());
            for (int joint : limbs[from].joints) {
                const Joint& j = trial.joints[size_t(joint)];
                const Vec2 place = mirrored(j.position.head<2>(), axis.x);
                const double width = pruned.radius[size_t(j.node)];
                bool matched = false;
                for (int other : limbs[to].joints)
                    matched =
                        matched ||
                        (trial.joints[size_t(other)].position.head<2>() - place).norm() <=
                            0.5 * std::max(width,
                                           pruned.radius[size_t(trial.joints[size_t(other)].node)]);
                if (matched || nodes.empty())
                    continue;
                int best = nodes.front();
                for (int node : nodes)
                    if ((pruned.nodes[size_t(node)].position - place).squaredNorm() <
                        (pruned.nodes[size_t(best)].position - place).squaredNorm())
                        best = node;
                if (isSite[size_t(best)] || tree.leaf[size_t(best)])
                    continue;
                isSite[size_t(best)] = true;
                sites.push_back({best, j.origin});
            }
        }
    // Back into spine-tree pre-order, as buildSkeleton() needs them.
    std::vector<int> rank(pruned.nodes.size(), 0);
    for (size_t i = 0; i < tree.order.size(); ++i)
        rank[size_t(tree.order[i])] = int(i);
    std::stable_sort(sites.begin(), sites.end(), [&](const JointSite& a, const JointSite& b) {
        return rank[size_t(a.node)] < rank[size_t(b.node)];
    });
    return sites;
}

void symmetriseJointTypes(const geometry::ShapeModel& shape, const MirrorAxis& axis,
                          Skeleton& skeleton) {
    if (!axis.symmetric)
        return;
    const geometry::PrunedAxis& pruned = shape.prunedAxis;
    const std::vector<Limb> limbs = limbsOf(skeleton);
    for (const auto& [a, b] : mirroredLimbs(limbs, axis.x, 0.06 * diagonal(shape.shape))) {
        // The limb on the viewer's left gives its types.
        const bool aLeft = limbs[a].tip.x() <= limbs[b].tip.x();
        const Limb& from = aLeft ? limbs[a] : limbs[b];
        const Limb& to = aLeft ? limbs[b] : limbs[a];
        for (int joint : from.joints) {
            const Joint& source = skeleton.joints[size_t(joint)];
            const Vec2 place = mirrored(source.position.head<2>(), axis.x);
            for (int other : to.joints) {
                Joint& target = skeleton.joints[size_t(other)];
                if ((target.position.head<2>() - place).norm() <=
                    0.5 * std::max(pruned.radius[size_t(source.node)],
                                   pruned.radius[size_t(target.node)])) {
                    target.type = source.type;
                    target.limits = source.limits;
                }
            }
        }
    }
}

}  // namespace inkrig::rig
