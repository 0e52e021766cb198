#include "polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace inkrig::geometry {

double closedPolylineLength(const std::vector<Vec2>& polygon) {
    double length = 0.0;
    for (size_t i = 0; i < polygon.size(); ++i)
        length += (polygon[(i + 1) % polygon.size()] - polygon[i]).norm();
    return length;
}

std::vector<Vec2> resampleClosedPolyline(const std::vector<Vec2>& polygon, double spacing,
                                         int minSamples) {
    const size_t n = polygon.size();
    std::vector<double> cumulative(n + 1, 0.0);
    for (size_t i = 0; i < n; ++i)
        cumulative[i + 1] = cumulative[i] + (polygon[(i + 1) % n] - polygon[i]).norm();
    const double length = cumulative[n];
    const int count = std::max(minSamples, static_cast<int>(std::lround(length / spacing)));
    const double step = length / count;
    std::vector<Vec2> samples;
    samples.reserve(count);
    size_t segment = 0;
    for (int k = 0; k < count; ++k) {
        const double target = k * step;
        while (segment + 1 < n && cumulative[segment + 1] <= target)
            ++segment;
        const double span = cumulative[segment + 1] - cumulative[segment];
        const double t = span > 0.0 ? (target - cumulative[segment]) / span : 0.0;
        samples.push_back(polygon[segment] + t * (polygon[(segment + 1) % n] - polygon[segment]));
    }
    return samples;
}

bool polygonContains(const std::vector<Vec2>& polygon, const Vec2& p) {
    bool inside = false;
    const size_t n = polygon.size();
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2& a = polygon[i];
        const Vec2& b = polygon[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
            inside = !inside;
    }
    return inside;
}

}  // namespace inkrig::geometry
