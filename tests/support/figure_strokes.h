#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "synthetic_shapes.h"

// A figure drawn as separate overlapping strokes, the way a user sketches: a body, a head,
// two arms and two legs. For the document tests and benchmarks.
namespace inkrig::test {

/// `outline` turned by `degrees` about the origin, then moved by `offset`.
inline Outline placed(Outline outline, Vec2 offset, double degrees) {
    const double a = degrees * std::numbers::pi / 180.0;
    const double c = std::cos(a), s = std::sin(a);
    for (Vec2& p : outline.points)
        p = offset + Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    return outline;
}

/// Body, head, arms, legs: six strokes, each overlapping the body. `samples` scales the point
/// count of every stroke.
inline std::vector<Outline> figureStrokes(int samples = 1) {
    return {
        ellipse(50, 80, 120 * samples),
        circle(32, 80 * samples, Vec2(0, 105)),
        placed(capsule(90, 12, 20 * samples, 40 * samples), Vec2(-85, 35), -20),
        placed(capsule(90, 12, 20 * samples, 40 * samples), Vec2(85, 35), 20),
        placed(capsule(100, 15, 20 * samples, 40 * samples), Vec2(-35, -125), 75),
        placed(capsule(100, 15, 20 * samples, 40 * samples), Vec2(35, -125), 105),
    };
}

/// A tail for the figure: a long strip off the body's side, overlapping it.
inline Outline tailStroke() {
    return placed(capsule(160, 10, 20, 60), Vec2(120, -60), -30);
}

}  // namespace inkrig::test
