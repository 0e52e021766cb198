#include "inkrig/anim/find_motion_chains.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string>

namespace inkrig::anim {
namespace {

using Eigen::Vector3d;

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool startsWithPart(std::string_view rest) {
    static constexpr std::array<std::string_view, 26> kParts = {
        "humerus", "femur",  "tibia",    "foot",   "hand",  "radius", "wrist",
        "clavicle", "toe",   "finger",   "thumb",  "hip",   "shoulder", "arm",
        "leg",     "upleg",  "collar",   "shin",   "thigh", "elbow",  "knee",
        "ankle",   "forearm", "upperarm", "calf",  "ear"};
    for (std::string_view part : kParts)
        if (rest.starts_with(part))
            return true;
    return false;
}

// The nearest signed coordinate axis.
Vector3d snapToAxis(const Vector3d& v) {
    Eigen::Index axis = 0;
    v.cwiseAbs().maxCoeff(&axis);
    Vector3d out = Vector3d::Zero();
    out[axis] = v[axis] >= 0.0 ? 1.0 : -1.0;
    return out;
}

struct Topology {
    std::vector<std::vector<int>> children;
    std::vector<int> subtreeSize;
    std::vector<double> longestPath;  // rest length of the longest path down from the joint
};

Topology topology(const MotionClip& clip) {
    const size_t n = clip.joints.size();
    Topology t{std::vector<std::vector<int>>(n), std::vector<int>(n, 1),
               std::vector<double>(n, 0.0)};
    for (size_t j = 1; j < n; ++j)
        t.children[size_t(clip.joints[j].parent)].push_back(int(j));
    for (size_t j = n; j-- > 1;) {
        const size_t p = size_t(clip.joints[j].parent);
        t.subtreeSize[p] += t.subtreeSize[j];
        t.longestPath[p] =
            std::max(t.longestPath[p], t.longestPath[j] + clip.joints[j].offset.norm());
    }
    return t;
}

bool hasWideFork(const Topology& t, int joint) {
    if (t.children[size_t(joint)].size() >= 3)
        return true;
    for (int c : t.children[size_t(joint)])
        if (hasWideFork(t, c))
            return true;
    return false;
}

// How unlike two branches are: their longest paths and their first offsets mirrored.
double pairCost(const MotionClip& clip, const Topology& t, int a, int b) {
    const double la = t.longestPath[size_t(a)] + clip.joints[size_t(a)].offset.norm();
    const double lb = t.longestPath[size_t(b)] + clip.joints[size_t(b)].offset.norm();
    const Vector3d oa = clip.joints[size_t(a)].offset, ob = clip.joints[size_t(b)].offset;
    const double lengths = std::abs(la - lb) / std::max({la, lb, 1e-12});
    // Mirrored offsets have equal norms and cancel along the mirror axis.
    const double norms = std::abs(oa.norm() - ob.norm()) / std::max({oa.norm(), ob.norm(), 1e-12});
    return lengths + norms + 0.1 * std::abs(t.subtreeSize[size_t(a)] - t.subtreeSize[size_t(b)]);
}

std::pair<int, int> mostAlikePair(const MotionClip& clip, const Topology& t,
                                  const std::vector<int>& branches) {
    std::pair<int, int> best{-1, -1};
    double bestCost = 1e300;
    for (size_t i = 0; i < branches.size(); ++i)
        for (size_t k = i + 1; k < branches.size(); ++k) {
            const double cost = pairCost(clip, t, branches[i], branches[k]);
            if (cost < bestCost) {
                bestCost = cost;
                best = {branches[i], branches[k]};
            }
        }
    // Costs that are all NaN or too large to compare (absurd offsets): the first two, so that a
    // pair is always a pair.
    if (best.first < 0 && branches.size() >= 2)
        best = {branches[0], branches[1]};
    return best;
}

// Follows single children from `first` to a fork or a tip.
std::vector<int> followChain(const Topology& t, int first) {
    std::vector<int> chain{first};
    while (t.children[size_t(chain.back())].size() == 1)
        chain.push_back(t.children[size_t(chain.back())].front());
    return chain;
}

double chainLength(const MotionClip& clip, const std::vector<int>& joints) {
    double length = 0.0;
    for (size_t i = 1; i < joints.size(); ++i)
        length += clip.joints[size_t(joints[i])].offset.norm();
    return length;
}

// MotionChain::limbStart: the first two segments of positive length, the first of them a
// collarbone or a hip offset when it is short against the next.
size_t findLimbStart(const MotionClip& clip, const MotionChain& chain) {
    const bool arm = chain.kind == ChainKind::LeftArm || chain.kind == ChainKind::RightArm;
    const bool leg = chain.kind == ChainKind::LeftLeg || chain.kind == ChainKind::RightLeg;
    if (!arm && !leg)
        return 0;
    // Segment k runs from joints[k] to joints[k + 1]; joints at one place make no segment.
    std::vector<size_t> starts;
    std::vector<double> lengths;
    for (size_t k = 0; k + 1 < chain.joints.size() && lengths.size() < 3; ++k) {
        const double length = clip.joints[size_t(chain.joints[k + 1])].offset.norm();
        if (length > 0.0) {
            starts.push_back(k);
            lengths.push_back(length);
        }
    }
    // A limb needs two segments of its own after the short one (upper arm and forearm, or
    // thigh and shin), so a chain of two segments is the limb itself.
    if (lengths.size() < 3)
        return 0;
    // Names decide where they are plain: a collar, a clavicle or CMU's hip joint is the short
    // segment; an upper arm or a thigh is the limb. ("Shoulder" is either: CMU's is the upper
    // arm, Mixamo's the collarbone.)
    auto says = [&](size_t k, std::initializer_list<std::string_view> words) {
        std::string name = lower(clip.joints[size_t(chain.joints[k])].name);
        if (const size_t colon = name.rfind(':'); colon != std::string::npos)
            name.erase(0, colon + 1);
        for (std::string_view word : words)
            if (name.find(word) != std::string::npos)
                return true;
        return false;
    };
    auto isLimb = [&](size_t k) {
        return says(k, {"upperarm", "uparm", "humerus", "upleg", "upperleg", "thigh", "femur"}) ||
               (says(k, {"arm"}) && !says(k, {"fore", "lower"}));
    };
    const size_t first = starts[0], next = starts[0] + 1;
    if (says(first, {"collar", "clavicle", "hipjoint"}) || (!isLimb(first) && isLimb(next)))
        return next;
    if (isLimb(first))
        return first;
    return lengths[0] < (arm ? 0.8 : 0.5) * lengths[1] ? next : first;
}

}  // namespace

std::string_view chainKindName(ChainKind kind) {
    switch (kind) {
        case ChainKind::Spine:
            return "spine";
        case ChainKind::Head:
            return "head";
        case ChainKind::LeftArm:
            return "left-arm";
        case ChainKind::RightArm:
            return "right-arm";
        case ChainKind::LeftLeg:
            return "left-leg";
        case ChainKind::RightLeg:
            return "right-leg";
        case ChainKind::Tail:
            return "tail";
        case ChainKind::Finger:
            return "finger";
        case ChainKind::Other:
            return "other";
    }
    return "other";
}

const MotionChain* MotionChains::find(ChainKind kind) const {
    for (const MotionChain& chain : chains)
        if (chain.kind == kind)
            return &chain;
    return nullptr;
}

int sideFromName(std::string_view raw) {
    if (const size_t colon = raw.rfind(':'); colon != std::string_view::npos)
        raw = raw.substr(colon + 1);
    if (raw.ends_with("_End"))
        raw = raw.substr(0, raw.size() - 4);
    const std::string name = lower(raw);
    if (name.find("left") != std::string::npos)
        return 1;
    if (name.find("right") != std::string::npos)
        return -1;
    if (name.size() < 2)
        return 0;
    // A lone "l" or "r" between separators: "L_Hand", "hand_r", "thigh.L", "Bip01 L Thigh".
    auto isSeparator = [](char c) { return c == '_' || c == '.' || c == ' ' || c == '-'; };
    for (size_t i = 0; i < name.size(); ++i)
        if ((name[i] == 'l' || name[i] == 'r') && (i == 0 || isSeparator(name[i - 1])) &&
            (i + 1 == name.size() || isSeparator(name[i + 1])))
            return name[i] == 'l' ? 1 : -1;
    if ((raw[0] == 'L' || raw[0] == 'R') && std::isupper(static_cast<unsigned char>(raw[1])))
        return raw[0] == 'L' ? 1 : -1;
    if ((name[0] == 'l' || name[0] == 'r') && startsWithPart(std::string_view(name).substr(1)))
        return name[0] == 'l' ? 1 : -1;
    return 0;
}

std::vector<Vector3d> motionRestPositions(const MotionClip& clip) {
    std::vector<Vector3d> rest(clip.joints.size(), Vector3d::Zero());
    for (size_t j = 0; j < clip.joints.size(); ++j) {
        const int parent = clip.joints[j].parent;
        rest[j] = (parent < 0 ? Vector3d::Zero() : rest[size_t(parent)]) + clip.joints[j].offset;
    }
    return rest;
}

Result<MotionChains> findMotionChains(const MotionClip& clip) {
    if (std::string problem = clip.validate(); !problem.empty())
        return fail(ErrorCode::InvalidParameter, "motion clip: " + problem);
    const Topology t = topology(clip);
    const std::vector<Vector3d> rest = motionRestPositions(clip);
    Eigen::AlignedBox3d box;
    for (const Vector3d& p : rest)
        box.extend(p);
    if (!(box.diagonal().norm() > 1e-9))
        return fail(ErrorCode::InvalidParameter,
                    "motion clip: every joint of the rest pose is at one point");

    MotionChains result;
    std::vector<MotionChain>& chains = result.chains;
    auto addChain = [&](ChainKind kind, std::vector<int> joints) {
        MotionChain chain;
        chain.kind = kind;
        chain.restLength = chainLength(clip, joints);
        chain.joints = std::move(joints);
        chains.push_back(std::move(chain));
        return chains.size() - 1;
    };
    // Forks at the end of a chain: fingers (of limbs) or other chains, recursively.
    auto addForks = [&](auto&& self, int joint, ChainKind forkKind) -> void {
        for (int c : t.children[size_t(joint)]) {
            std::vector<int> sub = followChain(t, c);
            const int last = sub.back();
            addChain(forkKind, std::move(sub));
            self(self, last, forkKind);
        }
    };

    // 1–2: the hub and its branches.
    std::vector<int> spine = followChain(t, 0);
    const int hub = spine.back();
    std::vector<int> branches = t.children[size_t(hub)];
    std::vector<int> armsHeadHub;
    int spineBranch = -1;
    if (!branches.empty()) {
        for (int b : branches)
            if (hasWideFork(t, b) &&
                (spineBranch < 0 || t.subtreeSize[size_t(b)] > t.subtreeSize[size_t(spineBranch)]))
                spineBranch = b;
        if (spineBranch < 0 && t.children[size_t(hub)].size() >= 3) {
            // The hub itself is the chest (a skeleton without legs, or an upper body).
            spineBranch = -2;
        }
        if (spineBranch == -1)
            for (int b : branches)
                if (spineBranch < 0 || t.subtreeSize[size_t(b)] > t.subtreeSize[size_t(spineBranch)])
                    spineBranch = b;
    }
    std::vector<int> legs, tails;
    int chest = hub;
    if (spineBranch >= 0) {
        std::vector<int> rest_;
        for (int b : branches)
            if (b != spineBranch)
                rest_.push_back(b);
        if (rest_.size() >= 2) {
            const auto [a, b] = mostAlikePair(clip, t, rest_);
            legs = {a, b};
            for (int r : rest_)
                if (r != a && r != b)
                    tails.push_back(r);
        } else {
            tails = rest_;
        }
        // The spine goes on to the chest: the first joint with two or more children.
        std::vector<int> up = followChain(t, spineBranch);
        spine.insert(spine.end(), up.begin(), up.end());
        chest = spine.back();
    }
    const size_t spineIndex = addChain(ChainKind::Spine, spine);

    // 3: arms and head at the chest.
    std::vector<int> upper = spineBranch == -1 ? std::vector<int>{} : t.children[size_t(chest)];
    int headBranch = -1;
    std::vector<int> arms, others;
    if (!upper.empty()) {
        if (upper.size() >= 3 || (upper.size() == 2 && spineBranch == -2)) {
            const auto [a, b] = mostAlikePair(clip, t, upper);
            arms = {a, b};
        }
        const Vector3d base = rest[size_t(chest)];
        const Vector3d upGuess = (rest[size_t(chest)] - rest[0]).squaredNorm() > 1e-12
                                     ? Vector3d(rest[size_t(chest)] - rest[0])
                                     : Vector3d::UnitY();
        double highest = -1e300;
        for (int b : upper) {
            if (std::find(arms.begin(), arms.end(), b) != arms.end())
                continue;
            const std::vector<int> path = followChain(t, b);
            const double height = (rest[size_t(path.back())] - base).dot(upGuess.normalized());
            if (height > highest) {
                highest = height;
                headBranch = b;
            }
        }
        for (int b : upper)
            if (b != headBranch && std::find(arms.begin(), arms.end(), b) == arms.end())
                others.push_back(b);
    }

    // 5: the axes. Up: hips (the hub, where the legs branch; not a root joint a file may keep
    // on the ground below them) → head tip.
    const int headTip = headBranch >= 0 ? followChain(t, headBranch).back() : spine.back();
    Vector3d upVector = rest[size_t(headTip)] - rest[size_t(hub)];
    if (upVector.squaredNorm() < 1e-12)
        upVector = rest[size_t(headTip)] - rest[0];
    if (upVector.squaredNorm() < 1e-12)
        upVector = box.diagonal();
    result.up = snapToAxis(upVector);

    // Pairs, each member with its chain and tip.
    struct Member {
        int branch;
        std::vector<int> chain;
        int side = 0;
    };
    auto membersOf = [&](const std::vector<int>& pair) {
        std::vector<Member> members;
        for (int b : pair) {
            Member m{b, followChain(t, b), 0};
            int vote = 0;
            for (int j : m.chain)
                vote += sideFromName(clip.joints[size_t(j)].name);
            m.side = vote > 0 ? 1 : (vote < 0 ? -1 : 0);
            members.push_back(std::move(m));
        }
        return members;
    };
    std::vector<Member> armMembers = membersOf(arms), legMembers = membersOf(legs);
    // Where a limb sits on the body: its first joint away from the joint it branches from (a
    // hip or a shoulder; CMU's LHipJoint sits on the hips). Sides are told from these, not from
    // the tips, which a rest pose mid-stride puts ahead and behind rather than left and right.
    auto rootOf = [&](const Member& m) {
        const Vector3d branch = rest[size_t(clip.joints[size_t(m.chain.front())].parent)];
        const double scale = std::max(chainLength(clip, m.chain), 1e-12);
        for (int j : m.chain)
            if ((rest[size_t(j)] - branch).norm() > 0.01 * scale)
                return rest[size_t(j)];
        return rest[size_t(m.chain.back())];
    };

    Vector3d leftVector = Vector3d::Zero();
    for (const std::vector<Member>* group : {&armMembers, &legMembers})
        if (group->size() == 2 && (*group)[0].side != 0 && (*group)[0].side == -(*group)[1].side)
            for (const Member& m : *group)
                leftVector += m.side * (rootOf(m) - rest[0]);
    leftVector -= leftVector.dot(result.up) * result.up;
    if (leftVector.norm() > 1e-6 * box.diagonal().norm()) {
        result.left = snapToAxis(leftVector);
        result.sideEvidence = SideEvidence::Names;
        result.forward = result.left.cross(result.up);
    } else {
        Vector3d toes = Vector3d::Zero();
        for (const Member& m : legMembers) {
            // The sole: the part of the leg after its lowest-but-one joint, seen from above.
            if (m.chain.size() >= 2) {
                const Vector3d d = rest[size_t(m.chain.back())] - rest[size_t(m.chain[m.chain.size() - 2])];
                toes += d - d.dot(result.up) * result.up;
            }
        }
        const double legScale =
            legMembers.empty() ? 0.0 : chainLength(clip, legMembers.front().chain);
        if (legMembers.size() == 2 && toes.norm() > 0.02 * legScale) {
            result.forward = snapToAxis(toes);
            result.sideEvidence = SideEvidence::Toes;
        } else {
            result.forward = std::abs(result.up.z()) > 0.5 ? Vector3d(0, -1, 0) : Vector3d::UnitZ();
            if (std::abs(result.forward.dot(result.up)) > 0.5)
                result.forward = Vector3d::UnitZ();
            result.sideEvidence = SideEvidence::Assumed;
        }
        result.left = result.up.cross(result.forward);
    }
    result.toSketch.row(0) = result.left.transpose();
    result.toSketch.row(1) = result.up.transpose();
    result.toSketch.row(2) = result.forward.transpose();

    // Splits a pair by which side of the hips its tip lies.
    auto addPair = [&](std::vector<Member>& members, ChainKind leftKind, ChainKind rightKind) {
        if (members.size() != 2)
            return;
        const double a = (rootOf(members[0]) - rest[0]).dot(result.left);
        const double b = (rootOf(members[1]) - rest[0]).dot(result.left);
        const bool firstLeft = a >= b;
        for (size_t i = 0; i < 2; ++i) {
            const bool left = (i == 0) == firstLeft;
            const int last = members[i].chain.back();
            addChain(left ? leftKind : rightKind, members[i].chain);
            addForks(addForks, last, ChainKind::Finger);
        }
    };
    if (headBranch >= 0) {
        std::vector<int> head = followChain(t, headBranch);
        const int last = head.back();
        addChain(ChainKind::Head, std::move(head));
        addForks(addForks, last, ChainKind::Other);
    }
    addPair(armMembers, ChainKind::LeftArm, ChainKind::RightArm);
    addPair(legMembers, ChainKind::LeftLeg, ChainKind::RightLeg);
    for (int b : tails) {
        std::vector<int> tail = followChain(t, b);
        const int last = tail.back();
        addChain(ChainKind::Tail, std::move(tail));
        addForks(addForks, last, ChainKind::Other);
    }
    for (int b : others) {
        std::vector<int> other = followChain(t, b);
        const int last = other.back();
        addChain(ChainKind::Other, std::move(other));
        addForks(addForks, last, ChainKind::Other);
    }
    if (spineBranch == -1)
        addForks(addForks, chains[spineIndex].joints.back(), ChainKind::Other);

    // Legs: contact joints and the hip-to-sole length.
    double legSum = 0.0;
    int legCount = 0;
    for (MotionChain& chain : chains) {
        if (chain.kind != ChainKind::LeftLeg && chain.kind != ChainKind::RightLeg)
            continue;
        double lowest = 1e300, highest = -1e300;
        for (int j : chain.joints) {
            lowest = std::min(lowest, rest[size_t(j)].dot(result.up));
            highest = std::max(highest, rest[size_t(j)].dot(result.up));
        }
        double arc = 0.0;
        for (size_t i = 0; i < chain.joints.size(); ++i) {
            const int j = chain.joints[i];
            if (i > 0)
                arc += clip.joints[size_t(j)].offset.norm();
            if (rest[size_t(j)].dot(result.up) - lowest <= 0.15 * (highest - lowest)) {
                chain.contactJoint = j;
                legSum += arc + rest[size_t(j)].dot(result.up) - lowest;
                ++legCount;
                break;
            }
        }
    }
    result.legLength = legCount > 0 ? legSum / legCount : 0.0;
    for (MotionChain& chain : chains)
        chain.limbStart = findLimbStart(clip, chain);
    double low = 1e300, high = -1e300;
    for (const Vector3d& p : rest) {
        low = std::min(low, p.dot(result.up));
        high = std::max(high, p.dot(result.up));
    }
    result.height = high - low;
    return result;
}

int findHipsJoint(const MotionClip& clip, const MotionChains& chains) {
    for (ChainKind kind : {ChainKind::LeftLeg, ChainKind::RightLeg})
        if (const MotionChain* leg = chains.find(kind); leg && !leg->joints.empty())
            if (const int parent = clip.joints[size_t(leg->joints.front())].parent; parent >= 0)
                return parent;
    if (const MotionChain* spine = chains.find(ChainKind::Spine); spine && !spine->joints.empty())
        return spine->joints.front();
    return 0;
}

}  // namespace inkrig::anim
