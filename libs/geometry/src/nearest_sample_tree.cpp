#include "nearest_sample_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace inkrig::geometry {

NearestSampleTree::NearestSampleTree(const std::vector<Vec2>& points) : m_points(points) {
    build(0, static_cast<int>(m_points.size()), 0);
}

void NearestSampleTree::build(int begin, int end, int depth) {
    if (end - begin <= 1)
        return;
    const int axis = depth % 2;
    const int middle = (begin + end) / 2;
    std::nth_element(m_points.begin() + begin, m_points.begin() + middle, m_points.begin() + end,
                     [axis](const Vec2& a, const Vec2& b) { return a[axis] < b[axis]; });
    build(begin, middle, depth + 1);
    build(middle + 1, end, depth + 1);
}

void NearestSampleTree::search(int begin, int end, int depth, const Vec2& p, double& best2) const {
    if (begin >= end)
        return;
    const int middle = (begin + end) / 2;
    const Vec2& q = m_points[middle];
    best2 = std::min(best2, (q - p).squaredNorm());
    const int axis = depth % 2;
    const double offset = p[axis] - q[axis];
    // The side of the split the point is on first; the other only if the split is nearer
    // than the best so far.
    if (offset < 0.0) {
        search(begin, middle, depth + 1, p, best2);
        if (offset * offset < best2)
            search(middle + 1, end, depth + 1, p, best2);
    } else {
        search(middle + 1, end, depth + 1, p, best2);
        if (offset * offset < best2)
            search(begin, middle, depth + 1, p, best2);
    }
}

double NearestSampleTree::distance(const Vec2& p, double upperBound) const {
    double best2 = upperBound * upperBound;
    search(0, static_cast<int>(m_points.size()), 0, p, best2);
    return std::sqrt(best2);
}

}  // namespace inkrig::geometry
