#pragma once

#include <vector>

#include "inkrig/geometry/build_model.h"
#include "inkrig/rig/build_skeleton.h"
#include "inkrig/rig/build_spine_tree.h"
#include "inkrig/rig/find_joints.h"

namespace inkrig::rig {

/// Whether a shape is mirror-symmetric about a vertical line, as findMirrorAxis() measured it.
struct MirrorAxis {
    bool symmetric = false;
    double x = 0.0;          ///< the line x = this, sketch units
    double meanError = 0.0;  ///< mean distance of the mirrored outline from the outline, as a
                             ///< fraction of the shape's bounding-box diagonal
    double maxError = 0.0;   ///< the largest such distance, same units
                             ///< (both infinite where every line is off by more than the mean
                             ///< tolerance, which is not measured further)
};

/// Symmetric within these (fractions of the bounding-box diagonal): a hand-drawn doll is a
/// little lopsided, a duck's head on one side is not.
inline constexpr double kMirrorMeanTolerance = 0.02;
inline constexpr double kMirrorMaxTolerance = 0.10;

/// The vertical line the shape's outer outline is most nearly mirror-symmetric about (searched
/// within 5% of the width either side of the outline's centroid), and whether it is within the
/// tolerances above. Drawings are drawn upright, so tilted axes are not looked for.
MirrorAxis findMirrorAxis(const geometry::Shape& shape);

/// For a mirror-symmetric shape, the joint sites with mirrored limbs made alike: limbs whose tips
/// mirror each other (within 6% of the diagonal) are paired, and each joint of one that has no
/// joint at its mirrored place on the other (within half the part's width) gets one there, at
/// the axis node nearest that place, with the same origin. Returns the sites in spine-tree
/// pre-order; an asymmetric shape's sites unchanged. `types` builds the trial skeleton the limbs
/// are read from; `axis` is findMirrorAxis() of the shape.
std::vector<JointSite> symmetriseJointSites(const geometry::ShapeModel& shape,
                                            const MirrorAxis& axis, const SpineTree& tree,
                                            std::vector<JointSite> sites,
                                            const JointTypeParams& types);

/// For a mirror-symmetric shape, each joint mirroring another (within half the part's width)
/// takes the same type and limits: those of the one on the viewer's left.
void symmetriseJointTypes(const geometry::ShapeModel& shape, const MirrorAxis& axis,
                          Skeleton& skeleton);

}  // namespace inkrig::rig
