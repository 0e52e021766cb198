// The leg roles set by hand (anim::applyLegRoles()): the body plan as the user corrects it.
#include <algorithm>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "body_plan_detail.h"
#include "inkrig/anim/find_body_plan.h"

namespace inkrig::anim {

using detail::limbsWithLegs;
using rig::Vec3;

BodyPlan findBodyPlan(const rig::Skeleton& skeleton, std::span<const LegRoleEdit> roles) {
    BodyPlan found = findBodyPlan(skeleton);
    auto byHand = applyLegRoles(found, skeleton, roles);
    return byHand ? std::move(*byHand) : std::move(found);
}

std::string_view legRoleName(LegRole role) {
    switch (role) {
        case LegRole::Front:
            return "front";
        case LegRole::Hind:
            return "hind";
        case LegRole::Left:
            return "left";
        case LegRole::Right:
            break;
    }
    return "right";
}

Result<BodyPlan> applyLegRoles(BodyPlan plan, const rig::Skeleton& skeleton,
                               std::span<const LegRoleEdit> roles) {
    if (roles.empty())
        return plan;
    const auto path = [](size_t i) { return "legRoles[" + std::to_string(i) + "]"; };
    const auto inPairs = [](LegRole role) {
        return role == LegRole::Front || role == LegRole::Hind;
    };
    const bool pairs = inPairs(roles.front().role);
    const std::vector<Vec3> ends = rig::restBoneEnds(skeleton);
    std::vector<int> legOf(roles.size(), -1);
    for (size_t i = 0; i < roles.size(); ++i) {
        const LegRoleEdit& edit = roles[i];
        if (inPairs(edit.role) != pairs)
            return fail(ErrorCode::InvalidParameter,
                        path(i) +
                            ": a leg is front or hind (four legs) or left or right (many "
                            "legs), and these roles mix the two");
        const auto found = std::ranges::find(skeleton.joints, edit.joint, &rig::Joint::name);
        if (found == skeleton.joints.end())
            return fail(ErrorCode::InvalidParameter,
                        path(i) + ": there is no joint \"" + edit.joint + "\" in the drawing");
        const int joint = int(found - skeleton.joints.begin());
        if (joint == 0)
            return fail(ErrorCode::InvalidParameter,
                        path(i) + ": \"" + edit.joint + "\" is the root: the body, not a leg");
        auto leg = std::ranges::find_if(
            plan.legs, [&](const DrawnLeg& l) { return l.joints.front() == joint; });
        if (leg == plan.legs.end()) {
            // A leg the plan missed (or found only from lower down): the joint and its first
            // children down to a tip.
            DrawnLeg drawn;
            for (int j = joint; j >= 0;) {
                drawn.joints.push_back(j);
                const auto child = std::ranges::find(skeleton.joints, j, &rig::Joint::parent);
                j = child == skeleton.joints.end() ? -1 : int(child - skeleton.joints.begin());
            }
            drawn.foot = ends[size_t(drawn.joints.back())];
            leg = std::ranges::find_if(plan.legs, [&](const DrawnLeg& l) {
                return std::ranges::find(drawn.joints, l.joints.front()) != drawn.joints.end();
            });
            if (leg != plan.legs.end())
                *leg = std::move(drawn);
            else
                leg = plan.legs.insert(plan.legs.end(), std::move(drawn));
        }
        legOf[i] = int(leg - plan.legs.begin());
        for (size_t k = 0; k < i; ++k)
            if (legOf[k] == legOf[i])
                return fail(ErrorCode::InvalidParameter, path(i) + ": the leg of \"" + edit.joint +
                                                             "\" has a role already (" + path(k) +
                                                             ")");
    }

    const BodyPlanKind kind = pairs ? BodyPlanKind::Quadruped : BodyPlanKind::ManyLegged;
    const bool kindChanges = plan.kind != kind;
    const auto keepUnnamed = [&](std::vector<int>& legs) {
        if (kindChanges)
            legs.clear();
        else
            std::erase_if(legs, [&](int l) { return std::ranges::find(legOf, l) != legOf.end(); });
    };
    for (std::vector<int>* legs :
         {&plan.frontLegs, &plan.hindLegs, &plan.leftLegs, &plan.rightLegs})
        keepUnnamed(*legs);
    for (size_t i = 0; i < roles.size(); ++i) {
        std::vector<int>& legs = roles[i].role == LegRole::Front  ? plan.frontLegs
                                 : roles[i].role == LegRole::Hind ? plan.hindLegs
                                 : roles[i].role == LegRole::Left ? plan.leftLegs
                                                                  : plan.rightLegs;
        legs.push_back(legOf[i]);
    }
    plan.kind = kind;
    const auto foot = [&](int l) { return plan.legs[size_t(l)].foot; };
    const auto meanX = [&](const std::vector<int>& legs) {
        double sum = 0.0;
        for (int l : legs)
            sum += foot(l).x();
        return sum / double(legs.size());
    };
    if (pairs) {
        // Drawn from the side, the head is towards the front legs.
        if (!plan.topView && !plan.frontLegs.empty() && !plan.hindLegs.empty())
            plan.headDirection = meanX(plan.frontLegs) >= meanX(plan.hindLegs)
                                     ? Vec3::UnitX()
                                     : Vec3(-Vec3::UnitX());
        for (std::vector<int>* legs : {&plan.frontLegs, &plan.hindLegs}) {
            if (plan.topView)  // the body's left leg first
                std::ranges::sort(*legs, std::greater{}, [&](int l) {
                    return plan.headDirection.x() * foot(l).y() -
                           plan.headDirection.y() * foot(l).x();
                });
            else  // away from the head first
                std::ranges::sort(*legs, {},
                                  [&](int l) { return foot(l).dot(plan.headDirection); });
        }
        // The head: of the limbs without a leg, the one reaching furthest to the front.
        if (!plan.topView) {
            const std::vector<std::vector<int>> limbs = rig::limbChains(skeleton);
            std::vector<DrawnLeg> withRoles;
            for (const std::vector<int>* legs : {&plan.frontLegs, &plan.hindLegs})
                for (int l : *legs)
                    withRoles.push_back(plan.legs[size_t(l)]);
            const std::vector<bool> hasLeg =
                limbsWithLegs(rig::limbOfJoints(skeleton, limbs), withRoles, limbs.size());
            plan.headLimb = -1;
            double furthest = -1e300;
            for (size_t l = 0; l < limbs.size(); ++l)
                if (!hasLeg[l] &&
                    ends[size_t(limbs[l].back())].dot(plan.headDirection) > furthest) {
                    furthest = ends[size_t(limbs[l].back())].dot(plan.headDirection);
                    plan.headLimb = int(l);
                }
        }
        plan.leftLegs.clear();
        plan.rightLegs.clear();
    } else {
        for (std::vector<int>* legs : {&plan.leftLegs, &plan.rightLegs})
            std::ranges::sort(*legs, std::greater{},
                              [&](int l) { return foot(l).dot(plan.headDirection); });
        plan.frontLegs.clear();
        plan.hindLegs.clear();
    }
    plan.reason += "; by hand:";
    for (size_t i = 0; i < roles.size(); ++i)
        plan.reason += std::string(i == 0 ? " " : ", ") + roles[i].joint + " " +
                       std::string(legRoleName(roles[i].role));
    return plan;
}

}  // namespace inkrig::anim
