#include "inkrig/geometry/types.h"

namespace inkrig::geometry {

double signedArea2(const std::vector<Vec2>& polygon) {
    double sum = 0.0;
    const size_t n = polygon.size();
    for (size_t i = 0; i < n; ++i) {
        const Vec2& a = polygon[i];
        const Vec2& b = polygon[(i + 1) % n];
        sum += a.x() * b.y() - a.y() * b.x();
    }
    return sum;
}

}  // namespace inkrig::geometry
