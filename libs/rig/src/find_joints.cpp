#include "inkrig/rig/find_joints.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace inkrig::rig {
namespace {

int priority(JointOrigin origin) {
    switch (origin) {
        case JointOrigin::Root:
            return 4;
        case JointOrigin::Manual:
            return 3;
        case JointOrigin::Connection:
            return 2;
        case JointOrigin::Limb:
            return 1;
        case JointOrigin::Chain:
            return 0;
    }
    return 0;
}

class JointFinder {
public:
    JointFinder(const geometry::ShapeModel& shape, const SpineTree& tree, const JointParams& params)
        : m_shape(shape),
          m_axis(shape.prunedAxis),
          m_tree(tree),
          m_params(params),
          m_site(m_axis.nodes.size(), -1) {
        for (const auto& junction : shape.chordalAxis.junctions)
            m_circleOfChordalNode[junction.node] = junction.circumcircle;
    }

    std::vector<JointSite> run() {
        add(m_tree.root, JointOrigin::Root);
        markSignificant();
        limbJoints();
        connectionJoints();
        dropLimbJointsAboveConnections();
        if (m_params.chains)
            chainJoints();
        return pruneCrowded();
    }

private:
    const Vec2& at(int n) const { return m_axis.nodes[n].position; }
    double radius(int n) const { return m_axis.radius[n]; }

    void add(int node, JointOrigin origin) {
        if (m_site[node] >= 0) {
            JointOrigin& existing = m_sites[m_site[node]].origin;
            if (priority(origin) > priority(existing))
                existing = origin;
            return;
        }
        m_site[node] = static_cast<int>(m_sites.size());
        m_sites.push_back({node, origin});
    }

    // Which subtrees count. At a junction, a child part that does not stick out of the
    // junction's circumcircle by its own half-width is a bump or contour noise: it is left
    // out, so a junction whose other branches are all noise is just a point on a limb.
    void markSignificant() {
        m_significant.assign(m_axis.nodes.size(), true);
        for (int a : m_tree.order) {
            if (!m_tree.branch[a] || (m_tree.children[a].size() < 2 && a != m_tree.root))
                continue;
            const geometry::Circle circle = m_circleOfChordalNode.at(m_axis.chordalNode[a]);
            for (int c : m_tree.children[a])
                m_significant[c] =
                    m_params.minPartSize < 0.0 || protrusion(circle, c) >= m_params.minPartSize;
        }
        m_kept.assign(m_axis.nodes.size(), {});
        for (int n : m_tree.order)
            for (int c : m_tree.children[n])
                if (m_significant[c])
                    m_kept[n].push_back(c);
    }

    // A branch node of the simplified tree: the root, or a junction with two parts below it.
    bool branchPoint(int n) const {
        return n == m_tree.root || (m_tree.branch[n] && m_kept[n].size() >= 2);
    }

    // The end of the branch starting at child c: the next branch point or a leaf.
    int branchEnd(int c) const {
        int m = c;
        while (!branchPoint(m) && m_kept[m].size() == 1)
            m = m_kept[m][0];
        return m;
    }

    // How far the part below c reaches beyond the circumcircle of branch node a, as a
    // multiple of the part's own half-width: a limb sticks out, a bump or a stub does not.
    double protrusion(const geometry::Circle& body, int c) const {
        double reach = 0.0, halfWidth = 0.0;
        std::vector<int> stack{c};
        while (!stack.empty()) {
            const int m = stack.back();
            stack.pop_back();
            reach = std::max(reach, (at(m) - body.center).norm() + radius(m));
            halfWidth = std::max(halfWidth, radius(m));
            for (int k : m_tree.children[m])
                stack.push_back(k);
        }
        return halfWidth > 0.0 ? (reach - body.radius) / halfWidth : 0.0;
    }

    void limbJoints() {
        for (int a : m_tree.order) {
            if (!branchPoint(a) || !m_tree.branch[a])
                continue;
            const geometry::Circle circleA = m_circleOfChordalNode.at(m_axis.chordalNode[a]);
            for (int c : m_kept[a]) {
                const int end = branchEnd(c);
                bool joint = m_kept[end].empty();  // a leaf: always a joint
                if (!joint) {
                    const geometry::Circle circleB =
                        m_circleOfChordalNode.at(m_axis.chordalNode[end]);
                    const double reach = (circleA.radius + circleB.radius) / m_params.sensitivity;
                    joint = (circleA.center - circleB.center).norm() > reach;
                }
                if (joint)
                    add(c, JointOrigin::Limb);
            }
        }
    }

    // Where the spine crosses out of the outline it is in into another drawn outline.
    void connectionJoints() {
        const geometry::Shape& shape = m_shape.shape;
        if (shape.sources.size() < 2)
            return;
        auto area = [&](int s) {
            return std::abs(geometry::signedArea2(shape.sources[s].polygon));
        };
        std::vector<int> outline(m_axis.nodes.size(), -1);
        for (int n : m_tree.order) {
            const int p = m_tree.parent[n];
            const std::vector<int> containing = shape.sourcesContaining(at(n));
            if (p < 0) {
                outline[n] =
                    containing.empty()
                        ? 0
                        : *std::max_element(containing.begin(), containing.end(),
                                            [&](int a, int b) { return area(a) < area(b); });
                continue;
            }
            outline[n] = outline[p];
            if (containing.empty() ||
                std::find(containing.begin(), containing.end(), outline[p]) != containing.end())
                continue;
            outline[n] = *std::min_element(containing.begin(), containing.end(),
                                           [&](int a, int b) { return area(a) < area(b); });
            add(n, JointOrigin::Connection);
        }
    }

    int countLimbJoints() const {
        int count = 0;
        for (size_t n = 0; n < m_site.size(); ++n)
            count += m_site[n] >= 0 && m_sites[m_site[n]].origin != JointOrigin::Root;
        return count;
    }

    // A separately drawn part is already jointed where it was drawn on: the paper's joint on
    // the same branch, a little inside the body, would only duplicate it.
    void dropLimbJointsAboveConnections() {
        for (size_t i = 0; i < m_sites.size(); ++i) {
            if (m_sites[i].origin != JointOrigin::Limb)
                continue;
            int m = m_sites[i].node;
            while (true) {
                if (m != m_sites[i].node && m_site[m] >= 0 &&
                    m_sites[m_site[m]].origin == JointOrigin::Connection) {
                    m_site[m_sites[i].node] = -1;
                    break;
                }
                if ((m != m_sites[i].node && branchPoint(m)) || m_kept[m].size() != 1)
                    break;
                m = m_kept[m][0];
            }
        }
    }

    // Unbranched runs of the spine between joints, branch nodes and leaves, inside limbs (the
    // body between the root and its limbs stays whole), or along all of a shape that is one
    // unbranched part (a snake: the root has at most two parts below it).
    void chainJoints() {
        const bool onePart = m_kept[m_tree.root].size() <= 2 && countLimbJoints() == 0;
        std::vector<bool> inLimb(m_axis.nodes.size(), onePart);
        for (int n : m_tree.order) {
            const int p = m_tree.parent[n];
            if (p >= 0 &&
                (inLimb[p] || (m_site[n] >= 0 && m_sites[m_site[n]].origin != JointOrigin::Root)))
                inLimb[n] = true;
        }
        std::vector<bool> stop(m_axis.nodes.size(), false);
        for (size_t n = 0; n < stop.size(); ++n)
            stop[n] = m_site[n] >= 0 || branchPoint(static_cast<int>(n)) || m_kept[n].empty();
        std::vector<std::vector<int>> runs;
        for (int s : m_tree.order) {
            if (!stop[s])
                continue;
            for (int c : m_kept[s]) {
                if (!inLimb[c])
                    continue;
                std::vector<int> run{s, c};
                while (!stop[run.back()])
                    run.push_back(m_kept[run.back()][0]);
                runs.push_back(std::move(run));
            }
        }
        for (const auto& run : runs)
            chainRun(run);
    }

    void chainRun(const std::vector<int>& run) {
        const double length = m_tree.distance[run.back()] - m_tree.distance[run.front()];
        double width = 0.0;
        for (int n : run)
            width += 2.0 * radius(n);
        width /= run.size();
        if (!(width > 0.0) || length < m_params.chainAspect * width)
            return;
        const double spacing = m_params.chainSpacing * width;

        auto arc = [&](size_t i) { return m_tree.distance[run[i]] - m_tree.distance[run.front()]; };
        std::vector<double> arcs(run.size());
        for (size_t i = 0; i < run.size(); ++i)
            arcs[i] = arc(i);
        // Along a run the arc length only grows, so the searches below bisect; they give what a
        // scan of the whole run would (the first of equally near nodes), in O(log n) where the
        // scan made a long run quadratic. A run that does not grow is scanned.
        const bool growing = std::ranges::is_sorted(arcs);
        auto nodeAtArc = [&](double s) {
            if (!growing) {
                size_t best = 0;
                for (size_t i = 0; i < run.size(); ++i)
                    if (std::abs(arcs[i] - s) < std::abs(arcs[best] - s))
                        best = i;
                return best;
            }
            const size_t above = size_t(std::ranges::lower_bound(arcs, s) - arcs.begin());
            if (above == 0)
                return above;
            const size_t below =
                size_t(std::ranges::lower_bound(arcs, arcs[above - 1]) - arcs.begin());
            if (above == run.size() || s - arcs[below] <= arcs[above] - s)
                return below;
            return above;
        };
        // The nodes j with |arc(j) − arc(i)| < width, as [first, last).
        auto within = [&](size_t i) {
            if (!growing)
                return std::pair<size_t, size_t>{0, run.size()};
            return std::pair{
                size_t(std::ranges::upper_bound(arcs, arcs[i] - width) - arcs.begin()),
                size_t(std::ranges::lower_bound(arcs, arcs[i] + width) - arcs.begin())};
        };
        // Bends: the turn between the directions one width before and one width after.
        std::vector<size_t> cuts{0};
        std::vector<double> turn(run.size(), 0.0);
        for (size_t i = 1; i + 1 < run.size(); ++i) {
            if (arc(i) < width || length - arc(i) < width)
                continue;
            const Vec2 before = at(run[i]) - at(run[nodeAtArc(arc(i) - width)]);
            const Vec2 after = at(run[nodeAtArc(arc(i) + width)]) - at(run[i]);
            turn[i] = std::acos(std::clamp(before.normalized().dot(after.normalized()), -1.0, 1.0));
        }
        for (size_t i = 1; i + 1 < run.size(); ++i) {
            if (turn[i] < m_params.bendAngle)
                continue;
            bool peak = true;  // the sharpest point within one width
            const auto [first, last] = within(i);
            for (size_t j = std::max<size_t>(first, 1); j < last && j + 1 < run.size(); ++j)
                if (j != i && std::abs(arc(j) - arc(i)) < width && turn[j] > turn[i])
                    peak = false;
            if (peak && arc(i) - arc(cuts.back()) >= width && length - arc(i) >= width)
                cuts.push_back(i);
        }
        cuts.push_back(run.size() - 1);
        for (size_t k = 0; k + 1 < cuts.size(); ++k) {
            if (k > 0)
                add(run[cuts[k]], JointOrigin::Chain);
            const double from = arc(cuts[k]), to = arc(cuts[k + 1]);
            const int pieces = static_cast<int>(std::lround((to - from) / spacing));
            for (int p = 1; p < pieces; ++p)
                add(run[nodeAtArc(from + (to - from) * p / pieces)], JointOrigin::Chain);
        }
    }

    // Keeps joints at least half the local width apart along the tree, the more important
    // one winning.
    std::vector<JointSite> pruneCrowded() const {
        std::vector<int> kept(m_axis.nodes.size(), -1);  // node → index into result
        std::vector<JointSite> result;
        for (int n : m_tree.order) {
            if (m_site[n] < 0)
                continue;
            const JointSite site = m_sites[m_site[n]];
            int ancestor = m_tree.parent[n];
            while (ancestor >= 0 && kept[ancestor] < 0)
                ancestor = m_tree.parent[ancestor];
            const bool crowded =
                ancestor >= 0 && m_tree.distance[n] - m_tree.distance[ancestor] < 0.5 * radius(n);
            if (!crowded) {
                kept[n] = static_cast<int>(result.size());
                result.push_back(site);
                continue;
            }
            JointSite& other = result[kept[ancestor]];
            if (priority(site.origin) > priority(other.origin) &&
                other.origin != JointOrigin::Root) {
                kept[n] = kept[ancestor];
                kept[ancestor] = -1;
                other = site;
            }
        }
        return result;
    }

    const geometry::ShapeModel& m_shape;
    const geometry::PrunedAxis& m_axis;
    const SpineTree& m_tree;
    const JointParams& m_params;
    std::map<int, geometry::Circle> m_circleOfChordalNode;
    std::vector<bool> m_significant;       // node → its subtree counts
    std::vector<std::vector<int>> m_kept;  // node → its significant children
    std::vector<int> m_site;               // node → index into m_sites, or -1
    std::vector<JointSite> m_sites;
};

}  // namespace

std::vector<JointSite> findJoints(const geometry::ShapeModel& shape, const SpineTree& tree,
                                  const JointParams& params) {
    std::vector<JointSite> sites = JointFinder(shape, tree, params).run();
    return sites;
}

}  // namespace inkrig::rig
