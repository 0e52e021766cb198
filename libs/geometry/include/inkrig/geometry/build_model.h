#pragma once

#include <span>
#include <vector>

#include "inkrig/base/error.h"
#include "inkrig/geometry/build_contours.h"
#include "inkrig/geometry/compute_chordal_axis.h"
#include "inkrig/geometry/inflation_params.h"
#include "inkrig/geometry/prune_chordal_axis.h"
#include "inkrig/geometry/surface.h"
#include "inkrig/geometry/triangulate_shape.h"

namespace inkrig::geometry {

/// Every stage's result for one shape, as the rig library and the document need them.
struct ShapeModel {
    Shape shape;
    Triangulation triangulation;
    ChordalAxis chordalAxis;
    PrunedAxis prunedAxis;
    Surface surface;
};

/// Runs the surface stages for one shape: triangulation, chordal axis, pruning, inflation.
Result<ShapeModel> buildShapeModel(Shape shape, const InflationParams& params);

/// The whole outline → surface pipeline.
struct Model {
    std::vector<ShapeModel> shapes;  ///< one per disjoint shape, largest first
    Warnings warnings;
};

/// Runs buildContours() and buildShapeModel() on each shape. Fails with the first error of
/// either, naming the shape when there are several.
Result<Model> buildModel(std::span<const Outline> outlines, const InflationParams& params);

}  // namespace inkrig::geometry
