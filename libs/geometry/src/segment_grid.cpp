#include "segment_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "polyline.h"

namespace inkrig::geometry {

SegmentGrid::SegmentGrid(const std::vector<Vec2>& points, const std::vector<int>& loopStart) {
    Eigen::AlignedBox2d box;
    double length = 0.0;
    for (size_t l = 0; l + 1 < loopStart.size(); ++l) {
        for (int i = loopStart[l]; i < loopStart[l + 1]; ++i) {
            const int j = i + 1 < loopStart[l + 1] ? i + 1 : loopStart[l];
            m_segments.push_back({points[i], points[j]});
            box.extend(points[i]);
            length += (points[j] - points[i]).norm();
        }
    }
    const double n = static_cast<double>(std::max<size_t>(m_segments.size(), 1));
    // About as many cells as segments over the whole box: a query from deep inside the shape
    // then looks at a few rings of cells, not at (depth / spacing)² of them.
    m_cellSize = std::max({2.0 * length / n, std::sqrt(box.volume() / n), box.sizes().maxCoeff() / 1024.0});
    if (!(m_cellSize > 0.0)) m_cellSize = 1.0;
    m_origin = box.min();
    m_width = std::max(1, static_cast<int>(std::ceil(box.sizes().x() / m_cellSize)) + 1);
    m_height = std::max(1, static_cast<int>(std::ceil(box.sizes().y() / m_cellSize)) + 1);

    auto cellRange = [&](const Segment& s, int& x0, int& x1, int& y0, int& y1) {
        x0 = static_cast<int>((std::min(s.a.x(), s.b.x()) - m_origin.x()) / m_cellSize);
        x1 = static_cast<int>((std::max(s.a.x(), s.b.x()) - m_origin.x()) / m_cellSize);
        y0 = static_cast<int>((std::min(s.a.y(), s.b.y()) - m_origin.y()) / m_cellSize);
        y1 = static_cast<int>((std::max(s.a.y(), s.b.y()) - m_origin.y()) / m_cellSize);
    };
    m_cellStart.assign(m_width * m_height + 1, 0);
    for (const Segment& s : m_segments) {
        int x0, x1, y0, y1;
        cellRange(s, x0, x1, y0, y1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) ++m_cellStart[cellIndex(x, y) + 1];
    }
    for (size_t c = 1; c < m_cellStart.size(); ++c) m_cellStart[c] += m_cellStart[c - 1];
    m_cellItems.resize(m_cellStart.back());
    std::vector<int> fill(m_cellStart.begin(), m_cellStart.end() - 1);
    for (int i = 0; i < static_cast<int>(m_segments.size()); ++i) {
        int x0, x1, y0, y1;
        cellRange(m_segments[i], x0, x1, y0, y1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) m_cellItems[fill[cellIndex(x, y)]++] = i;
    }
}

double SegmentGrid::distance(const Vec2& p) const {
    const int cx = std::clamp(static_cast<int>((p.x() - m_origin.x()) / m_cellSize), 0, m_width - 1);
    const int cy = std::clamp(static_cast<int>((p.y() - m_origin.y()) / m_cellSize), 0, m_height - 1);
    double best = std::numeric_limits<double>::infinity();
    auto visit = [&](int x, int y) {
        if (x < 0 || y < 0 || x >= m_width || y >= m_height) return;
        const int c = cellIndex(x, y);
        for (int k = m_cellStart[c]; k < m_cellStart[c + 1]; ++k) {
            const Segment& s = m_segments[m_cellItems[k]];
            best = std::min(best, distanceToSegment(s.a, s.b, p));
        }
    };
    const int maxRing = std::max(m_width, m_height);
    for (int r = 0; r <= maxRing; ++r) {
        if (r == 0) {
            visit(cx, cy);
        } else {
            for (int x = cx - r; x <= cx + r; ++x) {
                visit(x, cy - r);
                visit(x, cy + r);
            }
            for (int y = cy - r + 1; y <= cy + r - 1; ++y) {
                visit(cx - r, y);
                visit(cx + r, y);
            }
        }
        // Every segment not yet seen lies in a ring beyond r, at least r cells away.
        if (best <= r * m_cellSize) break;
    }
    return best;
}

}  // namespace inkrig::geometry
