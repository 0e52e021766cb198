#include "inkrig/anim/choose_sketch_views.h"
#include "inkrig/anim/face_motion_forward.h"
#include "inkrig/anim/rebase_on_standing_frame.h"
#include "retarget_plan.h"

namespace inkrig::anim::detail {

PreparedMotion prepareMotion(const MotionClip& clip, const RetargetParams& params,
                             const GroupViews& mappingViews) {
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
    prepared.choice = chooseSketchViews(standing, *prepared.chains);
    for (LimbGroup group : kLimbGroups)
        prepared.views[group] = mappingViews[group] != SketchView::Auto ? mappingViews[group]
                                : params.view != SketchView::Auto       ? params.view
                                                                  : prepared.choice.views[group];
    prepared.root = faceRootForward(standing, *prepared.chains);
    return prepared;
}

Result<RetargetPlan> planPreparedRetarget(const MotionClip& clip, const PreparedMotion& prepared,
                                          const rig::Skeleton& skeleton,
                                          const MotionMapping& mapping,
                                          const RetargetParams& params) {
    auto planned = planRetarget(prepared.standing ? *prepared.standing : clip, skeleton, mapping,
                                params, prepared.views,
                                prepared.chains ? &*prepared.chains : nullptr);
    if (planned && !prepared.root.rotations.empty())
        planned->root = &prepared.root;
    return planned;
}

}  // namespace inkrig::anim::detail
