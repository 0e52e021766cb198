#pragma once

#include <vector>

#include "inkrig/geometry/prune_chordal_axis.h"
#include "inkrig/geometry/surface.h"

namespace inkrig::geometry {

// The flat layout both inflations share: every edge from an axis node to a contour sample
// (a "ray") is sampled at sin θ_k, θ_k = k·90°/rings, so samples crowd towards the rim where
// a round cross-section is steep.
//
// Vertices: [0, #P) contour samples, [#P, #P + #N) axis nodes, then rings − 1 samples per ray.
struct OvalLayout {
    struct Ray {
        int node = -1;     // vertex id of the axis node (#P + node)
        int contour = -1;  // vertex id of the contour sample
        int first = -1;    // vertex id of the sample at k = 1; k runs to rings − 1
    };
    std::vector<Vec2> points;
    std::vector<VertexOrigin> origins;
    std::vector<Tri> triangles;  // counter-clockwise, tiling the shape
    std::vector<Ray> rays;
    std::vector<double> rayParameter;  // #rings + 1: sin θ_k, from 0 (node) to 1 (contour)
    int rings = 0;
};

OvalLayout buildOvalLayout(const Triangulation& triangulation, const PrunedAxis& axis, int rings);

// Splits every interior edge of the layout longer than `longest` that borders a triangle of
// more than `largest` area at its midpoint, longest first, until none is left (each split
// halves the edge and both triangles on it, so the layout stays conforming). A long edge
// between two small triangles is a sliver's, near a node where rays fan out, and splitting it
// only makes more slivers. Edges between two contour samples are left alone: on the contour
// they are its spacing; across the shape they are chords, with no height to start from. A
// new point's `values` entry is the mean of its edge's ends, and it takes the origin of an
// end with an axis node (the node that binds it to the spine). The rays keep their samples;
// the new points belong to none of them. At most half as many points are added as the layout
// had; O(n log n) in the points added.
//
// Junctions and wide parts (a torso, the middle of a star) have rays several times longer
// than the contour's spacing, and few of them: an edge there can be as long as a limb is
// wide, and skin weights cannot fade smoothly across it.
void splitLongEdges(OvalLayout& layout, std::vector<double>& values, double longest,
                    double largest);

// Merges the two ends of every inner edge shorter than `shortest` whose ends are both
// cross-section or refinement points into its midpoint (their `values` averaged), shortest
// first, where the surface stays a disc around it and no triangle turns over in the plane.
// The merged point is a refinement point (on neither ray), with the first end's origin.
// Two rays that leave one contour sample for two nodes run side by side at first, and their
// samples make needles: a short edge between two long ones. The contour samples and the
// axis nodes stay, and the points keep their order; `rays` is cleared (its samples are gone).
void collapseShortEdges(OvalLayout& layout, std::vector<double>& values, double shortest);

// Flips each inner edge of the layout, lifted to `heights`, that borders a needle or a flat
// triangle (its height under a tenth of its longest side) and is not Delaunay on the surface
// (its two opposite angles sum to more than π), where the flip makes the worse of the two
// triangles better, the surface turns by less than 15° across the edge and the two triangles
// form a convex quad in the plane. Rays that converge on a contour sample or fan out from a
// node leave such triangles, a fifth to a third of a figure's before collapseShortEdges();
// they bend badly under skinning (a weight change of a hundredth turns one over) and make
// the Laplacian's weights negative. Other edges keep their diagonal (along a limb's regular
// strips the choice is the shading's), and so do edges between two contour samples.
void flipToDelaunay(const std::vector<Vec2>& points, const std::vector<double>& heights,
                    const std::vector<VertexOrigin>& origins, std::vector<Tri>& tris);

}  // namespace inkrig::geometry
