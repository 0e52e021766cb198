#pragma once

#include <cmath>
#include <numbers>

#include "inkrig/geometry/types.h"

// Outlines with known geometry for the core tests.
namespace inkrig::test {

using geometry::Outline;
using geometry::Vec2;

inline Outline ellipse(double rx, double ry, int n = 200, Vec2 center = Vec2(0, 0),
                       bool clockwise = false) {
    Outline o;
    for (int i = 0; i < n; ++i) {
        const double t = 2 * std::numbers::pi * i / n * (clockwise ? -1 : 1);
        o.points.push_back(center + Vec2(rx * std::cos(t), ry * std::sin(t)));
    }
    return o;
}

inline Outline circle(double r, int n = 200, Vec2 center = Vec2(0, 0)) {
    return ellipse(r, r, n, center);
}

// A star with rounded arms: radius r0 + r1 cos(arms·t).
inline Outline star(int arms, double r0 = 100, double r1 = 60, int n = 400) {
    Outline o;
    for (int i = 0; i < n; ++i) {
        const double t = 2 * std::numbers::pi * i / n;
        const double r = r0 + r1 * std::cos(arms * t);
        o.points.push_back(Vec2(r * std::cos(t), r * std::sin(t)));
    }
    return o;
}

// A stadium: a strip of half-width w and straight length l, with round ends.
inline Outline capsule(double l, double w, int perEnd = 60, int perSide = 120) {
    Outline o;
    for (int i = 0; i < perSide; ++i)
        o.points.push_back(Vec2(-l / 2 + l * i / perSide, -w));
    for (int i = 0; i < perEnd; ++i) {
        const double t = -std::numbers::pi / 2 + std::numbers::pi * i / perEnd;
        o.points.push_back(Vec2(l / 2 + w * std::cos(t), w * std::sin(t)));
    }
    for (int i = 0; i < perSide; ++i)
        o.points.push_back(Vec2(l / 2 - l * i / perSide, w));
    for (int i = 0; i < perEnd; ++i) {
        const double t = std::numbers::pi / 2 + std::numbers::pi * i / perEnd;
        o.points.push_back(Vec2(-l / 2 + w * std::cos(t), w * std::sin(t)));
    }
    return o;
}

inline Outline polygon(std::initializer_list<Vec2> points) {
    Outline o;
    o.points.assign(points.begin(), points.end());
    return o;
}

// A figure eight drawn in one stroke: it crosses itself at the origin.
inline Outline figureEight(int n = 200) {
    Outline o;
    for (int i = 0; i < n; ++i) {
        const double t = 2 * std::numbers::pi * i / n;
        o.points.push_back(Vec2(100 * std::sin(t), 60 * std::sin(2 * t)));
    }
    return o;
}

}  // namespace inkrig::test
