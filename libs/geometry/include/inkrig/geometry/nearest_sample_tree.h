#pragma once

#include <limits>
#include <vector>

#include "inkrig/geometry/types.h"

namespace inkrig::geometry {

// Distance to the nearest of a set of points (the contour samples), through a 2D k-d tree:
// O(log n) per query wherever the query point is, deep inside a wide shape included.
class NearestSampleTree {
public:
    /// `labels`: one per point, what nearestLabel() returns; empty: the points' indices.
    explicit NearestSampleTree(const std::vector<Vec2>& points,
                               const std::vector<int>& labels = {});
    /// `upperBound`: a distance known not to be beaten by much (a sample near p), which lets
    /// the search skip most of the tree.
    double distance(const Vec2& p,
                    double upperBound = std::numeric_limits<double>::infinity()) const;

    /// The label of the point nearest p; -1 when there are no points.
    int nearestLabel(const Vec2& p) const;

private:
    void build(std::vector<int>& order, int begin, int end, int depth) const;
    static constexpr int kLeaf = 8;  // ranges this small are leaves, searched point by point
    Eigen::AlignedBox2d fitBoxes(int begin, int end);
    void search(int begin, int end, int depth, const Vec2& p, double& best2, int& best) const;
    std::vector<Vec2> m_points;  // reordered into the tree: each range's median is its node
    std::vector<int> m_labels;   // in the tree's order
    std::vector<Eigen::AlignedBox2d> m_boxes;  // each node's subtree's bounding box
};

}  // namespace inkrig::geometry
