#pragma once

#include <cstddef>
#include <vector>

#include "inkrig/anim/clip.h"
#include "inkrig/geometry/surface.h"
#include "inkrig/rig/build_rig.h"

namespace inkrig::anim {

/// Parameters of measureInterpenetration().
struct InterpenetrationParams {
    /// Measure every this many frames of the clip (at its frame rate), ≥ 1.
    size_t frameStride = 1;
    /// A vertex is inside when its generalized winding number with respect to the whole skinned
    /// surface is above this (a point on the surface reads 0.5, one inside another part 1.5).
    double insideAbove = 0.75;
    /// Vertices this many limb radii from their own limb's joints, where skin folds into
    /// itself, are left out.
    double jointRadii = 1.5;
};

/// How much of the limbs ends up inside the body (or another limb) as the clip plays.
struct Interpenetration {
    std::vector<double> times;   ///< seconds, one per measured frame
    std::vector<double> inside;  ///< share of the limb vertices inside, one per measured frame
    size_t limbVertices = 0;     ///< vertices counted (limb vertices away from their joints)
    double worst = 0.0;          ///< the largest share
    double worstTime = 0.0;
    double mean = 0.0;
    /// Per limb (findCharacterLimbs() order): the largest share of its own counted vertices
    /// inside, over the frames.
    std::vector<double> limbWorst;
    std::vector<double> limbWorstTime;  ///< per limb: when it is (seconds; 0 if never inside)
};

/// Skins the surface frame by frame with the clip (linear blend skinning, as exported) and
/// counts the vertices of the limbs (those whose largest weight is a joint of a limb,
/// findCharacterLimbs()) that lie inside the skinned surface: their generalized winding number
/// (Jacobson et al.), evaluated fast (Barill et al.: a bounding-volume tree with far clusters
/// as dipoles), is above InterpenetrationParams::insideAbove. Vertices within
/// InterpenetrationParams::jointRadii radii of a joint of their own limb are left out.
///
/// Fails with InvalidParameter when the clip does not fit the skeleton, the weights do not
/// fit the surface, or a parameter is out of range.
Result<Interpenetration> measureInterpenetration(const geometry::Surface& surface,
                                                 const rig::ShapeRig& rig, const Clip& clip,
                                                 const InterpenetrationParams& params = {});

}  // namespace inkrig::anim
