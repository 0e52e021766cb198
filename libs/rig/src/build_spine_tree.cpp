#include "inkrig/rig/build_spine_tree.h"

#include <algorithm>
#include <cmath>

namespace inkrig::rig {

SpineTree buildSpineTree(const geometry::ShapeModel& shape) {
    const geometry::PrunedAxis& axis = shape.prunedAxis;
    const int N = static_cast<int>(axis.nodes.size());
    SpineTree tree;
    tree.parent.assign(N, -1);
    tree.children.assign(N, {});
    tree.distance.assign(N, 0.0);
    tree.branch.assign(N, false);
    tree.leaf.assign(N, false);

    // The root: the centroid of the largest junction triangle (the body); without a junction,
    // the node deepest inside the shape.
    double largest = -1.0;
    for (const auto& junction : shape.chordalAxis.junctions) {
        if (junction.area <= largest)
            continue;
        for (int n = 0; n < N; ++n)
            if (axis.chordalNode[n] == junction.node) {
                largest = junction.area;
                tree.root = n;
            }
    }
    tree.rigid = tree.root < 0;
    if (tree.rigid)
        tree.root = static_cast<int>(std::max_element(axis.radius.begin(), axis.radius.end()) -
                                     axis.radius.begin());
    for (int n = 0; n < N; ++n)
        tree.branch[n] = axis.nodes[n].kind == geometry::AxisNodeKind::JunctionCentroid;

    std::vector<std::vector<int>> adjacent(N);
    for (const auto& e : axis.edges) {
        adjacent[e[0]].push_back(e[1]);
        adjacent[e[1]].push_back(e[0]);
    }
    // Depth-first, children in counter-clockwise order from the direction back to the parent,
    // so the numbering of limbs goes round the body.
    std::vector<bool> seen(N, false);
    std::vector<int> stack{tree.root};
    seen[tree.root] = true;
    while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        tree.order.push_back(n);
        const Vec2& p = axis.nodes[n].position;
        const Vec2 back =
            tree.parent[n] >= 0 ? Vec2(axis.nodes[tree.parent[n]].position - p) : Vec2(0, -1);
        auto angle = [&](int m) {
            const Vec2 d = axis.nodes[m].position - p;
            double a = std::atan2(back.x() * d.y() - back.y() * d.x(), back.dot(d));
            return a < 0 ? a + 2 * 3.14159265358979323846 : a;
        };
        std::vector<int> next;
        for (int m : adjacent[n])
            if (!seen[m])
                next.push_back(m);
        std::sort(next.begin(), next.end(), [&](int a, int b) { return angle(a) < angle(b); });
        for (int m : next) {
            seen[m] = true;
            tree.parent[m] = n;
            tree.distance[m] = tree.distance[n] + (axis.nodes[m].position - p).norm();
            tree.children[n].push_back(m);
        }
        for (auto it = next.rbegin(); it != next.rend(); ++it)
            stack.push_back(*it);
    }
    for (int n = 0; n < N; ++n)
        tree.leaf[n] = tree.children[n].empty() && n != tree.root;
    return tree;
}

}  // namespace inkrig::rig
