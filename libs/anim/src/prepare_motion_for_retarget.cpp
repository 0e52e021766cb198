#include "inkrig/anim/face_motion_forward.h"
#include "inkrig/anim/rebase_on_standing_frame.h"
#include "retarget_plan.h"

namespace inkrig::anim::detail {

PreparedMotion prepareMotion(const MotionClip& clip, const RetargetParams& params) {
    PreparedMotion prepared;
    auto chains = findMotionChains(clip);  // validates the clip, once
    if (!chains)
        return prepared;  // planRetarget() reports why
    prepared.standing = rebaseOnStandingFrame(clip, *chains);
    if (prepared.standing)
        chains = findMotionChains(*prepared.standing);
    if (!chains)
        return prepared;
    prepared.chains = std::move(*chains);
    if (params.plane != RetargetPlane::Sketch)
        return prepared;
    const MotionClip& standing = prepared.standing ? *prepared.standing : clip;
    const bool side = params.view == SketchView::Side ||
                      (params.view == SketchView::Auto &&
                       bestSeenFromTheSide(standing, *prepared.chains));
    prepared.view = side ? SketchView::Side : SketchView::Front;
    prepared.root = faceRootForward(standing, *prepared.chains, side);
    return prepared;
}

Result<RetargetPlan> planPreparedRetarget(const MotionClip& clip, const PreparedMotion& prepared,
                                          const rig::Skeleton& skeleton,
                                          const MotionMapping& mapping,
                                          const RetargetParams& params) {
    auto planned = planRetarget(prepared.standing ? *prepared.standing : clip, skeleton, mapping,
                                params, prepared.chains ? &*prepared.chains : nullptr);
    if (planned && !prepared.root.rotations.empty())
        planned->root = &prepared.root;
    return planned;
}

}  // namespace inkrig::anim::detail
