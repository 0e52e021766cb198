#include "inkrig/anim/make_procedural_motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace inkrig::anim {
namespace {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;
constexpr double kThigh = 42.0, kShin = 42.0;
constexpr double kAnkleHeight = 8.0;

Quaterniond rx(double degrees) {
    return Quaterniond(AngleAxisd(degrees * kDegree, Vector3d::UnitX()));
}
Quaterniond ry(double degrees) {
    return Quaterniond(AngleAxisd(degrees * kDegree, Vector3d::UnitY()));
}
Quaterniond rz(double degrees) {
    return Quaterniond(AngleAxisd(degrees * kDegree, Vector3d::UnitZ()));
}

double smoothstep(double a, double b, double x) {
    const double u = std::clamp((x - a) / (b - a), 0.0, 1.0);
    return u * u * (3.0 - 2.0 * u);
}

// The skeleton, T-pose, Y-up, facing +z, the performer's left towards +x.
struct JointSpec {
    std::string bvh, mixamo;
    int parent;
    Vector3d offset;
    bool endSite = false;
};

struct Skeleton {
    std::vector<JointSpec> joints;
    int hips = 0, spine = 0, chest = 0, neck = 0, head = 0, tail = -1;
    struct Side {
        int shoulder, arm, foreArm, hand, upLeg, leg, foot, toe;
    } side[2];  // 0: left (+x), 1: right
};

Skeleton buildSkeleton(const ProceduralMotionParams& params) {
    Skeleton s;
    auto add = [&](std::string bvh, std::string mixamo, int parent, Vector3d offset) {
        s.joints.push_back({std::move(bvh), "mixamorig:" + mixamo, parent, offset, false});
        return int(s.joints.size()) - 1;
    };
    auto end = [&](int parent, Vector3d offset) {
        s.joints.push_back({"", "", parent, offset, true});
    };
    s.hips = add("Hips", "Hips", -1, Vector3d(0, 95, 0));
    for (int k = 0; k < 2; ++k) {
        const double x = k == 0 ? 1.0 : -1.0;
        const std::string n = k == 0 ? "Left" : "Right";
        auto& side = s.side[k];
        side.upLeg = add(n + "UpLeg", n + "UpLeg", s.hips, Vector3d(9 * x, -3, 0));
        side.leg = add(n + "Leg", n + "Leg", side.upLeg, Vector3d(0, -kThigh, 0));
        side.foot = add(n + "Foot", n + "Foot", side.leg, Vector3d(0, -kShin, 0));
        side.toe = add(n + "Toe", n + "ToeBase", side.foot, Vector3d(0, -6, 12));
        end(side.toe, Vector3d(0, 0, 8));
    }
    s.spine = add("Spine", "Spine", s.hips, Vector3d(0, 10, 0));
    s.chest = add("Chest", "Spine1", s.spine, Vector3d(0, 15, 0));
    s.neck = add("Neck", "Neck", s.chest, Vector3d(0, 20, 0));
    s.head = add("Head", "Head", s.neck, Vector3d(0, 8, 0));
    end(s.head, Vector3d(0, 17, 0));
    for (int k = 0; k < 2; ++k) {
        const double x = k == 0 ? 1.0 : -1.0;
        const std::string n = k == 0 ? "Left" : "Right";
        auto& side = s.side[k];
        side.shoulder = add(n + "Shoulder", n + "Shoulder", s.chest, Vector3d(3 * x, 17, 0));
        side.arm = add(n + "Arm", n + "Arm", side.shoulder, Vector3d(14 * x, 0, 0));
        side.foreArm = add(n + "ForeArm", n + "ForeArm", side.arm, Vector3d(28 * x, 0, 0));
        side.hand = add(n + "Hand", n + "Hand", side.foreArm, Vector3d(26 * x, 0, 0));
        if (params.fingers) {
            const int thumb1 =
                add(n + "HandThumb1", n + "HandThumb1", side.hand, Vector3d(3 * x, 0, 4));
            const int thumb2 =
                add(n + "HandThumb2", n + "HandThumb2", thumb1, Vector3d(4 * x, 0, 2));
            end(thumb2, Vector3d(3 * x, 0, 1));
            const int index1 =
                add(n + "HandIndex1", n + "HandIndex1", side.hand, Vector3d(9 * x, 0, 2));
            const int index2 =
                add(n + "HandIndex2", n + "HandIndex2", index1, Vector3d(4 * x, 0, 0));
            end(index2, Vector3d(3 * x, 0, 0));
        } else {
            end(side.hand, Vector3d(18 * x, 0, 0));
        }
    }
    if (params.tail) {
        s.tail = add("Tail", "Tail", s.hips, Vector3d(0, -2, -10));
        const int tail2 = add("Tail1", "Tail1", s.tail, Vector3d(0, -8, -14));
        const int tail3 = add("Tail2", "Tail2", tail2, Vector3d(0, -8, -14));
        end(tail3, Vector3d(0, -6, -12));
    }
    return s;
}

// A bone whose rest direction is −y (a leg bone) turned to point along `down`, its z axis kept
// as close to `forward` as it can be.
Quaterniond legFrame(const Vector3d& down, const Vector3d& forward) {
    const Vector3d y = -down.normalized();
    Vector3d x = y.cross(forward);
    if (x.squaredNorm() < 1e-12)
        x = Vector3d::UnitX();
    x.normalize();
    Eigen::Matrix3d m;
    m.col(0) = x;
    m.col(1) = y;
    m.col(2) = x.cross(y);
    return Quaterniond(m).normalized();
}

// Two-bone IK with the knee bending forward: the thigh's and the shin's world orientations.
std::pair<Quaterniond, Quaterniond> legIk(const Vector3d& hip, const Vector3d& ankle,
                                          const Vector3d& forward) {
    Vector3d toAnkle = ankle - hip;
    const double d = std::clamp(toAnkle.norm(), 1e-6, kThigh + kShin - 1e-6);
    const Vector3d u = toAnkle.normalized();
    Vector3d w = forward - forward.dot(u) * u;
    w = w.squaredNorm() > 1e-12 ? w.normalized() : Vector3d::UnitZ();
    const double cosA = std::clamp((kThigh * kThigh + d * d - kShin * kShin) / (2 * kThigh * d),
                                   -1.0, 1.0);
    const double a = std::acos(cosA);
    const Vector3d knee = hip + kThigh * (std::cos(a) * u + std::sin(a) * w);
    const Vector3d reached = hip + d * u;
    return {legFrame(knee - hip, forward), legFrame(reached - knee, forward)};
}

// One frame's world orientations and root position, Y-up.
struct WorldPose {
    std::vector<Quaterniond> world;
    Vector3d root = Vector3d::Zero();
};

void poseArms(const Skeleton& s, WorldPose& p, double leftForward, double rightForward,
              double leftBend, double rightBend) {
    for (int k = 0; k < 2; ++k) {
        const auto& side = s.side[k];
        const double forward = k == 0 ? leftForward : rightForward;
        const double bend = k == 0 ? leftBend : rightBend;
        const double x = k == 0 ? 1.0 : -1.0;
        p.world[side.shoulder] = p.world[s.chest];
        p.world[side.arm] = rx(-forward) * rz(-80.0 * x);
        p.world[side.foreArm] = p.world[side.arm] * ry(-bend * x);
        p.world[side.hand] = p.world[side.foreArm];
    }
}

void poseLegs(const Skeleton& s, const ProceduralMotionParams& params, WorldPose& p,
              const Vector3d ankles[2]) {
    for (int k = 0; k < 2; ++k) {
        const auto& side = s.side[k];
        const Vector3d hip = p.root + p.world[s.hips] * s.joints[side.upLeg].offset;
        const auto [thigh, shin] = legIk(hip, ankles[k], Vector3d::UnitZ());
        p.world[side.upLeg] = thigh;
        p.world[side.leg] = shin;
        p.world[side.foot] = Quaterniond::Identity();
        p.world[side.toe] = Quaterniond::Identity();
    }
    (void)params;
}

WorldPose walkPose(const Skeleton& s, const ProceduralMotionParams& params, double t) {
    WorldPose p;
    p.world.assign(s.joints.size(), Quaterniond::Identity());
    const double period = params.cycleSeconds;
    const double stride = params.strideCentimetres;
    const double speed = stride / period;
    const double phase = t / period;
    const double turn = 2 * kPi * phase;
    p.root = Vector3d(2.0 * std::sin(turn), 87.0 + 1.5 * std::cos(2 * turn - 2 * kPi * 0.6),
                      speed * t);
    p.world[s.hips] = ry(4.0 * std::sin(turn));
    p.world[s.spine] = ry(2.0 * std::sin(turn));
    p.world[s.chest] = ry(-2.0 * std::sin(turn));
    p.world[s.neck] = Quaterniond::Identity();
    p.world[s.head] = Quaterniond::Identity();

    Vector3d ankles[2];
    for (int k = 0; k < 2; ++k) {
        const double footPhase = phase + (k == 0 ? 0.0 : 0.5);
        const double u = footPhase - std::floor(footPhase);
        const double stanceStart = t - u * period;
        const double plant = speed * (stanceStart + 0.3 * period);
        const double x = (k == 0 ? 9.0 : -9.0);
        if (u < 0.6) {
            ankles[k] = Vector3d(x, kAnkleHeight, plant);
        } else {
            const double swing = (u - 0.6) / 0.4;
            const double eased = 0.5 * (1.0 - std::cos(kPi * swing));
            ankles[k] = Vector3d(x, kAnkleHeight + 10.0 * std::sin(kPi * swing),
                                 plant + stride * eased);
        }
    }
    poseLegs(s, params, p, ankles);
    const double left = 20.0 * std::cos(turn - 2 * kPi * 0.6);
    const double right = 20.0 * std::cos(turn - 2 * kPi * 0.1);
    poseArms(s, p, left, right, 20.0 + 0.5 * (left + 20.0), 20.0 + 0.5 * (right + 20.0));
    if (s.tail >= 0) {
        const int tail2 = s.tail + 1, tail3 = s.tail + 2;
        p.world[s.tail] = p.world[s.hips] * rx(5.0 * std::sin(2 * turn));
        p.world[tail2] = p.world[s.tail] * ry(10.0 * std::sin(turn));
        p.world[tail3] = p.world[tail2] * ry(10.0 * std::sin(turn - 0.5));
    }
    return p;
}

// Piecewise linear through (time, value) points, eased between them.
double keyed(std::initializer_list<std::pair<double, double>> keys, double t) {
    auto it = keys.begin();
    if (t <= it->first)
        return it->second;
    for (auto next = it + 1; next != keys.end(); it = next, ++next)
        if (t <= next->first)
            return it->second +
                   (next->second - it->second) * smoothstep(it->first, next->first, t);
    return (keys.end() - 1)->second;
}

WorldPose jumpPose(const Skeleton& s, const ProceduralMotionParams& params, double t) {
    WorldPose p;
    p.world.assign(s.joints.size(), Quaterniond::Identity());
    constexpr double kStand = 92.0, kTakeoff = 94.0, kFlight = 0.5, kForward = 40.0;
    constexpr double kGravity = 960.0, kLiftOff = 0.85;
    double y, z = 0.0;
    const bool flying = t > kLiftOff && t < kLiftOff + kFlight;
    if (t <= kLiftOff) {
        y = keyed({{0.3, kStand}, {0.7, 70.0}, {kLiftOff, kTakeoff}}, t);
    } else if (flying) {
        const double tau = t - kLiftOff;
        y = kTakeoff + 0.5 * kGravity * kFlight * tau - 0.5 * kGravity * tau * tau;
        z = kForward * tau / kFlight;
    } else {
        y = keyed({{kLiftOff + kFlight, kTakeoff}, {1.6, 75.0}, {2.0, kStand}}, t);
        z = kForward;
    }
    p.root = Vector3d(0, y, z);
    const double crouch = flying ? 0.0 : std::clamp((kStand - y) / 22.0, 0.0, 1.0);
    p.world[s.hips] = rx(20.0 * crouch);
    p.world[s.spine] = p.world[s.hips];
    p.world[s.chest] = rx(10.0 * crouch);
    Vector3d ankles[2];
    for (int k = 0; k < 2; ++k) {
        const double x = k == 0 ? 9.0 : -9.0;
        if (flying) {
            const double tau = t - kLiftOff;
            const Vector3d hip = p.root + p.world[s.hips] * s.joints[s.side[k].upLeg].offset;
            ankles[k] = Vector3d(x, hip.y() - 83.0 + 15.0 * std::sin(kPi * tau / kFlight),
                                 hip.z() + 4.0 * std::sin(kPi * tau / kFlight));
        } else {
            ankles[k] = Vector3d(x, kAnkleHeight, z);
        }
    }
    poseLegs(s, params, p, ankles);
    const double arms = keyed({{0.3, 0.0},
                               {0.7, -40.0},
                               {kLiftOff, 80.0},
                               {1.1, 100.0},
                               {1.35, 30.0},
                               {1.6, -20.0},
                               {2.0, 0.0}},
                              t);
    poseArms(s, p, arms, arms, 15.0, 15.0);
    if (s.tail >= 0)
        for (int j = s.tail; j < s.tail + 3; ++j)
            p.world[j] = p.world[s.hips] * rx(-10.0 * crouch);
    return p;
}

}  // namespace

MotionClip makeProceduralMotion(const ProceduralMotionParams& params) {
    const Skeleton s = buildSkeleton(params);
    MotionClip clip;
    clip.framesPerSecond = params.framesPerSecond > 0.0 ? params.framesPerSecond : 30.0;
    // The rest pose: the arms of an A-pose hang 45° down, which turns every offset below the
    // upper arm.
    std::vector<Quaterniond> restTurn(s.joints.size(), Quaterniond::Identity());
    if (params.restPose == MotionRestPose::APose)
        for (int k = 0; k < 2; ++k)
            for (size_t j = size_t(s.side[k].arm); j < s.joints.size(); ++j) {
                int up = int(j);
                while (up >= 0 && up != s.side[k].arm)
                    up = s.joints[size_t(up)].parent;
                if (up == s.side[k].arm)
                    restTurn[j] = rz(k == 0 ? -45.0 : 45.0);
            }
    const Quaterniond toFile = params.zUp ? rx(90.0) : Quaterniond::Identity();
    for (size_t j = 0; j < s.joints.size(); ++j) {
        const JointSpec& spec = s.joints[j];
        MotionJoint joint;
        joint.parent = spec.parent;
        joint.endSite = spec.endSite;
        const Vector3d offset =
            spec.parent >= 0 ? restTurn[size_t(spec.parent)] * spec.offset : spec.offset;
        joint.offset = toFile * offset;
        if (spec.endSite)
            joint.name = clip.joints[size_t(spec.parent)].name + "_End";
        else if (params.naming == MotionNaming::Bvh)
            joint.name = spec.bvh;
        else if (params.naming == MotionNaming::Mixamo)
            joint.name = spec.mixamo;
        else
            joint.name = std::string("j").append(std::to_string(j));
        clip.joints.push_back(std::move(joint));
    }

    const bool walk = params.kind == ProceduralMotionKind::Walk;
    if (!(params.framesPerSecond > 0.0) || !(params.cycleSeconds > 0.0) || params.cycles < 1)
        return clip;
    const double seconds = walk ? params.cycles * params.cycleSeconds : 2.0;
    const size_t frames = size_t(std::lround(seconds * params.framesPerSecond)) + 1;
    const size_t count = s.joints.size();
    // End Sites and fingers keep their parent's orientation.
    std::vector<bool> follows(count, false);
    for (size_t j = 1; j < count; ++j) {
        const int parent = s.joints[j].parent;
        follows[j] = s.joints[j].endSite || parent == s.side[0].hand ||
                     parent == s.side[1].hand || follows[size_t(parent)];
    }
    clip.rotations.reserve(frames * count);
    clip.translations.reserve(frames * count);
    for (size_t f = 0; f < frames; ++f) {
        const double t = double(f) / params.framesPerSecond;
        WorldPose p = walk ? walkPose(s, params, t) : jumpPose(s, params, t);
        for (size_t j = 0; j < count; ++j)
            if (follows[j])
                p.world[j] = p.world[size_t(s.joints[j].parent)];
        for (size_t j = 0; j < count; ++j) {
            const int parent = s.joints[j].parent;
            const Quaterniond world = p.world[j] * restTurn[j].conjugate();
            const Quaterniond local =
                parent < 0 ? world
                           : (p.world[size_t(parent)] * restTurn[size_t(parent)].conjugate())
                                     .conjugate() *
                                 world;
            clip.rotations.push_back((toFile * local * toFile.conjugate()).normalized());
            clip.translations.push_back(parent < 0 ? Vector3d(toFile * p.root)
                                                   : clip.joints[j].offset);
        }
    }
    return clip;
}

}  // namespace inkrig::anim
