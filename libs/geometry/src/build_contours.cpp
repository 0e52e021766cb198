#include "inkrig/geometry/build_contours.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>

#include <clipper.hpp>

#include "format.h"
#include "inkrig/geometry/find_self_intersection.h"
#include "inkrig/geometry/nearest_sample_tree.h"
#include "polyline.h"

namespace inkrig::geometry {
namespace {

namespace cl = ClipperLib;

constexpr double kTaubinLambda = 0.5;
constexpr double kTaubinMu = -0.53;
constexpr int kMaxSpacingRefinements = 3;

std::string outlineName(int index) {
    return "outline " + std::to_string(index + 1);
}

// Clipper works on integers; map the sketch into ±2^30 so its fast 64-bit path applies.
struct IntegerFrame {
    Vec2 center;
    double scale = 1.0;
    cl::IntPoint toInt(const Vec2& p) const {
        const Vec2 q = (p - center) * scale;
        return {static_cast<cl::cInt>(std::llround(q.x())),
                static_cast<cl::cInt>(std::llround(q.y()))};
    }
    Vec2 toSketch(const cl::IntPoint& p) const {
        return center + Vec2(static_cast<double>(p.X), static_cast<double>(p.Y)) / scale;
    }
};

Result<std::vector<Vec2>> cleanOutline(const Outline& outline, const std::string& name,
                                       double tolerance) {
    std::vector<Vec2> points;
    points.reserve(outline.points.size());
    for (size_t i = 0; i < outline.points.size(); ++i) {
        const Vec2& p = outline.points[i];
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
            return fail(ErrorCode::InvalidParameter,
                        name + ", point " + std::to_string(i + 1) + " is not a finite number");
        if (!(std::abs(p.x()) <= kMaxSketchCoordinate && std::abs(p.y()) <= kMaxSketchCoordinate))
            return fail(ErrorCode::InvalidParameter,
                        name + ", point " + std::to_string(i + 1) + " is " + pointText(p) +
                            ": coordinates are at most ±10^7 sketch units");
        if (points.empty() || (p - points.back()).norm() > tolerance)
            points.push_back(p);
    }
    while (points.size() > 1 && (points.front() - points.back()).norm() <= tolerance)
        points.pop_back();
    if (points.size() < 3)
        return fail(ErrorCode::TooFewPoints, name + " has " + std::to_string(points.size()) +
                                                 " distinct point(s); an outline needs at least 3");
    // All points on (or within rounding of) one line: nothing to inflate. Tested before the
    // crossing test, which would call the doubled-back line a crossing.
    size_t far = 0;
    for (size_t i = 1; i < points.size(); ++i)
        if ((points[i] - points[0]).squaredNorm() > (points[far] - points[0]).squaredNorm())
            far = i;
    const Vec2 axis = (points[far] - points[0]).normalized();
    double width = 0.0;
    for (const Vec2& p : points)
        width = std::max(width,
                         std::abs(axis.x() * (p - points[0]).y() - axis.y() * (p - points[0]).x()));
    const double length = (points[far] - points[0]).norm();
    if (width <= 1e-6 * length)
        return fail(ErrorCode::ZeroArea, name + " encloses no area: its points lie on a line");
    const std::vector<Vec2> single[] = {points};
    if (auto crossing = findSelfIntersection(single))
        return fail(ErrorCode::SelfIntersection,
                    name + " crosses itself near " + pointText(crossing->position) +
                        "; draw it as one loop that does not cross itself");
    return points;
}

void taubinSmooth(std::vector<Vec2>& loop, int passes) {
    const size_t n = loop.size();
    std::vector<Vec2> next(n);
    for (int pass = 0; pass < 2 * passes; ++pass) {
        const double factor = pass % 2 == 0 ? kTaubinLambda : kTaubinMu;
        for (size_t i = 0; i < n; ++i) {
            const Vec2 mean = 0.5 * (loop[(i + n - 1) % n] + loop[(i + 1) % n]);
            next[i] = loop[i] + factor * (mean - loop[i]);
        }
        loop.swap(next);
    }
}

struct UnitedRegion {
    std::vector<std::vector<Vec2>> loops;  // outer first, then holes (raw, from Clipper)
    std::vector<int> outlines;
};

struct Union {
    std::vector<UnitedRegion> regions;
    int holesFilled = 0;
};

// What uniting the outlines costs Clipper: its sweep walks, at every vertex's scan line, the
// edges that line crosses, so nested or stacked outlines cost their points times their depth
// (1 000 crossing rings of 1 000 points: 1.4e9, 12 s). The sum over the vertices of the edges
// their horizontal line crosses, in O(n log n).
double scanlineWork(const std::vector<std::vector<Vec2>>& loops) {
    std::vector<double> low, high, ys;
    for (const std::vector<Vec2>& loop : loops)
        for (size_t i = 0; i < loop.size(); ++i) {
            const double a = loop[i].y(), b = loop[(i + 1) % loop.size()].y();
            low.push_back(std::min(a, b));
            high.push_back(std::max(a, b));
            ys.push_back(a);
        }
    std::ranges::sort(low);
    std::ranges::sort(high);
    std::ranges::sort(ys);
    double work = 0.0;
    size_t started = 0, ended = 0;
    for (double y : ys) {
        while (started < low.size() && low[started] <= y)
            ++started;
        while (ended < high.size() && high[ended] <= y)
            ++ended;
        work += double(started - ended);
    }
    return work;
}

Union uniteOutlines(const std::vector<std::vector<Vec2>>& cleaned, const std::vector<bool>& isHole,
                    bool fillHoles) {
    // One outline is its own union: it was checked to be simple.
    if (cleaned.size() == 1 && !isHole[0])
        return Union{{UnitedRegion{{cleaned[0]}, {0}}}, 0};
    Eigen::AlignedBox2d box;
    for (const auto& polygon : cleaned)
        for (const Vec2& p : polygon)
            box.extend(p);
    IntegerFrame frame;
    frame.center = box.center();
    frame.scale = double(1 << 29) / std::max(box.sizes().maxCoeff(), 1e-300);

    // Every outline counts once with the non-zero rule: outers wind +1, holes −1.
    cl::Paths paths;
    for (size_t i = 0; i < cleaned.size(); ++i) {
        cl::Path path;
        for (const Vec2& p : cleaned[i])
            path.push_back(frame.toInt(p));
        if (cl::Orientation(path) == isHole[i])
            std::reverse(path.begin(), path.end());
        paths.push_back(std::move(path));
    }
    cl::Clipper clipper;
    // Not StrictlySimple: it costs a millisecond on a lobster-size union, and a loop that
    // touches itself is caught after resampling (findSelfIntersection) anyway.
    clipper.AddPaths(paths, cl::ptSubject, true);
    cl::PolyTree tree;
    clipper.Execute(cl::ctUnion, tree, cl::pftNonZero, cl::pftNonZero);

    auto toSketch = [&](const cl::Path& path) {
        std::vector<Vec2> loop;
        loop.reserve(path.size());
        for (const auto& p : path)
            loop.push_back(frame.toSketch(p));
        return loop;
    };
    Union result;
    std::vector<const cl::PolyNode*> outers;
    for (const cl::PolyNode* node : tree.Childs)
        outers.push_back(node);
    for (size_t k = 0; k < outers.size(); ++k) {
        const cl::PolyNode* outer = outers[k];
        UnitedRegion region;
        region.loops.push_back(toSketch(outer->Contour));
        for (const cl::PolyNode* hole : outer->Childs) {
            if (fillHoles) {
                ++result.holesFilled;  // and islands inside it are covered by the fill
                continue;
            }
            region.loops.push_back(toSketch(hole->Contour));
            for (const cl::PolyNode* island : hole->Childs)
                outers.push_back(island);
        }
        for (size_t i = 0; i < cleaned.size(); ++i) {
            if (isHole[i])
                continue;
            if (cl::PointInPolygon(frame.toInt(cleaned[i].front()), outer->Contour) != 0)
                region.outlines.push_back(static_cast<int>(i));
        }
        result.regions.push_back(std::move(region));
    }
    return result;
}

Shape resampleRegion(const UnitedRegion& region, const std::vector<std::vector<Vec2>>& cleaned,
                     double spacing, int smoothingPasses) {
    Shape shape;
    for (int outline : region.outlines)
        shape.sources.push_back({outline, cleaned[outline]});
    for (size_t l = 0; l < region.loops.size(); ++l) {
        std::vector<Vec2> loop = resampleClosedPolyline(region.loops[l], spacing, kMinLoopSamples);
        taubinSmooth(loop, smoothingPasses);
        const bool outer = l == 0;
        if ((signedArea2(loop) > 0) != outer)
            std::reverse(loop.begin(), loop.end());
        shape.loops.push_back(std::move(loop));
    }
    // Which outline each sample came from: the nearest point of the outlines, each outline
    // densified to a quarter of the spacing so that its nearest point is as good as its
    // nearest edge (a k-d tree: the samples × outline edges search took milliseconds).
    std::unique_ptr<NearestSampleTree> nearestSource;
    if (shape.sources.size() > 1) {
        std::vector<Vec2> points;
        std::vector<int> labels;
        for (size_t s = 0; s < shape.sources.size(); ++s) {
            const auto& polygon = shape.sources[s].polygon;
            for (size_t i = 0; i < polygon.size(); ++i) {
                const Vec2& a = polygon[i];
                const Vec2& b = polygon[(i + 1) % polygon.size()];
                const int pieces =
                    std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.25 * spacing))));
                for (int k = 0; k < pieces; ++k) {
                    points.push_back(a + (b - a) * (double(k) / pieces));
                    labels.push_back(static_cast<int>(s));
                }
            }
        }
        nearestSource = std::make_unique<NearestSampleTree>(points, labels);
    }
    for (const auto& loop : shape.loops) {
        std::vector<int> sources(loop.size(), 0);
        if (nearestSource)
            for (size_t i = 0; i < loop.size(); ++i)
                sources[i] = nearestSource->nearestLabel(loop[i]);
        shape.sampleSource.push_back(std::move(sources));
    }
    return shape;
}

}  // namespace

Result<void> validateInflationParams(const InflationParams& params) {
    auto bad = [](std::string what) { return fail(ErrorCode::InvalidParameter, std::move(what)); };
    if (!(params.spacing >= 0.0) || !std::isfinite(params.spacing))
        return bad("spacing must be a positive number (or 0 for automatic), got " +
                   numberText(params.spacing));
    if (!(params.relativeSpacing > 0.0 && params.relativeSpacing <= 0.2))
        return bad("relative spacing must be in (0, 0.2], got " +
                   numberText(params.relativeSpacing));
    if (params.smoothingPasses < 0 || params.smoothingPasses > 20)
        return bad("smoothing passes must be in [0, 20], got " +
                   std::to_string(params.smoothingPasses));
    if (params.rings < 2 || params.rings > 64)
        return bad("rings per cross-section must be in [2, 64], got " +
                   std::to_string(params.rings));
    if (!(params.amount > 0.0 && params.amount <= 10.0))
        return bad("inflation amount must be in (0, 10], got " + numberText(params.amount));
    return {};
}

std::vector<int> Shape::sourcesContaining(const Vec2& p) const {
    std::vector<int> result;
    for (size_t s = 0; s < sources.size(); ++s)
        if (polygonContains(sources[s].polygon, p))
            result.push_back(static_cast<int>(s));
    return result;
}

Result<void> checkOutline(const Outline& outline, const std::string& name) {
    Eigen::AlignedBox2d box;
    for (const Vec2& p : outline.points)
        if (p.allFinite())
            box.extend(p);
    const double diagonal = box.isEmpty() ? 0.0 : box.diagonal().norm();
    if (auto polygon = cleanOutline(outline, name, 1e-9 * diagonal); !polygon)
        return std::unexpected(polygon.error());
    return {};
}

Result<ContourSet> buildContours(std::span<const Outline> outlines, const InflationParams& params) {
    if (auto valid = validateInflationParams(params); !valid)
        return std::unexpected(valid.error());
    if (outlines.empty())
        return fail(ErrorCode::EmptyInput, "there is no outline to inflate");
    if (outlines.size() > size_t(kMaxOutlines))
        return fail(ErrorCode::TooLarge, "the drawing has " + std::to_string(outlines.size()) +
                                             " outlines; Inkrig takes at most " +
                                             std::to_string(kMaxOutlines));
    long long points = 0;
    for (const Outline& outline : outlines)
        points += static_cast<long long>(outline.points.size());
    if (points > kMaxOutlinePoints)
        return fail(ErrorCode::TooLarge, "the outlines have " + std::to_string(points) +
                                             " points; Inkrig takes at most " +
                                             std::to_string(kMaxOutlinePoints) +
                                             " (simplify the drawing)");

    Eigen::AlignedBox2d box;
    for (const Outline& outline : outlines)
        for (const Vec2& p : outline.points)
            if (p.allFinite())
                box.extend(p);
    const double diagonal = box.isEmpty() ? 0.0 : box.diagonal().norm();
    const double tolerance = 1e-9 * diagonal;

    ContourSet result;
    std::vector<std::vector<Vec2>> cleaned;
    std::vector<bool> isHole;
    size_t removedPoints = 0;
    for (int i = 0; i < static_cast<int>(outlines.size()); ++i) {
        auto polygon = cleanOutline(outlines[i], outlineName(i), tolerance);
        if (!polygon)
            return std::unexpected(polygon.error());
        removedPoints += outlines[i].points.size() - polygon->size();
        cleaned.push_back(std::move(*polygon));
        isHole.push_back(outlines[i].hole);
    }
    if (removedPoints > 1)  // a closing point that repeats the first is expected
        result.warnings.push_back(
            {WarningCode::DuplicatePoints,
             "removed " + std::to_string(removedPoints) + " repeated points"});

    // The work is at most the points times the edges: below the bound, nothing to count.
    size_t edges = 0;
    for (const auto& polygon : cleaned)
        edges += polygon.size();
    if (const double work = double(edges) * double(edges) > kMaxUnionWork ? scanlineWork(cleaned)
                                                                             : 0.0;
        work > kMaxUnionWork) {
        char depth[32];
        std::snprintf(depth, sizeof depth, "%.0f", work / double(std::max<long long>(points, 1)));
        return fail(ErrorCode::TooLarge,
                    std::string("the outlines lie too many on top of each other to unite: a "
                                "horizontal line through a point crosses ") +
                        depth +
                        " edges on average, and uniting them would take minutes (draw "
                        "fewer outlines over one another, or with fewer points)");
    }
    Union united = uniteOutlines(cleaned, isHole, params.fillHoles);
    if (united.regions.empty())
        return fail(ErrorCode::ZeroArea, "the outlines enclose no area (holes cover everything)");
    if (united.regions.size() > size_t(kMaxShapes))
        return fail(ErrorCode::TooLarge,
                    "the outlines make " + std::to_string(united.regions.size()) +
                        " separate shapes; Inkrig builds at most " + std::to_string(kMaxShapes) +
                        " (join the pieces that belong together, or make several projects)");
    if (united.holesFilled > 0)
        result.warnings.push_back({WarningCode::HolesFilled,
                                   "filled " + std::to_string(united.holesFilled) +
                                       (united.holesFilled == 1 ? " hole" : " holes") +
                                       " inside the outline (keep them with fillHoles = false)"});
    for (const UnitedRegion& region : united.regions) {
        if (region.outlines.size() < 2)
            continue;
        std::string names;
        for (size_t k = 0; k < region.outlines.size(); ++k)
            names += (k == 0                            ? ""
                      : k + 1 == region.outlines.size() ? " and "
                                                        : ", ") +
                     std::to_string(region.outlines[k] + 1);
        result.warnings.push_back(
            {WarningCode::OutlinesMerged,
             "outlines " + names + " overlap and were united into one shape"});
    }

    // Each shape is sampled relative to its own size, so a small separate piece (an eye, a
    // lamp's neck) keeps its corners as well as the main body does.
    const bool automatic = params.spacing == 0.0;
    std::vector<double> perimeters, spacings;
    double drawingSamples = 0.0;  // what the shapes need at their first spacing
    for (const UnitedRegion& region : united.regions) {
        Eigen::AlignedBox2d regionBox;
        for (const Vec2& p : region.loops[0])
            regionBox.extend(p);
        perimeters.push_back(0.0);
        for (const auto& loop : region.loops)
            perimeters.back() += closedPolylineLength(loop);
        spacings.push_back(automatic ? params.relativeSpacing * regionBox.diagonal().norm()
                                     : params.spacing);
        drawingSamples += perimeters.back() / spacings.back();
    }
    auto tooManySamples = [&](double samples) {
        char count[32];
        std::snprintf(count, sizeof count, samples < 1e12 ? "%.0f" : "%.3g", samples);
        return fail(ErrorCode::TooLarge, "the drawing's " + std::to_string(united.regions.size()) +
                                             " shapes need " + count +
                                             " contour samples in all; Inkrig builds at most " +
                                             std::to_string(kMaxDrawingSamples) +
                                             " (fewer or simpler pieces, or a larger spacing)");
    };
    // Every shape alone within its bound (below), the shapes together within theirs.
    bool eachWithin = true;
    for (size_t r = 0; r < perimeters.size(); ++r)
        eachWithin = eachWithin && perimeters[r] / spacings[r] <= kMaxContourSamples;
    if (eachWithin && drawingSamples > kMaxDrawingSamples)
        return tooManySamples(drawingSamples);
    for (size_t r = 0; r < united.regions.size(); ++r) {
        const UnitedRegion& region = united.regions[r];
        const double perimeter = perimeters[r];
        double spacing = spacings[r];
        for (int attempt = 0;; ++attempt) {
            if (perimeter / spacing > kMaxContourSamples) {
                // The count as a number, not a cast: 1e-300 would overflow any integer.
                char count[32], asked[32];
                const double samples = perimeter / spacing;
                std::snprintf(count, sizeof count, samples < 1e12 ? "%.0f" : "%.3g", samples);
                std::snprintf(asked, sizeof asked, "%.4g", spacing);
                return fail(ErrorCode::InvalidParameter, std::string("spacing ") + asked +
                                                             " would need " + count +
                                                             " contour samples; the limit is " +
                                                             std::to_string(kMaxContourSamples));
            }
            if (attempt > 0) {  // a thin part halved the spacing: twice the samples
                drawingSamples += 0.5 * perimeter / spacing;
                if (drawingSamples > kMaxDrawingSamples)
                    return tooManySamples(drawingSamples);
            }
            Shape shape = resampleRegion(region, cleaned, spacing, params.smoothingPasses);
            const auto crossing = findSelfIntersection(shape.loops);
            if (!crossing) {
                shape.spacing = spacing;
                result.shapes.push_back(std::move(shape));
                break;
            }
            if (!automatic || attempt == kMaxSpacingRefinements)
                return fail(ErrorCode::OutlineTooThin,
                            "near " + pointText(crossing->position) +
                                " the outline is thinner than the sample spacing " +
                                numberText(spacing) + "; use a smaller spacing or widen that part");
            spacing *= 0.5;
            result.warnings.push_back(
                {WarningCode::SpacingReduced, "a part near " + pointText(crossing->position) +
                                                  " is thin: sample spacing reduced to " +
                                                  numberText(spacing)});
        }
    }
    std::stable_sort(result.shapes.begin(), result.shapes.end(),
                     [](const Shape& a, const Shape& b) {
                         return signedArea2(a.loops[0]) > signedArea2(b.loops[0]);
                     });
    return result;
}

}  // namespace inkrig::geometry
