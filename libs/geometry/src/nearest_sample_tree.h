#pragma once

#include <limits>
#include <vector>

#include "inkrig/geometry/types.h"

namespace inkrig::geometry {

// Distance to the nearest of a set of points (the contour samples), through a 2D k-d tree:
// O(log n) per query wherever the query point is, deep inside a wide shape included.
class NearestSampleTree {
public:
    explicit NearestSampleTree(const std::vector<Vec2>& points);
    /// `upperBound`: a distance known not to be beaten by much (a sample near p), which lets
    /// the search skip most of the tree.
    double distance(const Vec2& p,
                    double upperBound = std::numeric_limits<double>::infinity()) const;

private:
    void build(int begin, int end, int depth);
    void search(int begin, int end, int depth, const Vec2& p, double& best2) const;
    std::vector<Vec2> m_points;  // reordered into the tree: each range's median is its node
};

}  // namespace inkrig::geometry
