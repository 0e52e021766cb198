#include "simplify_loops.h"

#include <algorithm>
#include <utility>

#include "inkrig/geometry/find_self_intersection.h"

namespace inkrig::io {
namespace {

using geometry::Vec2;

// Halving stops below this; past it a loop keeps all its points.
constexpr double kMinTolerance = 0.05;

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const double length2 = ab.squaredNorm();
    if (length2 == 0.0)
        return (p - a).norm();
    const double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
    return (p - (a + t * ab)).norm();
}

// Marks the points to keep on the chain from `first` to `last` (indices modulo n, both
// already kept). An explicit stack: a loop of a large image can have 100 000 points.
void simplifyChain(const std::vector<Vec2>& loop, size_t first, size_t last, double tolerance,
                   std::vector<bool>& keep) {
    const size_t n = loop.size();
    std::vector<std::pair<size_t, size_t>> stack = {{first, last}};
    while (!stack.empty()) {
        const auto [from, to] = stack.back();
        stack.pop_back();
        const size_t span = (to + n - from) % n;
        if (span < 2)
            continue;
        double farthest = -1.0;
        size_t farthestIndex = from;
        for (size_t k = 1; k < span; ++k) {
            const size_t i = (from + k) % n;
            const double d = distanceToSegment(loop[i], loop[from], loop[to]);
            if (d > farthest) {
                farthest = d;
                farthestIndex = i;
            }
        }
        if (farthest <= tolerance)
            continue;
        keep[farthestIndex] = true;
        stack.push_back({from, farthestIndex});
        stack.push_back({farthestIndex, to});
    }
}

}  // namespace

std::vector<Vec2> simplifyLoop(const std::vector<Vec2>& loop, double tolerance) {
    const size_t n = loop.size();
    if (n <= 3 || tolerance <= 0.0)
        return loop;
    // Split the loop at two points far apart: the leftmost point and the point farthest
    // from it.
    size_t a = 0;
    for (size_t i = 1; i < n; ++i)
        if (loop[i].x() < loop[a].x() || (loop[i].x() == loop[a].x() && loop[i].y() < loop[a].y()))
            a = i;
    size_t b = a;
    double farthest = -1.0;
    for (size_t i = 0; i < n; ++i) {
        const double d = (loop[i] - loop[a]).squaredNorm();
        if (d > farthest) {
            farthest = d;
            b = i;
        }
    }
    std::vector<bool> keep(n, false);
    keep[a] = keep[b] = true;
    simplifyChain(loop, a, b, tolerance, keep);
    simplifyChain(loop, b, a, tolerance, keep);

    std::vector<Vec2> result;
    for (size_t i = 0; i < n; ++i)
        if (keep[i])
            result.push_back(loop[i]);
    if (result.size() < 3) {
        // A sliver thinner than the tolerance: keep its widest point so it stays a polygon.
        size_t widest = (a + 1) % n;
        double width = -1.0;
        for (size_t i = 0; i < n; ++i) {
            if (i == a || i == b)
                continue;
            const double d = distanceToSegment(loop[i], loop[a], loop[b]);
            if (d > width) {
                width = d;
                widest = i;
            }
        }
        keep[widest] = true;
        result.clear();
        for (size_t i = 0; i < n; ++i)
            if (keep[i])
                result.push_back(loop[i]);
    }
    return result;
}

std::vector<std::vector<Vec2>> simplifyLoops(const std::vector<std::vector<Vec2>>& loops,
                                             double tolerance) {
    std::vector<double> tolerances(loops.size(), tolerance);
    std::vector<std::vector<Vec2>> result(loops.size());
    for (size_t i = 0; i < loops.size(); ++i)
        result[i] = simplifyLoop(loops[i], tolerance);
    if (tolerance <= 0.0)
        return result;

    // The unsimplified loops are simple and disjoint, so each retry moves towards a state
    // that passes: every loop can be refined only a few times before it is exact.
    while (auto crossing = geometry::findSelfIntersection(result)) {
        bool refined = false;
        for (const int loop : {crossing->loopA, crossing->loopB}) {
            const auto i = static_cast<size_t>(loop);
            if (tolerances[i] <= 0.0)
                continue;
            tolerances[i] = tolerances[i] / 2 < kMinTolerance ? 0.0 : tolerances[i] / 2;
            result[i] = simplifyLoop(loops[i], tolerances[i]);
            refined = true;
        }
        if (!refined)
            break;  // the input itself was not simple; nothing more to do here
    }
    return result;
}

}  // namespace inkrig::io
