#include "inkrig/geometry/nearest_sample_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace inkrig::geometry {

NearestSampleTree::NearestSampleTree(const std::vector<Vec2>& points,
                                     const std::vector<int>& labels)
    : m_points(points) {
    std::vector<int> order(points.size());
    std::iota(order.begin(), order.end(), 0);
    build(order, 0, static_cast<int>(order.size()), 0);
    m_labels.resize(order.size());
    for (size_t i = 0; i < order.size(); ++i) {
        m_points[i] = points[order[i]];
        m_labels[i] = labels.empty() ? order[i] : labels[order[i]];
    }
    m_boxes.resize(m_points.size());
    fitBoxes(0, static_cast<int>(m_points.size()));
}

Eigen::AlignedBox2d NearestSampleTree::fitBoxes(int begin, int end) {
    if (begin >= end)
        return {};
    const int middle = (begin + end) / 2;
    Eigen::AlignedBox2d box(m_points[size_t(middle)]);
    if (end - begin <= kLeaf) {
        for (int i = begin; i < end; ++i)
            box.extend(m_points[size_t(i)]);
    } else {
        box.extend(fitBoxes(begin, middle));
        box.extend(fitBoxes(middle + 1, end));
    }
    m_boxes[size_t(middle)] = box;
    return box;
}

void NearestSampleTree::build(std::vector<int>& order, int begin, int end, int depth) const {
    if (end - begin <= kLeaf)
        return;
    const int axis = depth % 2;
    const int middle = (begin + end) / 2;
    std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
                     [&](int a, int b) { return m_points[a][axis] < m_points[b][axis]; });
    build(order, begin, middle, depth + 1);
    build(order, middle + 1, end, depth + 1);
}

void NearestSampleTree::search(int begin, int end, int depth, const Vec2& p, double& best2,
                               int& best) const {
    if (begin >= end)
        return;
    const int middle = (begin + end) / 2;
    // A subtree's points all lie in its box: none can beat the best when the box is no nearer.
    // (The split lines alone bound one axis only, and a query far from the samples, such as a
    // point mirrored off a long spike, then visits most of the tree.)
    if (m_boxes[size_t(middle)].squaredExteriorDistance(p) >= best2)
        return;
    if (end - begin <= kLeaf) {
        for (int i = begin; i < end; ++i)
            if (const double d2 = (m_points[size_t(i)] - p).squaredNorm(); d2 < best2) {
                best2 = d2;
                best = i;
            }
        return;
    }
    const Vec2& q = m_points[middle];
    if (const double d2 = (q - p).squaredNorm(); d2 < best2) {
        best2 = d2;
        best = middle;
    }
    const int axis = depth % 2;
    const double offset = p[axis] - q[axis];
    // The side of the split the point is on first; the other only if the split is nearer
    // than the best so far.
    if (offset < 0.0) {
        search(begin, middle, depth + 1, p, best2, best);
        search(middle + 1, end, depth + 1, p, best2, best);
    } else {
        search(middle + 1, end, depth + 1, p, best2, best);
        search(begin, middle, depth + 1, p, best2, best);
    }
}

double NearestSampleTree::distance(const Vec2& p, double upperBound) const {
    double best2 = upperBound * upperBound;
    int best = -1;
    search(0, static_cast<int>(m_points.size()), 0, p, best2, best);
    return std::sqrt(best2);
}

int NearestSampleTree::nearestLabel(const Vec2& p) const {
    double best2 = std::numeric_limits<double>::infinity();
    int best = -1;
    search(0, static_cast<int>(m_points.size()), 0, p, best2, best);
    return best < 0 ? -1 : m_labels[best];
}

}  // namespace inkrig::geometry
