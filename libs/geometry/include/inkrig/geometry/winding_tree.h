#pragma once

#include <vector>

#include "inkrig/geometry/types.h"

namespace inkrig::geometry {

/// The generalized winding number of a triangle mesh (Jacobson et al. 2013), evaluated fast
/// (Barill et al. 2018): a bounding-volume tree over the triangles whose far clusters count
/// as dipoles. It reads 1 inside a closed, outward-facing surface, 0 outside, 0.5 on it, and
/// 2 where two parts overlap; it stays meaningful on a surface that folds or leaks.
///
/// The tree's shape comes from one set of positions (the rest); refit() then moves it to new
/// positions of the same triangles (a skinned frame) without rebuilding it.
class WindingTree {
public:
    /// `triangles` must outlive the tree.
    explicit WindingTree(const std::vector<Tri>& triangles);

    /// Shapes the tree on these positions and fits it to them.
    void build(const std::vector<Vec3>& positions);
    /// Fits the tree to new positions of the same vertices; `positions` must outlive the
    /// queries that follow.
    void refit(const std::vector<Vec3>& positions);

    /// The winding number at q.
    double windingNumber(const Vec3& q) const;

private:
    static constexpr int kLeaf = 8;
    struct Node {
        int first = 0, count = 0;
        int left = -1, right = -1;
        Vec3 normal = Vec3::Zero();  // the area-weighted normal: the dipole's moment
        Vec3 centre = Vec3::Zero();  // the area-weighted centre
        double area = 0.0;
        double radius = 0.0;  // about the centre, holding all the cluster's vertices
    };
    int split(int first, int count, const std::vector<Vec3>& centres);
    double solidAngle(const Tri& t, const Vec3& q) const;

    const std::vector<Tri>& m_triangles;
    std::vector<int> m_order;
    std::vector<Node> m_nodes;
    const std::vector<Vec3>* m_positions = nullptr;
};

}  // namespace inkrig::geometry
