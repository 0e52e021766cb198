#include "inkrig/anim/find_body_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace inkrig::anim {
namespace {

using rig::Vec3;

// Within 50° of straight down (−y): the bone from `from` to `to` is part of a leg.
bool pointsDown(const Vec3& from, const Vec3& to) {
    const Vec3 d = to - from;
    const double length = std::hypot(d.x(), d.y());
    return length > 0.0 && -d.y() >= std::cos(50.0 * 3.14159265358979323846 / 180.0) * length;
}

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f", value);
    return text;
}

}  // namespace

std::string_view bodyPlanName(BodyPlanKind kind) {
    switch (kind) {
        case BodyPlanKind::Biped:
            return "biped";
        case BodyPlanKind::Quadruped:
            return "quadruped";
        case BodyPlanKind::ManyLegged:
            return "many-legged";
        case BodyPlanKind::Other:
            break;
    }
    return "other";
}

BodyPlan findBodyPlan(const rig::Skeleton& skeleton) {
    BodyPlan plan;
    const size_t count = skeleton.joints.size();
    if (count < 2) {
        plan.reason = "no limbs";
        return plan;
    }
    const std::vector<Vec3> ends = rig::restBoneEnds(skeleton);
    std::vector<int> children(count, 0);
    double bottom = 1e300, top = -1e300;
    for (size_t j = 0; j < count; ++j) {
        if (skeleton.joints[j].parent >= 0)
            ++children[size_t(skeleton.joints[j].parent)];
        for (const Vec3& p : {skeleton.joints[j].position, ends[j]}) {
            bottom = std::min(bottom, p.y());
            top = std::max(top, p.y());
        }
    }
    const double height = top - bottom;
    for (size_t leaf = 1; leaf < count; ++leaf) {
        if (children[leaf] != 0 || ends[leaf].y() > bottom + 0.2 * height)
            continue;
        // The foot itself may point forward; above it the bones point down.
        DrawnLeg leg;
        leg.foot = ends[leaf];
        leg.joints.push_back(int(leaf));
        const Vec3* below = &skeleton.joints[leaf].position;
        int j = skeleton.joints[leaf].parent;
        while (j > 0 && pointsDown(skeleton.joints[size_t(j)].position, *below)) {
            leg.joints.insert(leg.joints.begin(), j);
            below = &skeleton.joints[size_t(j)].position;
            j = skeleton.joints[size_t(j)].parent;
        }
        if (leg.joints.size() >= 2 || pointsDown(skeleton.joints[leaf].position, leg.foot))
            plan.legs.push_back(std::move(leg));
    }
    const size_t feet = plan.legs.size();
    plan.reason = std::to_string(feet) + (feet == 1 ? " foot" : " feet") + " on the ground";
    if (feet == 2) {
        plan.kind = BodyPlanKind::Biped;
        return plan;
    }
    if (feet >= 5) {
        plan.kind = BodyPlanKind::ManyLegged;
        return plan;
    }
    if (feet != 4)
        return plan;

    // Four feet: a front and a hind pair, split at the widest gap along x, the head (the
    // highest tip of a limb without a foot) telling which pair is at the front.
    std::vector<int> order{0, 1, 2, 3};
    std::ranges::sort(order, {}, [&](int l) { return plan.legs[size_t(l)].foot.x(); });
    size_t split = 1;
    for (size_t k = 2; k < 4; ++k)
        if (plan.legs[size_t(order[k])].foot.x() - plan.legs[size_t(order[k - 1])].foot.x() >
            plan.legs[size_t(order[split])].foot.x() - plan.legs[size_t(order[split - 1])].foot.x())
            split = k;
    if (split != 2) {
        plan.reason += ", not in two pairs";
        return plan;
    }
    const double gap = plan.legs[size_t(order[2])].foot.x() - plan.legs[size_t(order[1])].foot.x();
    const double width = skeleton.joints.empty() ? 0.0 : [&] {
        double low = 1e300, high = -1e300;
        for (size_t j = 0; j < count; ++j)
            for (const Vec3& p : {skeleton.joints[j].position, ends[j]}) {
                low = std::min(low, p.x());
                high = std::max(high, p.x());
            }
        return high - low;
    }();
    const std::vector<std::vector<int>> limbs = rig::limbChains(skeleton);
    const std::vector<int> limbOf = rig::limbOfJoints(skeleton, limbs);
    std::vector<bool> hasLeg(limbs.size(), false);
    for (const DrawnLeg& leg : plan.legs)
        if (const int limb = limbOf[size_t(leg.joints.front())]; limb >= 0)
            hasLeg[size_t(limb)] = true;
    double headHeight = -1e300;
    for (size_t l = 0; l < limbs.size(); ++l) {
        if (hasLeg[l])
            continue;
        for (int j : limbs[l])
            if (ends[size_t(j)].y() > headHeight) {
                headHeight = ends[size_t(j)].y();
                plan.headLimb = int(l);
            }
    }
    if (gap < 0.1 * width) {
        plan.reason += ", in pairs only " + number(gap) + " apart (" + number(width) + " wide)";
        return plan;
    }
    double headX = 0.0;
    if (plan.headLimb >= 0)
        headX = ends[size_t(limbs[size_t(plan.headLimb)].back())].x();
    const double middle =
        0.5 * (plan.legs[size_t(order[1])].foot.x() + plan.legs[size_t(order[2])].foot.x());
    const bool headRight = plan.headLimb >= 0 && headX > middle;
    // Each pair further back first: away from the head.
    if (headRight) {
        plan.hindLegs = {order[0], order[1]};
        plan.frontLegs = {order[2], order[3]};
    } else {
        plan.hindLegs = {order[3], order[2]};
        plan.frontLegs = {order[1], order[0]};
    }
    plan.kind = BodyPlanKind::Quadruped;
    plan.reason += ", in a front and a hind pair " + number(gap) + " apart; the head " +
                   (plan.headLimb < 0 ? std::string("not found, the front taken on the left")
                                      : std::string("at the ") + (headRight ? "right" : "left"));
    return plan;
}

}  // namespace inkrig::anim
