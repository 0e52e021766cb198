#include "lift_height_field.h"

namespace inkrig::geometry {

Result<Surface> liftHeightField(const HeightField& field, const Triangulation& tri) {
    const int rim = static_cast<int>(tri.points.size());
    const int front = static_cast<int>(field.points.size());
    Surface surface;
    surface.positions.reserve(2 * front - rim);
    surface.origins.reserve(2 * front - rim);

    for (int v = 0; v < front; ++v) {
        const Vec2& p = field.points[v];
        surface.positions.emplace_back(p.x(), p.y(), v < rim ? 0.0 : field.heights[v]);
        surface.origins.push_back(field.origins[v]);
    }
    for (int v = rim; v < front; ++v) {
        const Vec3& p = surface.positions[v];
        surface.positions.emplace_back(p.x(), p.y(), -p.z());
        VertexOrigin origin = surface.origins[v];
        origin.back = true;
        surface.origins.push_back(origin);
    }
    auto backOf = [&](int v) { return v < rim ? v : v + front - rim; };
    surface.triangles.reserve(2 * field.triangles.size());
    for (const Tri& t : field.triangles)
        surface.triangles.push_back(t);
    for (const Tri& t : field.triangles)
        surface.triangles.push_back({backOf(t[0]), backOf(t[2]), backOf(t[1])});

    // Area-weighted normals. The back mirrors the front, so only the front is summed: a back
    // vertex takes its front twin's normal with z negated, and on the rim, where front and
    // back triangles meet, the z parts cancel and the normal lies in the sketch plane.
    std::vector<Vec3> sum(front, Vec3::Zero());
    for (const Tri& t : field.triangles) {
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
            return fail(ErrorCode::SurfaceFailed,
                        "the surface has a triangle with a repeated corner");
        const Vec3 n = (surface.positions[t[1]] - surface.positions[t[0]])
                           .cross(surface.positions[t[2]] - surface.positions[t[0]]);
        for (int v : t)
            sum[v] += n;
    }
    auto unit = [](const Vec3& n) {
        return n.squaredNorm() > 0.0 ? Vec3(n.normalized()) : Vec3::UnitZ();
    };
    surface.normals.resize(surface.positions.size());
    for (int v = 0; v < front; ++v)
        surface.normals[v] = unit(v < rim ? Vec3(sum[v].x(), sum[v].y(), 0.0) : sum[v]);
    for (int v = rim; v < front; ++v) {
        const Vec3& n = surface.normals[v];
        surface.normals[v + front - rim] = Vec3(n.x(), n.y(), -n.z());
    }
    return surface;
}

}  // namespace inkrig::geometry
