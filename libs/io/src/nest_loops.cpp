#include "nest_loops.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

namespace inkrig::io {
namespace {

using geometry::Vec2;

struct Loop {
    std::vector<Vec2> points;
    double area = 0.0;  // unsigned
    bool hole = false;
    Eigen::AlignedBox2d box;
};

}  // namespace

NestedLoops nestLoops(std::vector<std::vector<Vec2>> input, double minSpeckFraction,
                      double minArea) {
    std::vector<Loop> loops;
    loops.reserve(input.size());
    double largest = 0.0;
    for (auto& points : input) {
        const double signedArea = 0.5 * geometry::signedArea2(points);
        Loop loop{std::move(points), std::abs(signedArea), signedArea < 0.0, {}};
        if (!loop.hole)
            largest = std::max(largest, loop.area);
        loops.push_back(std::move(loop));
    }

    NestedLoops result;
    const double threshold = std::max(minArea, minSpeckFraction * largest);
    std::vector<Loop> outers;
    std::vector<Loop> holes;
    for (Loop& loop : loops) {
        if (loop.area < threshold) {
            ++(loop.hole ? result.holesDropped : result.piecesDropped);
            continue;
        }
        for (const Vec2& p : loop.points)
            loop.box.extend(p);
        (loop.hole ? holes : outers).push_back(std::move(loop));
    }
    auto byArea = [](const Loop& a, const Loop& b) { return a.area > b.area; };
    std::sort(outers.begin(), outers.end(), byArea);
    std::sort(holes.begin(), holes.end(), byArea);
    if (outers.empty()) {
        result.holesDropped += static_cast<int>(holes.size());
        holes.clear();
    }

    // The loops do not touch, so one point of a hole tells which outer loops contain it;
    // the smallest of them is the one whose boundary the hole is cut into.
    std::vector<std::vector<size_t>> holesOf(outers.size());
    for (size_t h = 0; h < holes.size(); ++h) {
        const Vec2& probe = holes[h].points.front();
        std::optional<size_t> parent;
        for (size_t o = 0; o < outers.size(); ++o) {
            if (outers[o].area <= holes[h].area || !outers[o].box.contains(holes[h].box))
                continue;
            if (!geometry::polygonContains(outers[o].points, probe))
                continue;
            if (!parent || outers[o].area < outers[*parent].area)
                parent = o;
        }
        // A hole always lies inside some outer boundary; guard against rounding anyway.
        holesOf[parent.value_or(0)].push_back(h);
    }
    for (size_t o = 0; o < outers.size(); ++o) {
        result.loops.push_back(std::move(outers[o].points));
        result.isHole.push_back(false);
        for (const size_t h : holesOf[o]) {
            result.loops.push_back(std::move(holes[h].points));
            result.isHole.push_back(true);
        }
    }
    return result;
}

}  // namespace inkrig::io
