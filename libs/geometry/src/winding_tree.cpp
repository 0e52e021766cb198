#include "inkrig/geometry/winding_tree.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace inkrig::geometry {
namespace {

// A cluster this many of its radii away counts as a dipole.
constexpr double kFar = 1.5;
// The traversal's stack; deeper clusters are summed triangle by triangle.
constexpr int kStack = 128;

}  // namespace

WindingTree::WindingTree(const std::vector<Tri>& triangles) : m_triangles(triangles) {
    m_order.resize(triangles.size());
    for (size_t t = 0; t < triangles.size(); ++t)
        m_order[t] = int(t);
}

void WindingTree::build(const std::vector<Vec3>& positions) {
    std::vector<Vec3> centres(m_triangles.size());
    for (size_t t = 0; t < m_triangles.size(); ++t)
        centres[t] = (positions[size_t(m_triangles[t][0])] + positions[size_t(m_triangles[t][1])] +
                      positions[size_t(m_triangles[t][2])]) /
                     3.0;
    m_nodes.clear();
    m_nodes.reserve(2 * m_triangles.size() / kLeaf + 2);
    if (!m_triangles.empty())
        split(0, int(m_triangles.size()), centres);
    refit(positions);
}

void WindingTree::refit(const std::vector<Vec3>& positions) {
    m_positions = &positions;
    for (size_t n = m_nodes.size(); n-- > 0;) {
        Node& node = m_nodes[n];
        if (node.left < 0) {
            node.normal.setZero();
            Vec3 centre = Vec3::Zero();
            double area = 0.0;
            for (int k = node.first; k < node.first + node.count; ++k) {
                const Tri& t = m_triangles[size_t(m_order[size_t(k)])];
                const Vec3& a = positions[size_t(t[0])];
                const Vec3& b = positions[size_t(t[1])];
                const Vec3& c = positions[size_t(t[2])];
                const Vec3 n2 = 0.5 * (b - a).cross(c - a);
                const double w = n2.norm();
                node.normal += n2;
                centre += w * (a + b + c) / 3.0;
                area += w;
            }
            node.area = area;
            node.centre =
                area > 0.0 ? Vec3(centre / area)
                           : positions[size_t(m_triangles[size_t(m_order[size_t(node.first)])][0])];
            double radius = 0.0;
            for (int k = node.first; k < node.first + node.count; ++k)
                for (int v : m_triangles[size_t(m_order[size_t(k)])])
                    radius = std::max(radius, (positions[size_t(v)] - node.centre).norm());
            node.radius = radius;
        } else {
            const Node& l = m_nodes[size_t(node.left)];
            const Node& r = m_nodes[size_t(node.right)];
            node.normal = l.normal + r.normal;
            node.area = l.area + r.area;
            node.centre = node.area > 0.0
                              ? Vec3((l.area * l.centre + r.area * r.centre) / node.area)
                              : Vec3(0.5 * (l.centre + r.centre));
            node.radius = std::max(l.radius + (l.centre - node.centre).norm(),
                                   r.radius + (r.centre - node.centre).norm());
        }
    }
}

double WindingTree::windingNumber(const Vec3& q) const {
    if (m_nodes.empty())
        return 0.0;
    double sum = 0.0;
    int stack[kStack];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = m_nodes[size_t(stack[--top])];
        const Vec3 d = node.centre - q;
        const double distance = d.norm();
        if (distance > kFar * node.radius && node.radius > 0.0) {
            sum += d.dot(node.normal) / (distance * distance * distance);
            continue;
        }
        if (node.left < 0 || top + 2 > kStack) {
            for (int k = node.first; k < node.first + node.count; ++k)
                sum += solidAngle(m_triangles[size_t(m_order[size_t(k)])], q);
            continue;
        }
        stack[top++] = node.left;
        stack[top++] = node.right;
    }
    return sum / (4.0 * std::numbers::pi);
}

int WindingTree::split(int first, int count, const std::vector<Vec3>& centres) {
    const int index = int(m_nodes.size());
    m_nodes.push_back({first, count, -1, -1});
    if (count <= kLeaf)
        return index;
    Eigen::AlignedBox3d box;
    for (int k = first; k < first + count; ++k)
        box.extend(centres[size_t(m_order[size_t(k)])]);
    Eigen::Index axis = 0;
    box.sizes().maxCoeff(&axis);
    const int middle = first + count / 2;
    std::nth_element(
        m_order.begin() + first, m_order.begin() + middle, m_order.begin() + first + count,
        [&](int a, int b) { return centres[size_t(a)][axis] < centres[size_t(b)][axis]; });
    const int left = split(first, middle - first, centres);
    const int right = split(middle, first + count - middle, centres);
    m_nodes[size_t(index)].left = left;
    m_nodes[size_t(index)].right = right;
    return index;
}

// The signed solid angle of a triangle seen from q (Van Oosterom and Strackee).
double WindingTree::solidAngle(const Tri& t, const Vec3& q) const {
    const Vec3 a = (*m_positions)[size_t(t[0])] - q;
    const Vec3 b = (*m_positions)[size_t(t[1])] - q;
    const Vec3 c = (*m_positions)[size_t(t[2])] - q;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double det = a.dot(b.cross(c));
    const double div = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    if (det == 0.0 && div == 0.0)
        return 0.0;
    return 2.0 * std::atan2(det, div);
}

}  // namespace inkrig::geometry
