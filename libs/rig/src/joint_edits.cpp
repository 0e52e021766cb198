#include "inkrig/rig/joint_edits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace inkrig::rig {
namespace {

std::string describe(const Vec2& p) {
    char text[64];
    std::snprintf(text, sizeof text, "(%.1f, %.1f)", p.x(), p.y());
    return text;
}

// The node of one shape nearest `at`, and its squared distance.
std::pair<int, double> nearestNode(const geometry::PrunedAxis& axis, const Vec2& at) {
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int n = 0; n < static_cast<int>(axis.nodes.size()); ++n) {
        const double d = (axis.nodes[n].position - at).squaredNorm();
        if (d < bestDistance) {
            best = n;
            bestDistance = d;
        }
    }
    return {best, bestDistance};
}

// The index into `sites` of the site nearest `at` within its node's radius, or -1.
int siteNear(const geometry::PrunedAxis& axis, const std::vector<JointSite>& sites,
             const Vec2& at) {
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(sites.size()); ++i) {
        const int node = sites[i].node;
        const double d = (axis.nodes[node].position - at).norm();
        if (d <= axis.radius[node] && d < bestDistance) {
            best = i;
            bestDistance = d;
        }
    }
    return best;
}

}  // namespace

bool JointEdit::operator==(const JointEdit& other) const {
    return kind == other.kind && at == other.at && type == other.type &&
           limits.minAngle == other.limits.minAngle && limits.maxAngle == other.limits.maxAngle &&
           limits.swing == other.limits.swing && limits.twist == other.limits.twist;
}

std::optional<AxisPlace> nearestAxisNode(const geometry::Model& model, const Vec2& at) {
    std::optional<AxisPlace> best;
    for (int s = 0; s < static_cast<int>(model.shapes.size()); ++s) {
        const auto [node, squared] = nearestNode(model.shapes[s].prunedAxis, at);
        if (node >= 0 && (!best || squared < best->distance * best->distance))
            best = AxisPlace{s, node, std::sqrt(squared)};
    }
    return best;
}

std::vector<int> shapeOfEdits(const geometry::Model& model, std::span<const JointEdit> edits) {
    std::vector<int> shapes;
    shapes.reserve(edits.size());
    for (const JointEdit& edit : edits) {
        const auto place = nearestAxisNode(model, edit.at);
        shapes.push_back(place ? place->shape : -1);
    }
    return shapes;
}

std::vector<JointSite> applySiteEdits(const geometry::ShapeModel& shape, const SpineTree& tree,
                                      std::vector<JointSite> sites,
                                      std::span<const std::pair<int, JointEdit>> edits,
                                      std::vector<DroppedJointEdit>& dropped) {
    const geometry::PrunedAxis& axis = shape.prunedAxis;
    for (const auto& [index, edit] : edits) {
        if (edit.kind == JointEditKind::Add) {
            const int node = nearestNode(axis, edit.at).first;
            const double distance = (axis.nodes[node].position - edit.at).norm();
            if (distance > axis.radius[node]) {
                dropped.push_back({index, "the drawing no longer reaches " + describe(edit.at) +
                                              ", where a joint was added"});
                continue;
            }
            if (tree.leaf[node]) {
                dropped.push_back({index, "the joint added at " + describe(edit.at) +
                                              " is now at the very end of a part"});
                continue;
            }
            // A joint on the node itself, or within half a radius, is taken over instead.
            int existing = siteNear(axis, sites, edit.at);
            if (existing >= 0 && sites[existing].node != node &&
                (axis.nodes[sites[existing].node].position - edit.at).norm() >
                    0.5 * axis.radius[sites[existing].node])
                existing = -1;
            for (int i = 0; i < static_cast<int>(sites.size()); ++i)
                if (sites[i].node == node)
                    existing = i;
            if (existing >= 0) {
                if (sites[existing].origin != JointOrigin::Root)
                    sites[existing].origin = JointOrigin::Manual;
                continue;
            }
            sites.push_back({node, JointOrigin::Manual});
        } else if (edit.kind == JointEditKind::Remove) {
            const int site = siteNear(axis, sites, edit.at);
            if (site < 0) {
                dropped.push_back(
                    {index, "no joint near " + describe(edit.at) + " to remove any more"});
            } else if (sites[site].origin == JointOrigin::Root) {
                dropped.push_back({index, "the joint removed at " + describe(edit.at) +
                                              " is now the root, which stays"});
            } else {
                sites.erase(sites.begin() + site);
            }
        }
    }
    std::vector<int> rank(axis.nodes.size(), 0);
    for (int i = 0; i < static_cast<int>(tree.order.size()); ++i)
        rank[tree.order[i]] = i;
    std::ranges::sort(sites, {}, [&](const JointSite& site) { return rank[site.node]; });
    return sites;
}

std::string validJointLimits(JointType type, const JointLimits& limits) {
    const double pi = std::numbers::pi;
    auto within = [&](double value, double low, double high) {
        return std::isfinite(value) && value >= low && value <= high;
    };
    if (type == JointType::Hinge) {
        if (!within(limits.minAngle, -pi, 0.0) || !within(limits.maxAngle, 0.0, pi))
            return "a hinge's limits must satisfy -180° ≤ min ≤ 0 ≤ max ≤ 180°";
    } else if (!within(limits.swing, 0.0, pi) || !within(limits.twist, 0.0, pi)) {
        return "a ball joint's swing and twist must be in [0°, 180°]";
    }
    return {};
}

int jointNear(const geometry::ShapeModel& shape, const Skeleton& skeleton, const Vec2& at) {
    const geometry::PrunedAxis& axis = shape.prunedAxis;
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int j = 0; j < static_cast<int>(skeleton.joints.size()); ++j) {
        const int node = skeleton.joints[j].node;
        const double d = (axis.nodes[node].position - at).norm();
        if (d <= axis.radius[node] && d < bestDistance) {
            best = j;
            bestDistance = d;
        }
    }
    return best;
}

void applyTypeEdits(const geometry::ShapeModel& shape, Skeleton& skeleton,
                    std::span<const std::pair<int, JointEdit>> edits,
                    std::vector<DroppedJointEdit>& dropped) {
    for (const auto& [index, edit] : edits) {
        if (edit.kind != JointEditKind::SetType)
            continue;
        const int joint = jointNear(shape, skeleton, edit.at);
        if (joint < 0) {
            dropped.push_back(
                {index, "no joint near " + describe(edit.at) + " to change the type of any more"});
            continue;
        }
        skeleton.joints[joint].type = edit.type;
        skeleton.joints[joint].limits = edit.limits;
        skeleton.joints[joint].limitsSetByUser = true;
    }
}

}  // namespace inkrig::rig
