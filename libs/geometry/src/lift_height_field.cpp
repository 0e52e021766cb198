#include "lift_height_field.h"


namespace inkrig::geometry {

std::vector<Vec3> vertexNormals(const std::vector<Vec3>& positions, const std::vector<Tri>& triangles) {
    std::vector<Vec3> normals(positions.size(), Vec3::Zero());
    for (const Tri& t : triangles) {
        const Vec3 n = (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]);
        for (int v : t) normals[v] += n;
    }
    for (Vec3& n : normals) {
        const double length = n.norm();
        n = length > 0.0 ? Vec3(n / length) : Vec3::UnitZ();
    }
    return normals;
}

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
    for (const Tri& t : field.triangles) surface.triangles.push_back(t);
    for (const Tri& t : field.triangles) surface.triangles.push_back({backOf(t[0]), backOf(t[2]), backOf(t[1])});

    for (const Tri& t : surface.triangles)
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
            return fail(ErrorCode::SurfaceFailed, "the surface has a triangle with a repeated corner");
    surface.normals = vertexNormals(surface.positions, surface.triangles);
    return surface;
}

}  // namespace inkrig::geometry
