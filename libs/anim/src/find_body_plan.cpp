#include "inkrig/anim/find_body_plan.h"

#include "body_plan_detail.h"
#include "inkrig/anim/map_motion_to_skeleton.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include <Eigen/Eigenvalues>

namespace inkrig::anim {

std::vector<bool> detail::limbsWithLegs(const std::vector<int>& limbOf,
                                        const std::vector<DrawnLeg>& legs, size_t limbCount) {
    std::vector<bool> hasLeg(limbCount, false);
    for (const DrawnLeg& leg : legs)
        if (const int limb = limbOf[size_t(leg.joints.front())]; limb >= 0)
            hasLeg[size_t(limb)] = true;
    return hasLeg;
}

namespace {

using detail::limbsWithLegs;

using rig::Vec3;

// Within 50° of straight down (−y): the bone from `from` to `to` is part of a leg.
bool pointsDown(const Vec3& from, const Vec3& to) {
    const Vec3 d = to - from;
    const double length = std::hypot(d.x(), d.y());
    return length > 0.0 && -d.y() >= std::cos(50.0 * std::numbers::pi / 180.0) * length;
}

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f", value);
    return text;
}

// The head of a body drawn from the side: the limb (rig::limbChains() index) without a foot
// that reaches highest; -1 when every limb has one.
int highestLimbWithoutFoot(const rig::Skeleton& skeleton, const std::vector<DrawnLeg>& legs,
                           const std::vector<std::vector<int>>& limbs,
                           const std::vector<Vec3>& ends) {
    const std::vector<bool> hasLeg =
        limbsWithLegs(rig::limbOfJoints(skeleton, limbs), legs, limbs.size());
    int head = -1;
    double headHeight = -1e300;
    for (size_t l = 0; l < limbs.size(); ++l) {
        if (hasLeg[l])
            continue;
        for (int j : limbs[l])
            if (ends[size_t(j)].y() > headHeight) {
                headHeight = ends[size_t(j)].y();
                head = int(l);
            }
    }
    return head;
}

// The head of an animal drawn from the side whose tail may reach as high (a horse's): the
// limb without a foot that covers most of the drawing (its bones' half-widths along their
// length); -1 when every limb has a foot.
int largestLimbWithoutFoot(const rig::Skeleton& skeleton, const std::vector<DrawnLeg>& legs,
                           const std::vector<std::vector<int>>& limbs) {
    const std::vector<int> limbOf = rig::limbOfJoints(skeleton, limbs);
    const std::vector<bool> hasLeg = limbsWithLegs(limbOf, legs, limbs.size());
    std::vector<double> area(limbs.size(), 0.0);
    for (const rig::Bone& bone : skeleton.bones) {
        const int limb = bone.joint >= 0 ? limbOf[size_t(bone.joint)] : -1;
        if (limb < 0 || hasLeg[size_t(limb)])
            continue;
        for (size_t k = 1; k < bone.frames.size(); ++k)
            area[size_t(limb)] += 0.5 * (bone.frames[k].radius + bone.frames[k - 1].radius) *
                                  (bone.frames[k].arcLength - bone.frames[k - 1].arcLength);
    }
    int head = -1;
    for (size_t l = 0; l < limbs.size(); ++l)
        if (!hasLeg[l] && (head < 0 || area[l] > area[size_t(head)]))
            head = int(l);
    return head;
}

// A quadruped drawn from above (a crocodile, a lizard): the path through the skeleton between
// the two tips furthest apart is the body, head to tail, the head at the end nearer the root;
// four branches off it, two on each side, each reaching out across the body (over 45° from
// its line) and shorter than half of it, are the legs. Nothing otherwise.
std::optional<BodyPlan> quadrupedFromAbove(const rig::Skeleton& skeleton,
                                           const std::vector<Vec3>& ends) {
    const size_t count = skeleton.joints.size();
    std::vector<double> reach(count, 0.0);  // arc length from the root
    std::vector<int> children(count, 0);
    for (size_t j = 1; j < count; ++j) {
        const int parent = skeleton.joints[j].parent;
        reach[j] = reach[size_t(parent)] +
                   (skeleton.joints[j].position - skeleton.joints[size_t(parent)].position).norm();
        ++children[size_t(parent)];
    }
    const auto ancestors = [&](int j) {
        std::vector<int> path;
        for (; j >= 0; j = skeleton.joints[size_t(j)].parent)
            path.push_back(j);
        return path;  // j first, the root last
    };
    const auto meeting = [&](int a, int b) {
        const std::vector<int> up = ancestors(a);
        for (int j = b; j >= 0; j = skeleton.joints[size_t(j)].parent)
            if (std::ranges::find(up, j) != up.end())
                return j;
        return 0;
    };
    std::vector<int> leaves;
    for (size_t j = 1; j < count; ++j)
        if (children[j] == 0)
            leaves.push_back(int(j));
    const auto tipReach = [&](int leaf) {
        return reach[size_t(leaf)] +
               (ends[size_t(leaf)] - skeleton.joints[size_t(leaf)].position).norm();
    };
    int headEnd = -1, tailEnd = -1;
    double longest = 0.0;
    for (size_t a = 0; a < leaves.size(); ++a)
        for (size_t b = a + 1; b < leaves.size(); ++b) {
            const double length = (ends[size_t(leaves[a])] - ends[size_t(leaves[b])]).norm();
            if (length > longest) {
                longest = length;
                // The head: the end nearer the root.
                const bool aNearer = tipReach(leaves[a]) <= tipReach(leaves[b]);
                headEnd = aNearer ? leaves[a] : leaves[b];
                tailEnd = aNearer ? leaves[b] : leaves[a];
            }
        }
    if (headEnd < 0 || longest <= 0.0)
        return std::nullopt;
    std::vector<bool> onBody(count, false);
    const int top = meeting(headEnd, tailEnd);
    for (int end : {headEnd, tailEnd})
        for (int j = end; j != top; j = skeleton.joints[size_t(j)].parent)
            onBody[size_t(j)] = true;
    onBody[size_t(top)] = true;
    Vec3 toHead = ends[size_t(headEnd)] - ends[size_t(tailEnd)];
    toHead.z() = 0.0;
    if (toHead.norm() <= 0.0)
        return std::nullopt;
    toHead.normalize();

    BodyPlan plan;
    plan.topView = true;
    plan.headDirection = toHead;
    std::vector<double> along;  // per leg: where it leaves the body, towards the head
    std::vector<double> side;   // per leg: > 0 on the body's left (seen from above)
    for (int leaf : leaves) {
        if (onBody[size_t(leaf)])
            continue;
        DrawnLeg leg;
        int j = leaf;
        for (; !onBody[size_t(j)]; j = skeleton.joints[size_t(j)].parent)
            leg.joints.insert(leg.joints.begin(), j);
        // The foot: the middle of its bones' ends (toes splay either way of the leg's line).
        Vec3 sum = Vec3::Zero();
        int toes = 0;
        for (const rig::Bone& bone : skeleton.bones)
            if (bone.joint == leaf && !bone.frames.empty()) {
                sum += bone.frames.back().position;
                ++toes;
            }
        leg.foot = toes > 0 ? Vec3(sum / toes) : ends[size_t(leaf)];
        const Vec3 hip = skeleton.joints[size_t(leg.joints.front())].position;
        Vec3 out = leg.foot - hip;
        out.z() = 0.0;
        const double length = out.norm();
        if (length <= 0.0 || length > 0.5 * longest ||
            std::abs(out.dot(toHead)) > std::cos(45.0 * std::numbers::pi / 180.0) * length)
            continue;  // along the body (a fin, an antler): not a leg
        along.push_back(hip.dot(toHead));
        side.push_back(toHead.x() * out.y() - toHead.y() * out.x());
        plan.legs.push_back(std::move(leg));
    }
    if (plan.legs.size() != 4)
        return std::nullopt;
    std::vector<int> left, right;
    for (int l = 0; l < 4; ++l)
        (side[size_t(l)] > 0.0 ? left : right).push_back(l);
    if (left.size() != 2 || right.size() != 2)
        return std::nullopt;
    const auto frontFirst = [&](std::vector<int>& pair) {
        if (along[size_t(pair[1])] > along[size_t(pair[0])])
            std::swap(pair[0], pair[1]);
    };
    frontFirst(left);
    frontFirst(right);
    plan.kind = BodyPlanKind::Quadruped;
    plan.frontLegs = {left[0], right[0]};
    plan.hindLegs = {left[1], right[1]};
    plan.reason =
        "4 legs reaching out from a body drawn from above, two on each side; the head "
        "towards (" +
        number(toHead.x() * 100) + ", " + number(toHead.y() * 100) + ")";
    return plan;
}

// A many-legged body drawn from above (a lobster, a beetle, a centipede): the limbs leave the
// body along a line, the principal axis of where they start; the limbs that reach across it
// (over 25° from it: a lobster's hind legs splay back) are the legs, without those more than
// 1.8 times as long as the legs' median (claws, pincers). Five legs or more, at least two on
// each side, make the plan; the head is at the end of the line where more of the other limbs
// (antennae, claws, the head itself against one tail) reach, or on a tie away from the
// longest of them. Nothing otherwise.
std::optional<BodyPlan> manyLeggedFromAbove(const rig::Skeleton& skeleton,
                                            const std::vector<Vec3>& ends) {
    const std::vector<std::vector<int>> limbs = rig::limbChains(skeleton);
    if (limbs.size() < 5)
        return std::nullopt;
    const auto startOf = [&](const std::vector<int>& limb) {
        return Eigen::Vector2d(skeleton.joints[size_t(limb.front())].position.head<2>());
    };
    const auto chordOf = [&](const std::vector<int>& limb) {
        return Eigen::Vector2d(ends[size_t(limb.back())].head<2>() - startOf(limb));
    };
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const std::vector<int>& limb : limbs)
        mean += startOf(limb) / double(limbs.size());
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (const std::vector<int>& limb : limbs)
        scatter += (startOf(limb) - mean) * (startOf(limb) - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
    Eigen::Vector2d axis = solver.eigenvectors().col(1);  // the larger eigenvalue's
    if (!(solver.eigenvalues()(1) > 1.5 * solver.eigenvalues()(0)))
        return std::nullopt;  // the limbs start all round a point: no line to go by

    std::vector<int> across, along;
    std::vector<double> lengths;
    for (int l = 0; l < int(limbs.size()); ++l) {
        const Eigen::Vector2d chord = chordOf(limbs[size_t(l)]);
        const double length = chord.norm();
        if (!(length > 0.0))
            continue;
        if (std::abs(chord.dot(axis)) < std::cos(25.0 * std::numbers::pi / 180.0) * length) {
            across.push_back(l);
            lengths.push_back(length);
        } else {
            along.push_back(l);
        }
    }
    if (across.size() < 5)
        return std::nullopt;
    std::vector<double> sorted = lengths;
    std::ranges::nth_element(sorted, sorted.begin() + long(sorted.size() / 2));
    const double median = sorted[sorted.size() / 2];
    std::vector<int> legLimbs;
    for (size_t k = 0; k < across.size(); ++k)
        (lengths[k] <= 1.8 * median ? legLimbs : along).push_back(across[k]);
    if (legLimbs.size() < 5)
        return std::nullopt;
    // The head's end: where more of the other limbs reach; on a tie, away from the longest of
    // them (a tail, an abdomen).
    int headward = 0;
    double longestAlong = 0.0, longestWay = 0.0;
    for (int l : along) {
        const Eigen::Vector2d chord = chordOf(limbs[size_t(l)]);
        headward += chord.dot(axis) > 0.0 ? 1 : -1;
        if (chord.norm() > longestAlong) {
            longestAlong = chord.norm();
            longestWay = chord.dot(axis);
        }
    }
    if (headward < 0 || (headward == 0 && longestWay > 0.0))
        axis = -axis;

    BodyPlan plan;
    plan.kind = BodyPlanKind::ManyLegged;
    plan.topView = true;
    plan.headDirection = Vec3(axis.x(), axis.y(), 0.0);
    std::vector<double> forward;
    for (int l : legLimbs) {
        DrawnLeg leg;
        leg.joints = limbs[size_t(l)];
        leg.foot = ends[size_t(leg.joints.back())];
        const Eigen::Vector2d chord = chordOf(leg.joints);
        const bool left = axis.x() * chord.y() - axis.y() * chord.x() > 0.0;
        (left ? plan.leftLegs : plan.rightLegs).push_back(int(plan.legs.size()));
        forward.push_back(startOf(leg.joints).dot(axis));
        plan.legs.push_back(std::move(leg));
    }
    if (plan.leftLegs.size() < 2 || plan.rightLegs.size() < 2)
        return std::nullopt;
    for (std::vector<int>* side : {&plan.leftLegs, &plan.rightLegs})
        std::ranges::sort(*side, std::greater{}, [&](int l) { return forward[size_t(l)]; });
    plan.reason = std::to_string(plan.legs.size()) +
                  " legs reaching out across a body drawn from above, " +
                  std::to_string(plan.leftLegs.size()) + " on its left and " +
                  std::to_string(plan.rightLegs.size()) + " on its right; the head towards (" +
                  number(axis.x() * 100) + ", " + number(axis.y() * 100) + ")";
    return plan;
}

// An object standing on a base: the widest pair of leaf bones that reach apart along the
// ground from a joint other than the root (findBodyPlan()).
std::optional<BodyPlan> objectOnBase(const rig::Skeleton& skeleton, const std::vector<Vec3>& ends,
                                     const std::vector<int>& children, double bottom, double height,
                                     double width) {
    const double level = std::tan(40.0 * std::numbers::pi / 180.0);
    std::vector<int> leftEnds, rightEnds;
    for (size_t j = 1; j < skeleton.joints.size(); ++j) {
        const Vec3 d = ends[j] - skeleton.joints[j].position;
        if (children[j] != 0 || ends[j].y() > bottom + 0.2 * height ||
            !(std::abs(d.y()) <= level * std::abs(d.x())))
            continue;
        (d.x() < 0.0 ? leftEnds : rightEnds).push_back(int(j));
    }
    int bestLeft = -1, bestRight = -1, base = -1;
    double bestSpan = 0.25 * width;
    std::vector<int> up;
    for (int a : leftEnds) {
        up.clear();
        for (int j = a; j >= 0; j = skeleton.joints[size_t(j)].parent)
            up.push_back(j);
        for (int b : rightEnds) {
            const double span = ends[size_t(b)].x() - ends[size_t(a)].x();
            if (!(span >= bestSpan))
                continue;
            int common = -1;
            for (int j = b; j >= 0 && common < 0; j = skeleton.joints[size_t(j)].parent)
                if (std::ranges::find(up, j) != up.end())
                    common = j;
            if (common <= 0)
                continue;  // the root: two legs, not one base
            bestSpan = span;
            bestLeft = a;
            bestRight = b;
            base = common;
        }
    }
    if (base < 0)
        return std::nullopt;
    BodyPlan plan;
    plan.kind = BodyPlanKind::Object;
    plan.baseJoint = base;
    for (int end : {bestLeft, bestRight})
        plan.legs.push_back({{end}, ends[size_t(end)]});
    plan.reason = "a base " + number(bestSpan) + " wide along the ground, from " +
                  skeleton.joints[size_t(base)].name;
    return plan;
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
        case BodyPlanKind::Chain:
            return "chain";
        case BodyPlanKind::Object:
            return "object";
        case BodyPlanKind::Other:
            break;
    }
    return "other";
}

std::string describeLegs(const BodyPlan& plan, const rig::Skeleton& skeleton) {
    const auto names = [&](const std::vector<int>& legs) {
        std::string text;
        for (int leg : legs)
            if (leg >= 0 && size_t(leg) < plan.legs.size() &&
                !plan.legs[size_t(leg)].joints.empty())
                text += (text.empty() ? "" : ", ") +
                        skeleton.joints[size_t(plan.legs[size_t(leg)].joints.front())].name;
        return text;
    };
    if (plan.kind == BodyPlanKind::Quadruped)
        return "front " + names(plan.frontLegs) + "; hind " + names(plan.hindLegs);
    if (plan.kind == BodyPlanKind::ManyLegged && plan.topView)
        return "left " + names(plan.leftLegs) + "; right " + names(plan.rightLegs) +
               " (front first)";
    if (plan.kind == BodyPlanKind::ManyLegged)
        return names(plan.leftLegs) + " (from the right)";
    return {};
}

namespace {

// Every plan but a chain (findBodyPlan()).
BodyPlan legsOf(const rig::Skeleton& skeleton) {
    BodyPlan plan;
    const size_t count = skeleton.joints.size();
    if (count < 2) {
        plan.reason = "no limbs";
        return plan;
    }
    const std::vector<Vec3> ends = rig::restBoneEnds(skeleton);
    std::vector<int> children(count, 0);
    // The drawing's extent: its joints and the tips of their bones.
    double bottom = 1e300, top = -1e300, left = 1e300, right = -1e300;
    for (size_t j = 0; j < count; ++j) {
        if (skeleton.joints[j].parent >= 0)
            ++children[size_t(skeleton.joints[j].parent)];
        for (const Vec3& p : {skeleton.joints[j].position, ends[j]}) {
            bottom = std::min(bottom, p.y());
            top = std::max(top, p.y());
            left = std::min(left, p.x());
            right = std::max(right, p.x());
        }
    }
    const double height = top - bottom, width = right - left;
    if (auto object = objectOnBase(skeleton, ends, children, bottom, height, width))
        return *object;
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
        // Two feet at the ends of a body wider than it is tall: an animal drawn from the side
        // with each pair's far leg behind its near one (a horse icon, a dog's silhouette).
        const DrawnLeg& a = plan.legs[0];
        const DrawnLeg& b = plan.legs[1];
        const double gap = std::abs(a.foot.x() - b.foot.x());
        if (width >= 1.2 * height && gap >= 0.25 * width) {
            const std::vector<std::vector<int>> limbs = rig::limbChains(skeleton);
            plan.headLimb = largestLimbWithoutFoot(skeleton, plan.legs, limbs);
            if (plan.headLimb >= 0) {
                const double middle = 0.5 * (a.foot.x() + b.foot.x());
                const bool headRight =
                    ends[size_t(limbs[size_t(plan.headLimb)].back())].x() > middle;
                const int rightLeg = a.foot.x() > b.foot.x() ? 0 : 1;
                plan.frontLegs = {headRight ? rightLeg : 1 - rightLeg};
                plan.hindLegs = {headRight ? 1 - rightLeg : rightLeg};
                plan.kind = BodyPlanKind::Quadruped;
                plan.headDirection = headRight ? Vec3::UnitX() : Vec3(-Vec3::UnitX());
                plan.reason += " ";
                plan.reason += number(gap) + " apart under a body " + number(width) + " wide and " +
                               number(height) +
                               " tall: a front and a hind leg, each pair drawn as one; the "
                               "head at the " +
                               (headRight ? "right" : "left");
                return plan;
            }
        }
        plan.kind = BodyPlanKind::Biped;
        return plan;
    }
    if (feet >= 5) {
        // From the side the two sides' legs overlap: one row along the body, from the right.
        plan.kind = BodyPlanKind::ManyLegged;
        for (int l = 0; l < int(feet); ++l)
            plan.leftLegs.push_back(l);
        std::ranges::sort(plan.leftLegs, std::greater{},
                          [&](int l) { return plan.legs[size_t(l)].foot.x(); });
        return plan;
    }
    if (feet != 4) {
        if (auto above = quadrupedFromAbove(skeleton, ends))
            return *above;
        if (auto above = manyLeggedFromAbove(skeleton, ends))
            return *above;
        return plan;
    }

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
    const std::vector<std::vector<int>> limbs = rig::limbChains(skeleton);
    plan.headLimb = highestLimbWithoutFoot(skeleton, plan.legs, limbs, ends);
    if (gap < 0.1 * width) {
        plan.reason += ", in pairs only " + number(gap) + " apart (" + number(width) + " wide)";
        return plan;
    }
    const double middle =
        0.5 * (plan.legs[size_t(order[1])].foot.x() + plan.legs[size_t(order[2])].foot.x());
    const bool headRight =
        plan.headLimb >= 0 && ends[size_t(limbs[size_t(plan.headLimb)].back())].x() > middle;
    // Each pair further back first: away from the head.
    if (headRight) {
        plan.hindLegs = {order[0], order[1]};
        plan.frontLegs = {order[2], order[3]};
    } else {
        plan.hindLegs = {order[3], order[2]};
        plan.frontLegs = {order[1], order[0]};
    }
    plan.kind = BodyPlanKind::Quadruped;
    plan.headDirection = headRight ? Vec3::UnitX() : Vec3(-Vec3::UnitX());
    plan.reason += ", in a front and a hind pair " + number(gap) + " apart; the head " +
                   (plan.headLimb < 0 ? std::string("not found, the front taken on the left")
                                      : std::string("at the ") + (headRight ? "right" : "left"));
    return plan;
}

}  // namespace

BodyPlan findBodyPlan(const rig::Skeleton& skeleton) {
    BodyPlan plan = legsOf(skeleton);
    if (plan.kind != BodyPlanKind::Other)
        return plan;
    const std::vector<CharacterLimb> limbs = findCharacterLimbs(skeleton);
    if (limbs.empty() || isChainLike(limbs)) {
        plan.kind = BodyPlanKind::Chain;
        plan.legs.clear();
        plan.reason = limbs.empty()       ? "no limbs"
                      : limbs.size() == 1 ? "one limb: a chain"
                                          : "two limbs pointing apart: a chain";
    }
    return plan;
}

}  // namespace inkrig::anim
