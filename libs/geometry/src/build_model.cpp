#include "inkrig/geometry/build_model.h"

#include "inkrig/base/progress.h"
#include "inkrig/geometry/inflate_smooth.h"
#include "inkrig/geometry/inflate_teddy.h"

namespace inkrig::geometry {

Result<ShapeModel> buildShapeModel(Shape shape, const InflationParams& params) {
    ShapeModel model;
    model.shape = std::move(shape);
    auto triangulation = triangulateShape(model.shape);
    if (!triangulation)
        return std::unexpected(triangulation.error());
    model.triangulation = std::move(*triangulation);
    model.chordalAxis = computeChordalAxis(model.triangulation);
    model.prunedAxis = pruneChordalAxis(model.triangulation, model.chordalAxis, params.prune);
    auto surface = params.mode == InflationMode::Teddy
                       ? inflateTeddy(model.triangulation, model.prunedAxis, params)
                       : inflateSmooth(model.triangulation, model.prunedAxis, params);
    if (!surface)
        return std::unexpected(surface.error());
    model.surface = std::move(*surface);
    return model;
}

Result<Model> buildModel(std::span<const Outline> outlines, const InflationParams& params) {
    auto contours = buildContours(outlines, params);
    if (!contours)
        return std::unexpected(contours.error());
    Model model;
    model.warnings = std::move(contours->warnings);
    const size_t count = contours->shapes.size();
    reportProgress("meshing", 0, count);
    for (size_t i = 0; i < count; ++i) {
        auto shape = buildShapeModel(std::move(contours->shapes[i]), params);
        if (!shape) {
            Error error = shape.error();
            if (count > 1)
                error.message = "shape " + std::to_string(i + 1) + ": " + error.message;
            return std::unexpected(std::move(error));
        }
        model.shapes.push_back(std::move(*shape));
        reportProgress("meshing", i + 1, count);
    }
    return model;
}

}  // namespace inkrig::geometry
