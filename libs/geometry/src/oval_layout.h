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

}  // namespace inkrig::geometry
