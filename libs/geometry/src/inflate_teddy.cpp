#include "inkrig/geometry/inflate_teddy.h"

#include <cmath>

#include "lift_height_field.h"
#include "oval_layout.h"

namespace inkrig::geometry {

Result<Surface> inflateTeddy(const Triangulation& tri, const PrunedAxis& axis,
                             const InflationParams& params) {
    OvalLayout layout = buildOvalLayout(tri, axis, params.rings);
    const int P = static_cast<int>(tri.points.size());
    HeightField field;
    field.heights.assign(layout.points.size(), 0.0);
    for (size_t n = 0; n < axis.nodes.size(); ++n)
        field.heights[P + n] = params.amount * axis.radius[n];
    for (const OvalLayout::Ray& ray : layout.rays) {
        const double top = field.heights[ray.node];
        for (int k = 1; k < layout.rings; ++k) {
            const double t = layout.rayParameter[k];  // sin θ: the oval's height is cos θ
            field.heights[ray.first + k - 1] = top * std::sqrt(std::max(0.0, 1.0 - t * t));
        }
    }
    field.points = std::move(layout.points);
    field.origins = std::move(layout.origins);
    field.triangles = std::move(layout.triangles);
    return liftHeightField(field, tri);
}

}  // namespace inkrig::geometry
