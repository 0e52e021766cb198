#pragma once

#include <vector>

#include "inkrig/geometry/build_model.h"

namespace inkrig::rig {

using geometry::Vec2;
using geometry::Vec3;

/// The pruned chordal axis as a rooted tree (the paper's spine tree).
///
/// Invariants:
/// 1. Every per-node array has one entry per PrunedAxis node; parent[root] == -1.
/// 2. order lists every node once in pre-order from the root; a parent comes before its
///    children, and children are visited in order of their direction around the parent.
/// 3. distance[n] is the arc length from the root along the tree, sketch units.
/// 4. rigid is true exactly when the shape has no junction triangle; the root is then the
///    node farthest from the contour.
struct SpineTree {
    int root = -1;
    bool rigid = false;
    std::vector<int> parent;
    std::vector<std::vector<int>> children;
    std::vector<int> order;
    std::vector<double> distance;
    std::vector<bool> branch;  ///< junction centroid (the paper's branch node)
    std::vector<bool> leaf;    ///< end of a branch: no children

    const Vec2& position(const geometry::PrunedAxis& axis, int node) const {
        return axis.nodes[node].position;
    }
};

/// Roots the pruned axis at the centroid of the largest junction triangle and orders it in
/// pre-order. A shape with holes has cycles in its axis: the tree keeps the first path found
/// to each node. Cannot fail (a pruned axis always has at least one node).
SpineTree buildSpineTree(const geometry::ShapeModel& shape);

}  // namespace inkrig::rig
