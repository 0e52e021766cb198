#pragma once

#include <string>
#include <vector>

#include "inkrig/geometry/build_model.h"

namespace inkrig::test {

/// Everything the geometry issue promises about one shape's surface.
struct InvariantReport {
    std::string problem;            ///< empty when every invariant holds
    double silhouetteDistance = 0;  ///< Hausdorff distance, silhouette ↔ contour, sketch units
    double inputDistance = 0;       ///< largest distance of a contour sample from its input outline
    double diagonal = 0;            ///< bounding-box diagonal of the contour
    bool ok() const { return problem.empty(); }
};

/// Checks: checkSurface() finds nothing; OpenMesh accepts every face and finds the mesh
/// closed and manifold; the silhouette (edges between front- and back-facing triangles,
/// projected on the sketch plane) is within 1% of the diagonal of the contour and the other
/// way round; every vertex projects inside the contour; contour samples stay within 1% of the
/// input outlines.
InvariantReport checkShapeInvariants(const geometry::ShapeModel& model);

/// True if OpenMesh builds the surface without a complex edge or vertex, and it is closed.
bool openMeshAccepts(const geometry::Surface& surface, std::string* problem = nullptr);

}  // namespace inkrig::test
