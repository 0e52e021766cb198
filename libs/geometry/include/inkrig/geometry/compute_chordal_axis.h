#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "inkrig/geometry/triangulate_shape.h"

namespace inkrig::geometry {

enum class AxisNodeKind : std::uint8_t {
    EdgeMidpoint,      ///< midpoint of an internal edge
    JunctionCentroid,  ///< centroid of a junction triangle
};

struct AxisNode {
    Vec2 position;  ///< sketch plane
    AxisNodeKind kind = AxisNodeKind::EdgeMidpoint;
    int triangle = -1;  ///< the junction triangle, or a triangle the midpoint's edge bounds
    int edge = -1;      ///< for a midpoint: the edge index k in `triangle`; -1 for a centroid
};

struct Circle {
    Vec2 center;
    double radius = 0.0;
};

/// A junction triangle with what the joint rule needs.
struct JunctionTriangle {
    int triangle = -1;  ///< index in the Triangulation
    int node = -1;      ///< its centroid node
    Circle circumcircle;
    double area = 0.0;
};

/// The chordal axis: midpoints of internal edges joined across sleeves, and junction
/// centroids joined to their three edge midpoints (before pruning).
///
/// Invariants:
/// 1. edgeNode[t][k] is the node on edge k of triangle t, or -1 for a contour edge; the two
///    triangles sharing an edge name the same node.
/// 2. centroidNode[t] is the centroid node of a junction triangle t, -1 otherwise.
/// 3. edges join nodes of one triangle; the graph is a forest (a tree per hole-free shape).
struct ChordalAxis {
    std::vector<AxisNode> nodes;
    std::vector<std::array<int, 2>> edges;
    std::vector<JunctionTriangle> junctions;   ///< in triangle order
    std::vector<std::array<int, 3>> edgeNode;  ///< #T
    std::vector<int> centroidNode;             ///< #T
};

Circle circumcircle(const Vec2& a, const Vec2& b, const Vec2& c);

/// Builds the chordal axis of a classified triangulation. Cannot fail.
ChordalAxis computeChordalAxis(const Triangulation& triangulation);

}  // namespace inkrig::geometry
