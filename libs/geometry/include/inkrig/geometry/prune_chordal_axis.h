#pragma once

#include <array>
#include <vector>

#include "inkrig/geometry/compute_chordal_axis.h"

namespace inkrig::geometry {

/// A branch of the chordal axis that pruning removed: the triangles merged from a terminal
/// triangle inward, re-triangulated as a fan.
struct PrunedBranch {
    std::vector<int> triangles;  ///< CDT triangles, the terminal triangle first
    int node = -1;               ///< the PrunedAxis node the fan is centred on
    int junction = -1;           ///< the junction triangle it was merged into, or -1
};

/// The chordal axis after Teddy's pruning, and the shape re-triangulated around it.
///
/// Invariants:
/// 1. nodes, chordalNode, radius and mergedBranches have one entry per node.
/// 2. Every junction centroid of the chordal axis survives (pruning never removes one).
/// 3. edges join surviving nodes; a shape without holes gives a tree (or a single node).
/// 4. spineTriangles are counter-clockwise with positive area; vertex v < #P is contour sample
///    v, vertex v ≥ #P is node v − #P; every triangle has one or two node corners and they
///    tile the shape exactly.
/// 5. spineTriangleSource has one CDT triangle per spine triangle: the one owning its contour
///    edge, or containing it.
struct PrunedAxis {
    std::vector<AxisNode> nodes;
    std::vector<int> chordalNode;     ///< index into ChordalAxis::nodes
    std::vector<double> radius;       ///< distance to the nearest contour sample, sketch units
    std::vector<int> mergedBranches;  ///< pruned branches merged into this node's fan
    std::vector<std::array<int, 2>> edges;
    std::vector<PrunedBranch> branches;
    std::vector<Tri> spineTriangles;
    std::vector<int> spineTriangleSource;

    /// Number of edges at each node.
    std::vector<int> degrees() const;
};

/// Teddy's pruning: from each terminal triangle, merges inward while every vertex of the
/// merged region lies inside the circle on the current internal edge, and fans the region
/// from that edge's midpoint; a region that reaches a junction is fanned from the junction's
/// centroid (at most two branches per junction, so a junction is never removed). A fan that
/// would fold over is shortened until it is valid. With prune = false, every terminal triangle
/// is its own branch. Cannot fail.
PrunedAxis pruneChordalAxis(const Triangulation& triangulation, const ChordalAxis& axis,
                            bool prune);

}  // namespace inkrig::geometry
