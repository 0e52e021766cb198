#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "inkrig/geometry/types.h"

namespace inkrig::geometry {

// Numbers in user-facing messages: short, but precise enough for small sketch units.
inline std::string numberText(double v) {
    if (std::abs(v) < 5e-10)
        v = 0.0;  // rounding noise, not a coordinate anyone drew
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", v);
    return buffer;
}

inline std::string pointText(const Vec2& p) {
    // Appended piece by piece: `"(" + std::string` trips GCC 12's -Wrestrict false positive.
    std::string text = "(";
    text += numberText(p.x());
    text += ", ";
    text += numberText(p.y());
    text += ")";
    return text;
}

}  // namespace inkrig::geometry
