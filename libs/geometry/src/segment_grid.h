#pragma once

#include <vector>

#include "inkrig/geometry/types.h"

namespace inkrig::geometry {

// Nearest-segment distance queries against closed polylines, through a uniform grid: O(1)
// expected per query for points near the polylines.
class SegmentGrid {
public:
    SegmentGrid(const std::vector<Vec2>& points, const std::vector<int>& loopStart);
    double distance(const Vec2& p) const;

private:
    struct Segment {
        Vec2 a, b;
    };
    int cellIndex(int x, int y) const { return y * m_width + x; }
    std::vector<Segment> m_segments;
    std::vector<int> m_cellStart;  // CSR layout: cell c holds m_cellItems[m_cellStart[c] ..)
    std::vector<int> m_cellItems;
    Vec2 m_origin;
    double m_cellSize = 1.0;
    int m_width = 1, m_height = 1;
};

}  // namespace inkrig::geometry
