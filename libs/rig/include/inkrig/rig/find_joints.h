#pragma once

#include <numbers>
#include <vector>

#include "inkrig/rig/build_spine_tree.h"
#include "inkrig/rig/skeleton.h"

namespace inkrig::rig {

/// Parameters of the automatic joint placement, with the defaults `inkrig rig` uses.
struct JointParams {
    /// Scales the paper's test: circumcircles are shrunk by this factor before the overlap
    /// test, so values above 1 find more joints and values below 1 fewer. 1 is the paper's
    /// rule exactly. In (0, 10].
    double sensitivity = 1.0;
    /// A limb joint is removed when its part reaches less than this × its own half-width
    /// beyond its branch node's circumcircle (the paper's "extra joints": a bump on a lamp
    /// shade, a stub on an egg). 0 keeps every part that sticks out at all; a negative value
    /// keeps every part (the paper's rule, together with sensitivity 1 and no chains).
    double minPartSize = 1.0;
    /// Joints along long unbranched parts (tails, trunks, snakes) and at strong bends in them.
    bool chains = true;
    /// A part of a limb (or of a rigid shape) gets a chain when it is longer than this × its
    /// width: a leg gets a knee, a tail or a snake a row of joints.
    double chainAspect = 4.0;
    /// Chain joints are about this × the part's width apart.
    double chainSpacing = 3.0;
    /// A turn sharper than this within one width of a part is a bend that gets a joint, radians.
    double bendAngle = 50.0 * std::numbers::pi / 180.0;
    /// A mirror-symmetric drawing (findMirrorAxis()) gets a mirror-symmetric skeleton: mirrored
    /// limbs get the same joints at mirrored places, of the same types
    /// (symmetriseJointSites(), symmetriseJointTypes()).
    bool symmetric = true;

    bool operator==(const JointParams&) const = default;
};

/// The paper's rule exactly: sensitivity 1, every branch kept, no chains.
inline JointParams paperJointRule() {
    JointParams params;
    params.minPartSize = -1.0;
    params.chains = false;
    params.symmetric = false;
    return params;
}

/// Where a joint goes and why; findJoints() returns these in spine-tree pre-order.
struct JointSite {
    int node = -1;
    JointOrigin origin = JointOrigin::Root;
};

/// The paper's joint rule and its extensions, on one shape:
/// 1. the root sits at the spine tree's root;
/// 2. a branch from a branch node to a leaf gets a joint on the branch node's junction edge;
///    a branch between two branch nodes gets one there when their circumcircles (shrunk by
///    the sensitivity) are disjoint;
/// 3. such a joint is dropped when its part barely reaches beyond the body (minPartSize);
/// 4. where the spine leaves the outline it started in for another separately drawn outline,
///    a connection joint;
/// 5. long unbranched parts get chain joints, at strong bends first, then evenly;
/// 6. joints closer than half the local width to a more important one are dropped.
/// Cannot fail; a shape with no joint besides the root is rigid.
std::vector<JointSite> findJoints(const geometry::ShapeModel& shape, const SpineTree& tree,
                                  const JointParams& params);

}  // namespace inkrig::rig
