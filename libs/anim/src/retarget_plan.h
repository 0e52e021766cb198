#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "inkrig/anim/face_motion_forward.h"
#include "inkrig/anim/find_motion_chains.h"
#include "inkrig/anim/retarget_motion.h"

// What retargetMotion() and measureRetargetQuality() work out once, before the frames.
namespace inkrig::anim::detail {

struct JointPlan {
    int start = -1, end = -1;  // mocap segment; -1: unmapped
    bool mirrored = false;
    LimbGroup group = LimbGroup::Body;  // of the chain it follows
    // File → sketch for the joint's segment: its group's view of the faced-forward performer.
    Eigen::Matrix3d toView = Eigen::Matrix3d::Identity();
    double restSegmentLength = 0.0;                             // mocap, file units
    Eigen::Quaterniond align = Eigen::Quaterniond::Identity();  // mocap rest dir → bone rest dir
    // The unit direction, in the joint's rest frame, that is turned onto the target: x for
    // relative entries and in planar plans (whose `align` carries the chord), the bone's chord
    // for absolute entries otherwise.
    Eigen::Vector3d aim = Eigen::Vector3d::UnitX();
    Eigen::Quaterniond restLocal = Eigen::Quaterniond::Identity();  // parent rest⁻¹ · own rest
    Eigen::Quaterniond restWorld = Eigen::Quaterniond::Identity();
    bool hinge = false;
    rig::JointLimits limits;
    // The limits as half-angle quaternion parts, so that no frame needs trigonometry: a
    // hinge's turns to minAngle and maxAngle, a ball's cos(swing) and half-swing.
    Eigen::Quaterniond minTurn = Eigen::Quaterniond::Identity();
    Eigen::Quaterniond maxTurn = Eigen::Quaterniond::Identity();
    double cosSwing = 1.0, cosHalfSwing = 1.0, sinHalfSwing = 0.0;
    double alignCos = 1.0, alignSin = 0.0;  // planar plans: the alignment's full angle
};

// The clip as retargeting uses it (see retargetMotion()): `standing` when the clip had to be
// rebased (use it instead of the clip), `root` the faced-forward root (empty: the clip's own).
struct PreparedMotion {
    std::optional<MotionChains> chains;  // of the clip as used; none: planRetarget() says why
    std::optional<MotionClip> standing;
    ForwardRoot root;
    // Every group's view, resolved: the mapping's own, else RetargetParams::view, else the
    // automatic choice (Front everywhere in 3D).
    GroupViews views{{SketchView::Front, SketchView::Front, SketchView::Front}};
    SketchViewChoice choice;
};
PreparedMotion prepareMotion(const MotionClip& clip, const RetargetParams& params,
                             const GroupViews& mappingViews);

struct RetargetPlan {
    MotionChains chains;
    // When set, the root joint's rotation and translation in every frame, replacing the
    // clip's (faceRootForward(): the performer turned to face forward).
    const ForwardRoot* root = nullptr;
    // File → sketch per limb group (its view of the faced-forward performer), as matrices and
    // as rotations; the root turns in the body's view and travels in the legs'.
    std::array<Eigen::Matrix3d, 3> toView;
    std::array<Eigen::Quaterniond, 3> toViewRotation;
    bool flatten = true;
    // A body drawn from above (BodyPlan::topView) stands on the drawing's plane. In 3D the
    // body's view turns into the drawing by `viewToDrawing` (its forward, +x, to where the head
    // points, its up, +y, to +z), so that the root turns as the performer does about their
    // vertical (and not as they lean forward). In the sketch plane the performer always faces
    // forward (faceRootForward()) and what is left of their turn about the vertical is the
    // pelvis's sway, which would swing the whole body about its root: the root keeps its
    // drawn orientation there.
    bool topView = false;
    Eigen::Vector3d heading = Eigen::Vector3d::UnitX();  // BodyPlan::headDirection, unit
    Eigen::Quaterniond viewToDrawing = Eigen::Quaterniond::Identity();
    // Flattened and every rest frame and alignment a turn about z: every rotation of every
    // frame is one too, and retargetMotion() works with half-angle unit complex numbers.
    bool planar = false;
    std::vector<JointPlan> joints;  // one per character joint
    std::vector<int> motionParents;
    // The mocap joints whose world rotation a frame needs: those with children, and the joint
    // the root follows.
    std::vector<bool> motionRotationNeeded;
    int rootMotionJoint = -1;  // the mocap joint the root follows, -1: the root stays
    // Where the character's root is the whole trunk (no joint of it follows the performer's
    // spine), the top of the performer's spine (the chest), and its rest direction from the
    // joint the root follows, unit, file axes: the root turns as the trunk does (rootTurn()),
    // not as the pelvis alone, which rolls and tips under a kick while the chest stays up.
    // -1: the root turns as the joint it follows.
    int trunkTopJoint = -1;
    Eigen::Vector3d trunkRest = Eigen::Vector3d::UnitY();
    double flatThreshold = 0.3;  // RetargetParams::flatThreshold
    // An object on a base (BodyPlanKind::Object): the base's joint, held where it is drawn;
    // -1 otherwise.
    int baseJoint = -1;
    double rootScale = 0.0;
    double restRootHeight = 0.0;  // mocap rest: the followed joint's height above the lowest
                                  // joint, file units
    size_t mapped = 0, skipped = 0;
    std::vector<std::string> notes;
    // Per character limb (findCharacterLimbs() order): where the performer's limb it follows
    // is in depth, for layering. `base`, `end`: the limb's real root and its chain's end (-1:
    // the limb follows nothing, and passes in front); its group's view.
    struct LimbDepth {
        int base = -1, end = -1;
        Eigen::Matrix3d toView = Eigen::Matrix3d::Identity();
    };
    std::vector<LimbDepth> limbDepths;
    std::vector<int> limbFirstJoints;  // per limb: its first joint
    int hipsJoint = 0;                 // the mocap joint depths are measured from
    // The character's legs: the joints from the one that follows the performer's thigh down
    // to the foot, the foot's tip in the last one's rest frame (the end of its longest bone),
    // and the mocap joint that touches the ground for it.
    struct Leg {
        std::vector<int> joints;
        Eigen::Vector3d tipLocal = Eigen::Vector3d::Zero();
        int contactJoint = -1;
    };
    std::vector<Leg> legs;
    double characterLegLength = 0.0;
    // Where the root turns as the trunk does (trunkTopJoint): the middle of the rest positions
    // of the joints where the legs join the body, model space. The body turns about it, as the
    // performer's trunk turns about their hips, and not about the root (a doll's is at the
    // middle of its body: leaning forward about it would swing the legs back). Unset: it
    // turns about the root.
    std::optional<Eigen::Vector3d> hipPoint;
};

Result<RetargetPlan> planRetarget(const MotionClip& clip, const rig::Skeleton& skeleton,
                                  const MotionMapping& mapping, const RetargetParams& params,
                                  const GroupViews& views, const MotionChains* knownChains);
// planRetarget() of a prepared clip (`prepared` is prepareMotion(`clip`)): the standing clip
// when the clip had to be rebased, with the faced-forward root when there is one. The plan
// refers to `prepared`, which must outlive it.
Result<RetargetPlan> planPreparedRetarget(const MotionClip& clip, const PreparedMotion& prepared,
                                          const rig::Skeleton& skeleton,
                                          const MotionMapping& mapping,
                                          const RetargetParams& params);

// World positions (file units and axes) of every mocap joint in a frame; `rotations` is scratch.
void motionPositions(const RetargetPlan& plan, const MotionClip& clip, size_t frame,
                     std::vector<Eigen::Quaterniond>& rotations,
                     std::vector<Eigen::Vector3d>& positions);

// motionPositions() for the `count` ≤ `stride` frames from `first`, joint by joint: joint j of
// frame first + b at [j · stride + b]. World rotations only where motionRotationNeeded.
void motionPositionsBlock(const RetargetPlan& plan, const MotionClip& clip, size_t first,
                          size_t count, size_t stride, std::vector<Eigen::Quaterniond>& rotations,
                          std::vector<Eigen::Vector3d>& positions);

// Per leg (RetargetPlan::legs) and frame pair f → f + 1: whether the mocap foot is down, its
// contact joint within 10 % of the leg length of its lowest height over the clip and moving
// slower than half a leg length per second along the ground. `feet`: per leg, the contact
// joint's world position (file units) at every frame.
std::vector<std::vector<bool>> footDown(const RetargetPlan& plan,
                                        const std::vector<std::vector<Eigen::Vector3d>>& feet,
                                        double framesPerSecond);

// A mapped joint's mocap segment in the sketch frame (mirrored, flattened as planned), not
// normalised; `full` receives the unflattened length.
Eigen::Vector3d segmentDirection(const RetargetPlan& plan, const JointPlan& joint,
                                 const std::vector<Eigen::Vector3d>& positions, double* full);

// The group of the chain a mocap joint is in; fingers and toes go with their arm or leg.
LimbGroup limbGroupOf(const MotionChains& chains, const std::vector<int>& parents, int joint);

// The mocap root's world rotation (file axes, relative to rest), as a turn of the character
// root (the body's view, turned into a drawing from above, flattened to a turn about z as
// planned). With a trunk top (RetargetPlan::trunkTopJoint) and `spine`, the frame's hips to
// chest (file axes): in 3D the hips' turn and then the shortest turn that takes the rest
// spine it carries to the frame's; flattened, the spine's turn in the plane, blending to the
// twist about the sketch normal as the spine points at the viewer.
Eigen::Quaterniond rootTurn(const RetargetPlan& plan, const Eigen::Quaterniond& hipsWorld,
                            const Eigen::Vector3d* spine, const Eigen::Quaterniond& rootRest);

}  // namespace inkrig::anim::detail
