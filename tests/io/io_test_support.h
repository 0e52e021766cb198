#pragma once

#include <cmath>
#include <vector>

#include <QString>

#include "inkrig/geometry/find_self_intersection.h"
#include "inkrig/io/outline_file.h"

namespace inkrig::io::test {

inline int countPieces(const OutlineFile& file) {
    int n = 0;
    for (const auto& outline : file.outlines)
        n += outline.hole ? 0 : 1;
    return n;
}

inline int countHoles(const OutlineFile& file) {
    return static_cast<int>(file.outlines.size()) - countPieces(file);
}

inline int countPoints(const OutlineFile& file) {
    int n = 0;
    for (const auto& outline : file.outlines)
        n += static_cast<int>(outline.points.size());
    return n;
}

/// Unsigned area of one outline, sketch units squared.
inline double areaOf(const geometry::Outline& outline) {
    return std::abs(0.5 * geometry::signedArea2(outline.points));
}

/// Filled area: pieces minus holes, sketch units squared.
inline double filledArea(const OutlineFile& file) {
    double area = 0.0;
    for (const auto& outline : file.outlines) {
        const double a = std::abs(0.5 * geometry::signedArea2(outline.points));
        area += outline.hole ? -a : a;
    }
    return area;
}

inline bool hasWarning(const OutlineFile& file, WarningCode code) {
    for (const auto& warning : file.warnings)
        if (warning.code == code)
            return true;
    return false;
}

/// Empty when the traced outlines are simple and pairwise disjoint, pieces counter-clockwise
/// and holes clockwise, and every hole follows its piece; else what is wrong.
inline QString checkTracedOutlines(const OutlineFile& file) {
    std::vector<std::vector<geometry::Vec2>> loops;
    for (size_t i = 0; i < file.outlines.size(); ++i) {
        const auto& outline = file.outlines[i];
        if (outline.points.size() < 3)
            return QString("outline %1 has under 3 points").arg(i);
        const double area = geometry::signedArea2(outline.points);
        if (outline.hole && area >= 0)
            return QString("hole %1 is not clockwise").arg(i);
        if (!outline.hole && area <= 0)
            return QString("piece %1 is not counter-clockwise").arg(i);
        if (i == 0 && outline.hole)
            return "the first outline is a hole";
        loops.push_back(outline.points);
    }
    if (auto crossing = geometry::findSelfIntersection(loops))
        return QString("outlines %1 and %2 meet near (%3, %4)")
            .arg(crossing->loopA)
            .arg(crossing->loopB)
            .arg(crossing->position.x())
            .arg(crossing->position.y());
    return {};
}

}  // namespace inkrig::io::test
