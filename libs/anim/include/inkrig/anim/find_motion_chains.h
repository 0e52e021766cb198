#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "inkrig/anim/motion.h"
#include "inkrig/base/error.h"

namespace inkrig::anim {

/// What a chain of a motion-capture skeleton is. "Left" and "Right" are the performer's own.
enum class ChainKind : std::uint8_t {
    Spine,  ///< the root (hips) up to the joint the arms and the neck branch from (the chest)
    Head,   ///< from the chest up: neck, head
    LeftArm,
    RightArm,
    LeftLeg,
    RightLeg,
    Tail,    ///< an extra branch from the hips besides the spine and the legs
    Finger,  ///< a branch from the end of an arm (or a leg) that forks
    Other,   ///< anything else (extra branches from the chest, from the head, …)
};

/// Stable lower-case name of a kind ("left-arm"), for logs and files.
std::string_view chainKindName(ChainKind kind);

/// Where the performer's left side was learnt from.
enum class SideEvidence : std::uint8_t {
    Names,     ///< joint names say Left/Right (Left, L_, _l, .L, LThigh, lfemur, …)
    Toes,      ///< no names: the feet point forward, so left = up × forward
    Assumed,   ///< neither: the usual convention for the up axis (Y-up faces +z, Z-up −y)
};

/// One chain: joints from its first joint to its tip, each the parent of the next.
struct MotionChain {
    ChainKind kind = ChainKind::Other;
    std::vector<int> joints;  ///< indices into MotionClip::joints; ends with the End Site if any
    /// Arc length of the chain at rest (sum of the offsets after the first joint), file units.
    double restLength = 0.0;
    /// Legs: the joint that touches the ground while standing (the ankle, found as the first
    /// joint of the chain within 15 % of the chain's height above its lowest point); -1 else.
    int contactJoint = -1;
    /// Arms and legs: the index into `joints` where the limb itself starts, at the upper arm
    /// or the thigh, past a short segment before it (a collarbone: CMU LeftCollar, Mixamo
    /// LeftShoulder, Bandai Shoulder_L; a hip offset: CMU LHipJoint). The first segment of
    /// positive length is that short segment when it is shorter than 0.8 (arms) or 0.5 (legs)
    /// of the next one; then the limb starts at the joint after it. 0 for every other chain.
    size_t limbStart = 0;
};

/// The chains of a motion-capture skeleton and the axes of its file.
struct MotionChains {
    std::vector<MotionChain> chains;
    /// Unit file axes, each a signed coordinate axis: up (hips → head), the performer's forward
    /// and left (forward = left × up).
    Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    Eigen::Vector3d forward = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d left = Eigen::Vector3d::UnitX();
    SideEvidence sideEvidence = SideEvidence::Assumed;
    /// File → sketch rotation (rows left, up, forward): the performer's left goes to +x (the
    /// viewer's right: a character drawn facing the viewer has its own left there), up to +y,
    /// forward to +z (towards the viewer).
    Eigen::Matrix3d toSketch = Eigen::Matrix3d::Identity();
    /// Mean over the legs of the hip-to-sole length at rest: arc length from the leg's first
    /// joint to its contact joint, plus the contact joint's height above the leg's lowest
    /// point. File units; 0 without legs.
    double legLength = 0.0;
    /// Rest extent of the skeleton along up, file units.
    double height = 0.0;

    /// The first chain of this kind, or nullptr.
    const MotionChain* find(ChainKind kind) const;
};

/// Classifies the chains of a motion-capture skeleton by topology, with names as a help:
/// 1. the hub is the first joint from the root with two or more children;
/// 2. of the hub's branches the spine is the one that leads to a joint with three or more
///    children (the chest), else the one with most joints; the two remaining branches most
///    alike (rest lengths, mirrored first offsets) are the legs, any others tails;
/// 3. at the chest, the two branches most alike are the arms, the one reaching highest is the
///    head, others are Other;
/// 4. a chain ends where it forks; the forks of an arm or a leg are fingers;
/// 5. up is hips → head tip (spine tip without a head); the performer's left comes from the
///    names when they say (from where the named limbs sit on the body: their hips and
///    shoulders, which stay left and right whatever the pose), else from the toes (forward),
///    else it is assumed (SideEvidence); each pair is then split into left and right by which
///    side of the body each member sits on.
/// Fails with InvalidParameter when the clip breaks MotionClip's invariants, or when its rest
/// pose has no extent (every joint at one point).
Result<MotionChains> findMotionChains(const MotionClip& clip);

/// Which side a joint name says: +1 left, −1 right, 0 neither. Understands "Left"/"Right"
/// anywhere, "L_"/"l_"/"L."/"L " prefixes, "_L"/"_l"/".L"/".l" suffixes, a capital L or R
/// before a capital ("LThigh") and l or r before a body part ("lfemur", "rhand"), after any
/// "namespace:" prefix.
int sideFromName(std::string_view name);

/// The performer's hips: the joint the legs branch from (a file may have a root joint on the
/// ground below them, as Bandai's joint_Root), else the spine's first joint, else the root.
int findHipsJoint(const MotionClip& clip, const MotionChains& chains);

/// Rest positions of every joint (file units and axes): the offsets summed from the root.
std::vector<Eigen::Vector3d> motionRestPositions(const MotionClip& clip);

}  // namespace inkrig::anim
