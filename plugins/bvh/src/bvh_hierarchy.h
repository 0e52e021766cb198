#pragma once

// The BVH reader's HIERARCHY section: joints, offsets and the channels a motion row holds.

#include <string>
#include <vector>

#include "inkrig/anim/motion.h"
#include "inkrig/base/error.h"

namespace inkrig::bvh::detail {

class Tokens;

// One channel of one joint: which joint, what it drives.
enum class ChannelKind : unsigned char {
    PositionX,
    PositionY,
    PositionZ,
    RotationX,
    RotationY,
    RotationZ
};

struct Channel {
    int joint;
    ChannelKind kind;
};

// What readHierarchy() gives the motion reader.
struct Hierarchy {
    std::vector<anim::MotionJoint> joints;
    std::vector<Channel> channels;  // in the order their values appear on a motion row
};

// Reads the hierarchy from its HIERARCHY keyword to the last joint's closing brace, leaving
// `tokens` after it. Joint names are unique; offsets finite and within ±kMaxMotionCoordinate.
Result<Hierarchy> readHierarchy(Tokens& tokens, std::vector<std::string>& warnings);

}  // namespace inkrig::bvh::detail
