#include "triangle_locator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "polyline.h"

namespace inkrig::geometry {

TriangleLocator::TriangleLocator(const Triangulation& tri) : m_tri(tri) {
    Eigen::AlignedBox2d box;
    for (const Vec2& p : tri.points) box.extend(p);
    const double cells = std::max<double>(tri.triangles.size(), 1.0);
    m_cellSize = std::max(std::sqrt(box.volume() / cells), box.sizes().maxCoeff() / 2048.0);
    if (!(m_cellSize > 0.0)) m_cellSize = 1.0;
    m_origin = box.min();
    m_width = std::max(1, static_cast<int>(std::ceil(box.sizes().x() / m_cellSize)) + 1);
    m_height = std::max(1, static_cast<int>(std::ceil(box.sizes().y() / m_cellSize)) + 1);

    auto forCells = [&](int t, auto&& f) {
        Eigen::AlignedBox2d b;
        for (int v : tri.triangles[t]) b.extend(tri.points[v]);
        const int x0 = static_cast<int>((b.min().x() - m_origin.x()) / m_cellSize);
        const int x1 = static_cast<int>((b.max().x() - m_origin.x()) / m_cellSize);
        const int y0 = static_cast<int>((b.min().y() - m_origin.y()) / m_cellSize);
        const int y1 = static_cast<int>((b.max().y() - m_origin.y()) / m_cellSize);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) f(y * m_width + x);
    };
    m_cellStart.assign(m_width * m_height + 1, 0);
    for (int t = 0; t < static_cast<int>(tri.triangles.size()); ++t)
        forCells(t, [&](int c) { ++m_cellStart[c + 1]; });
    for (size_t c = 1; c < m_cellStart.size(); ++c) m_cellStart[c] += m_cellStart[c - 1];
    m_cellItems.resize(m_cellStart.back());
    std::vector<int> fill(m_cellStart.begin(), m_cellStart.end() - 1);
    for (int t = 0; t < static_cast<int>(tri.triangles.size()); ++t)
        forCells(t, [&](int c) { m_cellItems[fill[c]++] = t; });
}

bool TriangleLocator::contains(int t, const Vec2& p) const {
    const Tri& c = m_tri.triangles[t];
    for (int k = 0; k < 3; ++k) {
        const Vec2& a = m_tri.points[c[k]];
        const Vec2& b = m_tri.points[c[(k + 1) % 3]];
        if ((b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x()) < 0.0) return false;
    }
    return true;
}

double TriangleLocator::distance(int t, const Vec2& p) const {
    const Tri& c = m_tri.triangles[t];
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k)
        best = std::min(best, distanceToSegment(m_tri.points[c[k]], m_tri.points[c[(k + 1) % 3]], p));
    return best;
}

int TriangleLocator::locate(const Vec2& p) const {
    const int cx = std::clamp(static_cast<int>((p.x() - m_origin.x()) / m_cellSize), 0, m_width - 1);
    const int cy = std::clamp(static_cast<int>((p.y() - m_origin.y()) / m_cellSize), 0, m_height - 1);
    const int cell = cy * m_width + cx;
    for (int k = m_cellStart[cell]; k < m_cellStart[cell + 1]; ++k)
        if (contains(m_cellItems[k], p)) return m_cellItems[k];
    // Rounding can leave a point on an edge just outside every triangle: take the nearest one
    // in the neighbourhood.
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, m_height - 1); ++y) {
        for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, m_width - 1); ++x) {
            const int c = y * m_width + x;
            for (int k = m_cellStart[c]; k < m_cellStart[c + 1]; ++k) {
                const double d = distance(m_cellItems[k], p);
                if (d < bestDistance) {
                    bestDistance = d;
                    best = m_cellItems[k];
                }
            }
        }
    }
    return best;
}

}  // namespace inkrig::geometry
