#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "inkrig/geometry/types.h"

namespace inkrig::geometry {

/// Where a surface vertex comes from in the flat pipeline.
enum class VertexSource : std::uint8_t {
    ContourSample,  ///< a contour sample, on the rim (z = 0), shared by front and back
    AxisNode,       ///< an elevated node of the pruned chordal axis (Teddy mode)
    CrossSection,   ///< a sample of the cross-section from an axis node to a contour sample
    /// the midpoint of a long inner edge, or of a short one's two ends merged (smooth mode),
    /// bound by its axisNode
    Refinement,
};

/// The triangulation element a vertex comes from: a contour sample, an axis node, or the
/// cross-section (the ray) joining the two.
struct VertexOrigin {
    VertexSource source = VertexSource::ContourSample;
    int contourPoint = -1;  ///< ContourSample, CrossSection: the Triangulation point
    int axisNode = -1;      ///< AxisNode, CrossSection, Refinement: the PrunedAxis node
    bool back = false;      ///< on the back half (z < 0)
};

/// A closed triangle mesh in model space (sketch plane z = 0, front +z).
///
/// Invariants (checkSurface() tests them):
/// 1. positions, normals and origins have one entry per vertex.
/// 2. Triangles index valid vertices, are counter-clockwise seen from outside, none is
///    degenerate or repeated.
/// 3. Every edge has exactly two triangles, using it in opposite directions; the triangles
///    around every vertex form one fan (closed, 2-manifold, consistently oriented).
/// 4. The enclosed volume is positive (outward orientation); normals have unit length.
struct Surface {
    std::vector<Vec3> positions;
    std::vector<Tri> triangles;
    std::vector<Vec3> normals;
    std::vector<VertexOrigin> origins;
};

/// What checkSurface() found.
struct SurfaceCheck {
    bool closed = false;    ///< every edge has two triangles
    bool manifold = false;  ///< edges and vertices are 2-manifold
    bool oriented = false;  ///< neighbours agree on orientation and the volume is positive
    int degenerateTriangles = 0;
    int duplicateTriangles = 0;
    int components = 0;  ///< connected pieces
    double volume = 0.0;
    std::string problem;  ///< the first problem found, empty when all is well

    bool ok() const { return problem.empty(); }
};

/// Tests every invariant of Surface. Degenerate means an area below 1e-12 of the squared
/// bounding-box diagonal.
SurfaceCheck checkSurface(const Surface& surface);

}  // namespace inkrig::geometry
