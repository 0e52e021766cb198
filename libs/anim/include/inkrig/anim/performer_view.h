#pragma once

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "inkrig/anim/retarget_motion.h"

namespace inkrig::anim {

/// The performer as retargetMotion() sees them, for showing beside the character: the clip
/// standing (rebaseOnStandingFrame()), turned to face forward (faceRootForward()) and, in the
/// sketch plane, each limb group seen from its own view, the arms and legs turned about where
/// they join the body. One preparation serves the preview and the retargeting alike.
class PerformerView {
public:
    /// Prepares `clip` as retargetMotion(clip, skeleton, mapping, params) would. Fails as it
    /// does.
    static Result<PerformerView> of(const MotionClip& clip, const rig::Skeleton& skeleton,
                                    const MotionMapping& mapping, const RetargetParams& params);
    PerformerView(PerformerView&&) noexcept;
    PerformerView& operator=(PerformerView&&) noexcept;
    ~PerformerView();

    size_t frameCount() const;
    double framesPerSecond() const;
    const std::vector<MotionJoint>& joints() const;
    const MotionChains& chains() const;
    /// Each group's view (resolved) and why (chooseSketchViews()); Front in 3D.
    const GroupViews& views() const;
    const SketchViewChoice& choice() const;
    /// The hips joint (findHipsJoint()) and the performer's rest height along up, file units.
    int hips() const;
    double height() const;
    /// Sketch units per file unit of the character's root motion (RetargetTally::rootScale).
    double rootScale() const;
    /// #J joint positions at `frame` in the sketch frame (x right, y up, z towards the viewer),
    /// file units: the body in its group's view, each arm and leg turned about the joint it
    /// hangs from into its own. Past the last frame, the last frame.
    std::vector<Eigen::Vector3d> positions(size_t frame) const;

private:
    struct Data;
    explicit PerformerView(std::unique_ptr<Data> data);
    std::unique_ptr<Data> m_data;
};

}  // namespace inkrig::anim
