#include "inkrig/anim/face_motion_forward.h"
#include "inkrig/anim/rebase_on_standing_frame.h"
#include "retarget_plan.h"

namespace inkrig::anim::detail {

PreparedMotion prepareMotion(const MotionClip& clip, const RetargetParams& params) {
    PreparedMotion prepared;
    prepared.standing = rebaseOnStandingFrame(clip);
    if (params.plane != RetargetPlane::Sketch)
        return prepared;
    const MotionClip& standing = prepared.standing ? *prepared.standing : clip;
    if (auto chains = findMotionChains(standing)) {  // else planRetarget() reports why
        const bool side = params.view == SketchView::Side ||
                          (params.view == SketchView::Auto &&
                           bestSeenFromTheSide(standing, *chains));
        prepared.view = side ? SketchView::Side : SketchView::Front;
        prepared.root = faceRootForward(standing, *chains, side);
    }
    return prepared;
}

Result<RetargetPlan> planPreparedRetarget(const MotionClip& clip, const PreparedMotion& prepared,
                                          const rig::Skeleton& skeleton,
                                          const MotionMapping& mapping,
                                          const RetargetParams& params) {
    auto planned = planRetarget(prepared.standing ? *prepared.standing : clip, skeleton, mapping,
                                params);
    if (planned && !prepared.root.rotations.empty())
        planned->root = &prepared.root;
    return planned;
}

}  // namespace inkrig::anim::detail
