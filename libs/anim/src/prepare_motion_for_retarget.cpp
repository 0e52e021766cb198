#include "inkrig/anim/face_motion_forward.h"
#include "inkrig/anim/rebase_on_standing_frame.h"
#include "inkrig/anim/retarget_motion.h"

namespace inkrig::anim {

std::optional<MotionClip> prepareMotionForRetarget(const MotionClip& clip,
                                                   const RetargetParams& params) {
    std::optional<MotionClip> prepared = rebaseOnStandingFrame(clip);
    if (params.plane != RetargetPlane::Sketch)
        return prepared;
    const MotionClip& standing = prepared ? *prepared : clip;
    auto chains = findMotionChains(standing);
    if (!chains)
        return prepared;  // retargetMotion() reports why
    return faceMotionForward(standing, *chains);
}

}  // namespace inkrig::anim
