#include "inkrig/geometry/find_self_intersection.h"

#include <algorithm>
#include <cmath>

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
    if (d1 == 0 && onSegment(t.a, t.b, s.a)) {
        where = s.a;
        return true;
    }
    if (d2 == 0 && onSegment(t.a, t.b, s.b)) {
        where = s.b;
        return true;
    }
    if (d3 == 0 && onSegment(s.a, s.b, t.a)) {
        where = t.a;
        return true;
    }
    if (d4 == 0 && onSegment(s.a, s.b, t.b)) {
        where = t.b;
        return true;
    }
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
    if (segments.size() < 3)
        return std::nullopt;

    // Two edges of one loop that share a corner meet there by construction; they only count
    // when they fold back onto each other (a spike).
    auto adjacent = [&](const Segment& s, const Segment& t) {
        if (s.loop != t.loop)
            return false;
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

    // A uniform grid of about one cell per segment, in compressed rows: cell c lists the
    // segments whose bounding boxes overlap it.
    const double n = static_cast<double>(segments.size());
    const double cell = std::max(
        {totalLength / n, std::sqrt(box.volume() / n), box.sizes().maxCoeff() / 4096.0, 1e-300});
    const Vec2 origin = box.min();
    const int width = static_cast<int>(box.sizes().x() / cell) + 1;
    const int height = static_cast<int>(box.sizes().y() / cell) + 1;
    auto cellRange = [&](const Segment& s, int& x0, int& x1, int& y0, int& y1) {
        x0 = static_cast<int>((std::min(s.a.x(), s.b.x()) - origin.x()) / cell);
        x1 =
            std::min(width - 1, static_cast<int>((std::max(s.a.x(), s.b.x()) - origin.x()) / cell));
        y0 = static_cast<int>((std::min(s.a.y(), s.b.y()) - origin.y()) / cell);
        y1 = std::min(height - 1,
                      static_cast<int>((std::max(s.a.y(), s.b.y()) - origin.y()) / cell));
    };
    std::vector<int> start(static_cast<size_t>(width) * height + 1, 0);
    for (const Segment& s : segments) {
        int x0, x1, y0, y1;
        cellRange(s, x0, x1, y0, y1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                ++start[static_cast<size_t>(y) * width + x + 1];
    }
    for (size_t c = 1; c < start.size(); ++c)
        start[c] += start[c - 1];
    std::vector<int> items(start.back());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < static_cast<int>(segments.size()); ++i) {
        int x0, x1, y0, y1;
        cellRange(segments[i], x0, x1, y0, y1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                items[fill[static_cast<size_t>(y) * width + x]++] = i;
    }

    std::optional<SelfIntersection> best;
    for (size_t c = 0; c + 1 < start.size(); ++c) {
        for (int i = start[c]; i < start[c + 1]; ++i) {
            for (int j = i + 1; j < start[c + 1]; ++j) {
                const Segment& s = segments[items[i]];
                const Segment& t = segments[items[j]];
                Vec2 where;
                const bool meet = adjacent(s, t) ? spike(s, t, where) : segmentsMeet(s, t, where);
                if (!meet)
                    continue;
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
