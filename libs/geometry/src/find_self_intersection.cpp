#include "inkrig/geometry/find_self_intersection.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace inkrig::geometry {
namespace {

struct Segment {
    Vec2 a, b;
    int loop, edge;
};

double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

bool onSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
    return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// Crossing or touching of two closed segments; `where` gets a representative point.
bool segmentsMeet(const Segment& s, const Segment& t, Vec2& where) {
    const double d1 = orient(t.a, t.b, s.a);
    const double d2 = orient(t.a, t.b, s.b);
    const double d3 = orient(s.a, s.b, t.a);
    const double d4 = orient(s.a, s.b, t.b);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
        const double u = d1 / (d1 - d2);
        where = s.a + u * (s.b - s.a);
        return true;
    }
    if (d1 == 0 && onSegment(t.a, t.b, s.a)) { where = s.a; return true; }
    if (d2 == 0 && onSegment(t.a, t.b, s.b)) { where = s.b; return true; }
    if (d3 == 0 && onSegment(s.a, s.b, t.a)) { where = t.a; return true; }
    if (d4 == 0 && onSegment(s.a, s.b, t.b)) { where = t.b; return true; }
    return false;
}

}  // namespace

std::optional<SelfIntersection> findSelfIntersection(std::span<const std::vector<Vec2>> loops) {
    std::vector<Segment> segments;
    Eigen::AlignedBox2d box;
    double totalLength = 0.0;
    for (int l = 0; l < static_cast<int>(loops.size()); ++l) {
        const auto& loop = loops[l];
        const int n = static_cast<int>(loop.size());
        for (int i = 0; i < n; ++i) {
            const Vec2& a = loop[i];
            const Vec2& b = loop[(i + 1) % n];
            segments.push_back({a, b, l, i});
            box.extend(a);
            totalLength += (b - a).norm();
        }
    }
    if (segments.size() < 3) return std::nullopt;

    // Two edges of one loop that share a corner meet there by construction; they only count
    // when they fold back onto each other (a spike).
    auto adjacent = [&](const Segment& s, const Segment& t) {
        if (s.loop != t.loop) return false;
        const int n = static_cast<int>(loops[s.loop].size());
        return (s.edge + 1) % n == t.edge || (t.edge + 1) % n == s.edge;
    };
    auto spike = [&](const Segment& s, const Segment& t, Vec2& where) {
        const bool sFirst = (s.edge + 1) % static_cast<int>(loops[s.loop].size()) == t.edge;
        const Segment& first = sFirst ? s : t;
        const Segment& second = sFirst ? t : s;
        const Vec2 u = first.b - first.a;
        const Vec2 v = second.b - second.a;
        if (orient(first.a, first.b, second.b) == 0.0 && u.dot(v) < 0.0) {
            where = first.b;
            return true;
        }
        return false;
    };

    const double cell = std::max(totalLength / segments.size(), 1e-12);
    const Vec2 origin = box.min();
    auto cellOf = [&](double v, double o) { return static_cast<long long>(std::floor((v - o) / cell)); };
    std::unordered_map<long long, std::vector<int>> grid;
    grid.reserve(segments.size() * 2);
    auto key = [](long long x, long long y) { return (x << 32) ^ (y & 0xffffffffLL); };
    for (int i = 0; i < static_cast<int>(segments.size()); ++i) {
        const Segment& s = segments[i];
        const long long x0 = cellOf(std::min(s.a.x(), s.b.x()), origin.x());
        const long long x1 = cellOf(std::max(s.a.x(), s.b.x()), origin.x());
        const long long y0 = cellOf(std::min(s.a.y(), s.b.y()), origin.y());
        const long long y1 = cellOf(std::max(s.a.y(), s.b.y()), origin.y());
        for (long long x = x0; x <= x1; ++x)
            for (long long y = y0; y <= y1; ++y) grid[key(x, y)].push_back(i);
    }

    std::optional<SelfIntersection> best;
    for (const auto& [unused, members] : grid) {
        for (size_t i = 0; i < members.size(); ++i) {
            for (size_t j = i + 1; j < members.size(); ++j) {
                const Segment& s = segments[members[i]];
                const Segment& t = segments[members[j]];
                Vec2 where;
                const bool meet = adjacent(s, t) ? spike(s, t, where) : segmentsMeet(s, t, where);
                if (!meet) continue;
                // Report the same crossing whatever the hash order: the lowest edge pair wins.
                const auto order = std::tie(s.loop, s.edge, t.loop, t.edge);
                if (!best || order < std::tie(best->loopA, best->edgeA, best->loopB, best->edgeB))
                    best = SelfIntersection{where, s.loop, s.edge, t.loop, t.edge};
            }
        }
    }
    return best;
}

}  // namespace inkrig::geometry
