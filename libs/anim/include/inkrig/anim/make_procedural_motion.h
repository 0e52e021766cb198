#pragma once

#include <cstdint>

#include "inkrig/anim/motion.h"

namespace inkrig::anim {

/// Which motion makeProceduralMotion() performs.
enum class ProceduralMotionKind : std::uint8_t {
    Walk,  ///< a looping walk cycle straight ahead, feet planted while on the ground
    Jump,  ///< stand, crouch, jump up and forward, land, stand again
};

/// How the joints of a procedural motion are named.
enum class MotionNaming : std::uint8_t {
    Bvh,        ///< "Hips", "LeftUpLeg", "RightForeArm", … as in typical BVH files
    Mixamo,     ///< "mixamorig:Hips", "mixamorig:LeftArm", …
    Anonymous,  ///< "j0", "j1", …: nothing to learn from the names
};

/// The arms' rest pose of a procedural motion's skeleton.
enum class MotionRestPose : std::uint8_t {
    TPose,  ///< arms straight out sideways
    APose,  ///< arms 45° down from horizontal
};

/// Parameters of makeProceduralMotion().
struct ProceduralMotionParams {
    ProceduralMotionKind kind = ProceduralMotionKind::Walk;
    MotionNaming naming = MotionNaming::Bvh;
    MotionRestPose restPose = MotionRestPose::TPose;
    bool zUp = false;        ///< Z-up instead of Y-up: the whole clip turned +90° about x
    bool fingers = false;    ///< two two-joint fingers (thumb, index) on each hand
    bool tail = false;       ///< a three-joint tail from the hips, pointing back and down
    double framesPerSecond = 30.0;  ///< > 0
    double cycleSeconds = 1.0;      ///< walk: one cycle (two steps), > 0
    int cycles = 4;                 ///< walk: number of cycles, ≥ 1
    double strideCentimetres = 90.0;  ///< walk: distance the body travels in one cycle
};

/// A human-like motion-capture clip made in code, in the shape typical BVH files have: a Hips
/// root with position and rotation, Spine, Chest, Neck, Head, Left/Right Shoulder, UpperArm
/// (BVH "Arm"), ForeArm, Hand, and Left/Right UpLeg, Leg, Foot, Toe, with End Sites at every
/// tip. Centimetres, the performer standing on y = 0 (z = 0 with zUp), facing +z (−y with zUp),
/// their left towards +x. Every frame is a full pose (translations of non-root joints equal to
/// their offsets).
///
/// Walk: `cycles` cycles of `cycleSeconds`, the body moving `strideCentimetres` forward per
/// cycle; each foot is planted (fixed in space) for 60 % of the cycle, the legs posed by
/// two-bone IK; arms swing against the legs. Jump: 2 s, one jump about 30 cm high and 40 cm
/// forward. Invalid parameters (a rate, length or count ≤ 0) give a clip without frames.
MotionClip makeProceduralMotion(const ProceduralMotionParams& params = {});

/// The leg length of a procedural motion's skeleton (hip joint to ankle), centimetres.
inline constexpr double kProceduralLegCentimetres = 84.0;

}  // namespace inkrig::anim
