#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace inkrig::geometry {

/// A point on the sketch plane, in sketch units, y up.
using Vec2 = Eigen::Vector2d;
/// A point in model space: the sketch plane is z = 0, the front of the model faces +z.
using Vec3 = Eigen::Vector3d;
/// Three vertex indices, counter-clockwise seen from the front (planar) or outside (surface).
using Tri = std::array<int, 3>;

/// One closed outline as the user gave it: a stroke, a traced image boundary or a polyline
/// from a file. The last point connects back to the first; repeating the first point at the
/// end is allowed.
struct Outline {
    std::vector<Vec2> points;      ///< #P positions on the sketch plane
    std::vector<double> pressure;  ///< empty, or #P pen pressures in [0, 1]
    bool hole = false;             ///< true for an inner outline (a hole in an image or SVG)

    bool operator==(const Outline&) const = default;  ///< to the bit
};

/// Twice the signed area of the triangle a, b, c: positive when counter-clockwise.
inline double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// Twice the signed area of a closed polygon: positive when counter-clockwise.
double signedArea2(const std::vector<Vec2>& polygon);

/// Even-odd point-in-polygon test; a point exactly on an edge may go either way.
bool polygonContains(const std::vector<Vec2>& polygon, const Vec2& p);

}  // namespace inkrig::geometry
