#pragma once

#include <vector>

#include "inkrig/geometry/triangulate_shape.h"

namespace inkrig::geometry {

// Finds the triangle of a Triangulation containing a point, through a uniform grid of
// triangle bounding boxes. Points on edges or just outside (rounding) get the nearest one.
class TriangleLocator {
public:
    explicit TriangleLocator(const Triangulation& triangulation);
    int locate(const Vec2& p) const;

private:
    bool contains(int t, const Vec2& p) const;
    double distance(int t, const Vec2& p) const;
    const Triangulation& m_tri;
    std::vector<int> m_cellStart;
    std::vector<int> m_cellItems;
    Vec2 m_origin;
    double m_cellSize = 1.0;
    int m_width = 1, m_height = 1;
};

}  // namespace inkrig::geometry
