#include "inkrig/geometry/find_self_intersection.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

namespace inkrig::geometry {
namespace {

// Edge `edge` of loop `loop`, from a to b.
struct Segment {
    Vec2 a, b;
    int loop, edge;
};

bool sweepsBefore(const Vec2& p, const Vec2& q) {
    return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
}

bool onSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
    return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// Crossing or touching of two closed segments; `where` gets a representative point.
// Inlined into the grid's pair loop, where a call costs 15% of the search.
[[gnu::always_inline]] inline bool segmentsMeet(const Segment& s, const Segment& t, Vec2& where) {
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

// Shamos and Hoey's sweep: a line moves across the plane in sweepsBefore() order, keeping the
// edges it cuts sorted from below to above. Until the line reaches the first place where two
// edges meet, those two are next to each other in that order at some event (one's end point,
// or the removal of an edge between them), so testing each edge against its neighbours when it
// enters and when a neighbour leaves finds a meeting if there is one, in O(n log n) whatever
// the edges' lengths. Edges that share an end point are all tested at that point.
class Sweep {
public:
    Sweep(std::span<const std::vector<Vec2>> loops, std::vector<Segment> segments)
        : m_loops(loops), m_segments(std::move(segments)), m_active(Below{this}) {
        for (Segment& s : m_segments)
            if (sweepsBefore(s.b, s.a))
                std::swap(s.a, s.b);
    }

    std::optional<SelfIntersection> run() {
        struct Event {
            Vec2 at;
            int segment;
            bool enters;
        };
        std::vector<Event> events;
        events.reserve(m_segments.size() * 2);
        for (int i = 0; i < static_cast<int>(m_segments.size()); ++i) {
            events.push_back({m_segments[size_t(i)].a, i, true});
            events.push_back({m_segments[size_t(i)].b, i, false});
        }
        std::sort(events.begin(), events.end(), [](const Event& e, const Event& f) {
            if (e.at != f.at)
                return sweepsBefore(e.at, f.at);
            return std::tie(e.enters, e.segment) < std::tie(f.enters, f.segment);
        });
        m_where.resize(m_segments.size());
        std::vector<int> here;
        for (size_t first = 0; first < events.size();) {
            size_t last = first;
            while (last < events.size() && events[last].at == events[first].at)
                ++last;
            // Every edge with an end here: two of them that are not neighbours on a loop (or
            // that are, and fold back) meet here. Among any three, two are not neighbours.
            here.clear();
            for (size_t e = first; e < last && here.size() < 4; ++e)
                here.push_back(events[e].segment);
            for (size_t i = 0; i < here.size(); ++i)
                for (size_t j = i + 1; j < here.size(); ++j)
                    if (auto found = test(here[i], here[j]))
                        return found;
            // Leaving edges first (exits sort before entries), then entering ones.
            for (size_t e = first; e < last; ++e) {
                if (auto found =
                        events[e].enters ? enter(events[e].segment) : leave(events[e].segment))
                    return found;
            }
            first = last;
        }
        return std::nullopt;
    }

private:
    // The sweep order of two edges the line cuts: the one that entered later is placed by its
    // first end against the other's line (by its second end when the first lies on that line).
    struct Below {
        const Sweep* sweep;
        bool operator()(int i, int j) const {
            if (i == j)
                return false;
            const Segment& s = sweep->m_segments[size_t(i)];
            const Segment& t = sweep->m_segments[size_t(j)];
            if (sweepsBefore(t.a, s.a)) {
                if (const double side = orient(t.a, t.b, s.a); side != 0.0)
                    return side < 0.0;
                if (const double side = orient(t.a, t.b, s.b); side != 0.0)
                    return side < 0.0;
            } else {
                if (const double side = orient(s.a, s.b, t.a); side != 0.0)
                    return side > 0.0;
                if (const double side = orient(s.a, s.b, t.b); side != 0.0)
                    return side > 0.0;
            }
            return i < j;  // on one line: they overlap, and the neighbour test says so
        }
    };
    using Active = std::set<int, Below>;

    std::optional<SelfIntersection> enter(int i) {
        const auto [at, inserted] = m_active.insert(i);
        m_where[size_t(i)] = at;
        if (at != m_active.begin())
            if (auto found = test(*std::prev(at), i))
                return found;
        if (std::next(at) != m_active.end())
            return test(i, *std::next(at));
        return std::nullopt;
    }

    std::optional<SelfIntersection> leave(int i) {
        const auto at = m_where[size_t(i)];
        const auto after = m_active.erase(at);
        if (after != m_active.begin() && after != m_active.end())
            return test(*std::prev(after), *after);
        return std::nullopt;
    }

    // Two edges of one loop that share a corner meet there by construction; they only count
    // when they fold back onto each other (a spike).
    std::optional<SelfIntersection> test(int i, int j) const {
        if (i == j)
            return std::nullopt;
        const Segment* s = &m_segments[size_t(std::min(i, j))];
        const Segment* t = &m_segments[size_t(std::max(i, j))];
        Vec2 where;
        if (s->loop == t->loop) {
            const int n = static_cast<int>(m_loops[size_t(s->loop)].size());
            if ((t->edge + 1) % n == s->edge)
                std::swap(s, t);
            if ((s->edge + 1) % n == t->edge)
                return spike(s->edge, t->edge, s->loop);
        }
        if (!segmentsMeet(*s, *t, where))
            return std::nullopt;
        return SelfIntersection{where, s->loop, s->edge, t->loop, t->edge};
    }

    // Edge `first` of a loop and the next one, `second`, fold back along one line.
    std::optional<SelfIntersection> spike(int first, int second, int loop) const {
        const auto& points = m_loops[size_t(loop)];
        const int n = static_cast<int>(points.size());
        const Vec2& a = points[size_t(first)];
        const Vec2& corner = points[size_t(second)];
        const Vec2& c = points[size_t((second + 1) % n)];
        if (orient(a, corner, c) == 0.0 && (corner - a).dot(c - corner) < 0.0)
            return SelfIntersection{corner, loop, first, loop, second};
        return std::nullopt;
    }

    std::span<const std::vector<Vec2>> m_loops;
    std::vector<Segment> m_segments;
    Active m_active;
    std::vector<Active::iterator> m_where;
};

// A uniform grid of about one cell per edge, in compressed rows (cell c lists the edges whose
// bounding boxes overlap it), tests the edges that share a cell: expected O(n) on an outline
// whose edges are of similar lengths, and it reports the lowest pair of edges that meet, so
// the same crossing whatever the order. Long edges that cross many others make it quadratic;
// then it says so (`affordable` false) before doing the work, and the sweep takes over.
struct GridSearch {
    bool affordable = true;
    std::optional<SelfIntersection> found;
};

GridSearch searchGrid(std::span<const std::vector<Vec2>> loops,
                      const std::vector<Segment>& segments, bool withinBudget) {
    Eigen::AlignedBox2d box;
    double totalLength = 0.0;
    for (const Segment& s : segments) {
        box.extend(s.a);
        totalLength += (s.b - s.a).norm();
    }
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
    // The work, before doing it: the cells the edges cover, then the pairs sharing a cell.
    const double budget = 16.0 * n + 1024.0;
    double covered = 0.0;
    std::vector<int> start(static_cast<size_t>(width) * height + 1, 0);
    for (const Segment& s : segments) {
        int x0, x1, y0, y1;
        cellRange(s, x0, x1, y0, y1);
        covered += double(x1 - x0 + 1) * double(y1 - y0 + 1);
        if (withinBudget && covered > budget)
            return {false, std::nullopt};
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                ++start[static_cast<size_t>(y) * width + x + 1];
    }
    double pairs = 0.0;
    for (const int count : start)
        pairs += 0.5 * double(count) * double(count - 1);
    if (withinBudget && pairs > budget)
        return {false, std::nullopt};
    for (size_t c = 1; c < start.size(); ++c)
        start[c] += start[c - 1];
    std::vector<int> items(start.back());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < static_cast<int>(segments.size()); ++i) {
        int x0, x1, y0, y1;
        cellRange(segments[size_t(i)], x0, x1, y0, y1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                items[fill[static_cast<size_t>(y) * width + x]++] = i;
    }

    // Two edges of one loop that share a corner meet there by construction; they only count
    // when they fold back onto each other (a spike).
    auto adjacent = [&](const Segment& s, const Segment& t) {
        if (s.loop != t.loop)
            return false;
        const int count = static_cast<int>(loops[size_t(s.loop)].size());
        return (s.edge + 1) % count == t.edge || (t.edge + 1) % count == s.edge;
    };
    auto spike = [&](const Segment& s, const Segment& t, Vec2& where) {
        const bool sFirst = (s.edge + 1) % static_cast<int>(loops[size_t(s.loop)].size()) == t.edge;
        const Segment& first = sFirst ? s : t;
        const Segment& second = sFirst ? t : s;
        if (orient(first.a, first.b, second.b) == 0.0 &&
            (first.b - first.a).dot(second.b - second.a) < 0.0) {
            where = first.b;
            return true;
        }
        return false;
    };
    GridSearch search;
    std::optional<SelfIntersection>& best = search.found;
    for (size_t c = 0; c + 1 < start.size(); ++c) {
        for (int i = start[c]; i < start[c + 1]; ++i) {
            for (int j = i + 1; j < start[c + 1]; ++j) {
                const Segment& s = segments[size_t(items[size_t(i)])];
                const Segment& t = segments[size_t(items[size_t(j)])];
                Vec2 where;
                const bool meet = adjacent(s, t) ? spike(s, t, where) : segmentsMeet(s, t, where);
                if (!meet)
                    continue;
                const auto order = std::tie(s.loop, s.edge, t.loop, t.edge);
                if (!best || order < std::tie(best->loopA, best->edgeA, best->loopB, best->edgeB))
                    best = SelfIntersection{where, s.loop, s.edge, t.loop, t.edge};
            }
        }
    }
    return search;
}

}  // namespace

std::optional<SelfIntersection> findSelfIntersection(std::span<const std::vector<Vec2>> loops,
                                                     SelfIntersectionSearch search) {
    std::vector<Segment> segments;
    for (int l = 0; l < static_cast<int>(loops.size()); ++l) {
        const auto& loop = loops[size_t(l)];
        const int n = static_cast<int>(loop.size());
        for (int i = 0; i < n; ++i)
            segments.push_back({loop[size_t(i)], loop[size_t((i + 1) % n)], l, i});
    }
    if (segments.size() < 3)
        return std::nullopt;
    if (search != SelfIntersectionSearch::Sweep) {
        GridSearch grid = searchGrid(loops, segments, search == SelfIntersectionSearch::Auto);
        if (grid.affordable || search == SelfIntersectionSearch::Grid)
            return grid.found;
    }
    return Sweep(loops, std::move(segments)).run();
}

}  // namespace inkrig::geometry
