#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "inkrig/geometry/build_contours.h"
#include "inkrig/geometry/find_self_intersection.h"
#include "synthetic_shapes.h"

using namespace inkrig;
using namespace inkrig::geometry;
using namespace inkrig::test;

class TestContours : public QObject {
    Q_OBJECT

private:
    static Result<ContourSet> build(std::vector<Outline> outlines, InflationParams params = {}) {
        return buildContours(outlines, params);
    }
    static bool hasWarning(const ContourSet& set, WarningCode code) {
        return std::any_of(set.warnings.begin(), set.warnings.end(),
                           [&](const Warning& w) { return w.code == code; });
    }

private slots:
    void resamplesUniformlyCounterClockwise() {
        InflationParams params;
        params.spacing = 5.0;
        params.smoothingPasses = 0;
        auto set = build({ellipse(100, 50, 37, Vec2(0, 0), /*clockwise=*/true)}, params);
        QVERIFY2(set, set ? "" : set.error().message.c_str());
        QCOMPARE(set->shapes.size(), size_t(1));
        const auto& loop = set->shapes[0].loops[0];
        QVERIFY(signedArea2(loop) > 0);
        QCOMPARE(set->shapes[0].spacing, 5.0);
        for (size_t i = 0; i < loop.size(); ++i) {
            const double d = (loop[(i + 1) % loop.size()] - loop[i]).norm();
            QVERIFY2(d > 4.0 && d < 5.5, qPrintable(QString::number(d)));
        }
    }

    void automaticSpacingFollowsSize() {
        auto small = build({circle(10)});
        auto large = build({circle(1000)});
        QVERIFY(small && large);
        QCOMPARE(small->shapes[0].loops[0].size(), large->shapes[0].loops[0].size());
        QVERIFY(std::abs(large->shapes[0].spacing / small->shapes[0].spacing - 100.0) < 1e-6);
    }

    void removesRepeatedPointsAndClosingPoint() {
        Outline o = polygon({{0, 0}, {0, 0}, {100, 0}, {100, 100}, {100, 100}, {0, 100}, {0, 0}});
        auto set = build({o});
        QVERIFY(set);
        QVERIFY(hasWarning(*set, WarningCode::DuplicatePoints));
        QCOMPARE(set->shapes[0].sources[0].polygon.size(), size_t(4));
    }

    void smoothingKeepsTheOutline() {
        auto set = build({circle(100)});
        QVERIFY(set);
        for (const Vec2& p : set->shapes[0].loops[0])
            QVERIFY(std::abs(p.norm() - 100.0) < 0.5);
    }

    void emptyInputFails() {
        auto set = build({});
        QVERIFY(!set);
        QCOMPARE(set.error().code, ErrorCode::EmptyInput);
    }

    void tooFewPointsFails() {
        auto set = build({polygon({{0, 0}, {10, 0}, {10, 0}})});
        QVERIFY(!set);
        QCOMPARE(set.error().code, ErrorCode::TooFewPoints);
        QVERIFY(set.error().message.find("outline 1") != std::string::npos);
    }

    void zeroAreaFails() {
        auto set = build({polygon({{0, 0}, {10, 10}, {20, 20}, {30, 30}})});
        QVERIFY(!set);
        QCOMPARE(set.error().code, ErrorCode::ZeroArea);
    }

    void selfCrossingFailsAndSaysWhere() {
        auto set = build({circle(50, 100, Vec2(500, 500)), figureEight()});
        QVERIFY(!set);
        QCOMPARE(set.error().code, ErrorCode::SelfIntersection);
        QVERIFY2(set.error().message.find("outline 2") != std::string::npos,
                 set.error().message.c_str());
        QVERIFY2(set.error().message.find("(0, 0)") != std::string::npos,
                 set.error().message.c_str());
    }

    void bowTieFails() {
        auto set = build({polygon({{0, 0}, {100, 100}, {100, 0}, {0, 100}})});
        QVERIFY(!set);
        QCOMPARE(set.error().code, ErrorCode::SelfIntersection);
        QVERIFY2(set.error().message.find("(50, 50)") != std::string::npos,
                 set.error().message.c_str());
    }

    void spikeFails() {
        // Goes out along a line and straight back: the outline folds onto itself.
        auto set = build(
            {polygon({{0, 0}, {100, 0}, {100, 100}, {50, 100}, {50, 150}, {50, 100}, {0, 100}})});
        QVERIFY(!set);
        QCOMPARE(set.error().code, ErrorCode::SelfIntersection);
    }

    void nonFiniteCoordinateFails() {
        auto set = build({polygon({{0, 0}, {100, 0}, {std::nan(""), 100}})});
        QVERIFY(!set);
        QCOMPARE(set.error().code, ErrorCode::InvalidParameter);
    }

    // Finite but absurd: a square of side 10^300 overflowed its own diagonal and came out as
    // "1 distinct point"; it is refused at the point, as is anything past ±10^7.
    void coordinateBeyondTheBoundFails() {
        for (const double far : {1e300, -2e7}) {
            auto set = build({polygon({{0, 0}, {far, 0}, {far, far}, {0, far}})});
            QVERIFY(!set);
            QCOMPARE(set.error().code, ErrorCode::InvalidParameter);
            QVERIFY2(set.error().message.find("outline 1, point 2") != std::string::npos &&
                         set.error().message.find("at most ±10^7") != std::string::npos,
                     set.error().message.c_str());
        }
        QVERIFY(build({polygon({{0, 0}, {9e6, 0}, {9e6, 9e6}, {0, 9e6}})}));
    }

    // A drawing's size is bounded before the work: separate shapes, outlines and points.
    void tooLargeDrawingsAreRefused() {
        std::vector<Outline> squares;
        for (int i = 0; i <= kMaxShapes; ++i)
            squares.push_back(
                polygon({{30.0 * i, 0}, {30.0 * i + 10, 0}, {30.0 * i + 10, 10}, {30.0 * i, 10}}));
        auto set = build(squares);
        QVERIFY(!set);
        QCOMPARE(set.error().code, ErrorCode::TooLarge);
        QVERIFY2(set.error().message.find("1001 separate shapes") != std::string::npos,
                 set.error().message.c_str());
        squares.pop_back();
        QVERIFY(build(squares));
        const std::vector<Outline> specks(size_t(kMaxOutlines) + 1, squares.front());
        set = build(specks);
        QVERIFY(!set);
        QVERIFY(set.error().message.find("10001 outlines") != std::string::npos);
        set = build({circle(100, int(kMaxOutlinePoints) + 1)});
        QVERIFY(!set);
        QCOMPARE(set.error().code, ErrorCode::TooLarge);
        QVERIFY(set.error().message.find("1000001 points") != std::string::npos);

        // Seven shapes each within the per-shape bound make more samples than a drawing may
        // have: refused before any is resampled.
        InflationParams fine;
        fine.spacing = 1.0;
        std::vector<Outline> large;
        for (int i = 0; i < 7; ++i) {
            const double x = 20000.0 * i, side = 12500.0;  // 50 000 samples each
            large.push_back(polygon({{x, 0}, {x + side, 0}, {x + side, side}, {x, side}}));
        }
        set = build(large, fine);
        QVERIFY(!set);
        QCOMPARE(set.error().code, ErrorCode::TooLarge);
        QVERIFY2(set.error().message.find("contour samples in all") != std::string::npos,
                 set.error().message.c_str());
        large.resize(1);
        QVERIFY(build(large, fine));

        // A thousand rings on top of one another, each crossing its neighbours: uniting them
        // would take Clipper minutes; refused from the work counted first.
        std::vector<Outline> rings;
        for (int r = 0; r < 1000; ++r) {
            Outline ring;
            for (int k = 0; k < 600; ++k) {
                const double a = 2.0 * std::numbers::pi * k / 600, radius = 100.0 + r;
                ring.points.push_back(
                    Vec2(radius * std::cos(a) + (k % 2 ? 0.7 : -0.7), radius * std::sin(a)));
            }
            rings.push_back(std::move(ring));
        }
        set = build(rings);
        QVERIFY(!set);
        QCOMPARE(set.error().code, ErrorCode::TooLarge);
        QVERIFY2(set.error().message.find("too many on top of each other") != std::string::npos,
                 set.error().message.c_str());
        rings.resize(50);  // fifty rings unite into one shape
        QVERIFY(build(rings));
    }

    void invalidParametersFail_data() {
        QTest::addColumn<int>("which");
        QTest::newRow("negative spacing") << 0;
        QTest::newRow("one ring") << 1;
        QTest::newRow("zero amount") << 2;
        QTest::newRow("relative spacing too large") << 3;
        QTest::newRow("too many samples") << 4;
    }
    void invalidParametersFail() {
        QFETCH(int, which);
        InflationParams params;
        if (which == 0)
            params.spacing = -1;
        if (which == 1)
            params.rings = 1;
        if (which == 2)
            params.amount = 0;
        if (which == 3)
            params.relativeSpacing = 0.5;
        if (which == 4)
            params.spacing = 1e-6;
        auto set = build({circle(100)}, params);
        QVERIFY(!set);
        QCOMPARE(set.error().code, ErrorCode::InvalidParameter);
    }

    // A square with a thin L-shaped slit cut in from the top: where the slit opens, the
    // resampled chords of its two walls cross when it is much thinner than the spacing.
    static Outline slit(double width) {
        const double w = 100 + width;
        return polygon({{0, 0},
                        {300, 0},
                        {300, 300},
                        {w, 300},
                        {w, w},
                        {250, w},
                        {250, 100},
                        {100, 100},
                        {100, 300},
                        {0, 300}});
    }

    void thinPartWithExplicitSpacingFails() {
        InflationParams params;
        params.spacing = 20;
        auto set = build({slit(1)}, params);
        QVERIFY(!set);
        QCOMPARE(set.error().code, ErrorCode::OutlineTooThin);
        QVERIFY2(set.error().message.find("spacing 20") != std::string::npos,
                 set.error().message.c_str());
    }

    void thinPartWithAutomaticSpacingRefines() {
        auto set = build({slit(0.2)});
        QVERIFY2(set, set ? "" : set.error().message.c_str());
        QVERIFY(hasWarning(*set, WarningCode::SpacingReduced));
        QVERIFY(!findSelfIntersection(set->shapes[0].loops));
    }

    void overlappingOutlinesUnite() {
        auto set = build({circle(100), circle(60, 200, Vec2(140, 0))});
        QVERIFY(set);
        QCOMPARE(set->shapes.size(), size_t(1));
        const Shape& shape = set->shapes[0];
        QCOMPARE(shape.sources.size(), size_t(2));
        QVERIFY(hasWarning(*set, WarningCode::OutlinesMerged));
        // Samples remember their outline: left of the overlap is the first, right the second.
        for (size_t i = 0; i < shape.loops[0].size(); ++i) {
            const Vec2& p = shape.loops[0][i];
            const int outline = shape.sources[shape.sampleSource[0][i]].outline;
            if (p.x() < 50)
                QCOMPARE(outline, 0);
            if (p.x() > 110)
                QCOMPARE(outline, 1);
        }
        QCOMPARE(shape.sourcesContaining(Vec2(-50, 0)).size(), size_t(1));
        QCOMPARE(shape.sourcesContaining(Vec2(80, 0)).size(), size_t(2));
    }

    void disjointOutlinesStaySeparate() {
        auto set = build({circle(40, 100, Vec2(300, 0)), circle(100)});
        QVERIFY(set);
        QCOMPARE(set->shapes.size(), size_t(2));
        QCOMPARE(set->shapes[0].sources[0].outline, 1);  // largest first
        QVERIFY(!hasWarning(*set, WarningCode::OutlinesMerged));
    }

    void holesAreFilledByDefault() {
        Outline hole = circle(40);
        hole.hole = true;
        auto set = build({circle(100), hole});
        QVERIFY(set);
        QCOMPARE(set->shapes.size(), size_t(1));
        QCOMPARE(set->shapes[0].loops.size(), size_t(1));
        QVERIFY(hasWarning(*set, WarningCode::HolesFilled));
    }

    void holesCanBeKept() {
        Outline hole = circle(40);
        hole.hole = true;
        InflationParams params;
        params.fillHoles = false;
        auto set = build({circle(100), hole}, params);
        QVERIFY(set);
        QCOMPARE(set->shapes[0].loops.size(), size_t(2));
        QVERIFY(signedArea2(set->shapes[0].loops[1]) < 0);
    }

    void ringOfStrokesEnclosesAHole() {
        // Two C-shaped strokes overlapping at both ends enclose a hole between them.
        auto set = build({polygon({{0, 0},
                                   {200, 0},
                                   {200, 40},
                                   {40, 40},
                                   {40, 160},
                                   {200, 160},
                                   {200, 200},
                                   {0, 200}}),
                          polygon({{150, -10},
                                   {250, -10},
                                   {250, 210},
                                   {150, 210},
                                   {150, 170},
                                   {210, 170},
                                   {210, 30},
                                   {150, 30}})});
        QVERIFY(set);
        QCOMPARE(set->shapes.size(), size_t(1));
        QVERIFY(hasWarning(*set, WarningCode::HolesFilled));
    }

    // The sweep and the grid against every pair of edges, on small polygons whose corners lie on a
    // coarse grid, so that edges touch, overlap, fold back and pass through corners as often as
    // they cross: both must agree on whether the edges meet, and a reported meeting must be real.
    void selfIntersectionAgreesWithEveryPair() {
        std::mt19937 random(7);
        int crossing = 0, simple = 0;
        for (int trial = 0; trial < 4000; ++trial) {
            const int loops = 1 + int(random() % 2);
            std::vector<std::vector<Vec2>> polygons;
            for (int l = 0; l < loops; ++l) {
                std::vector<Vec2> points;
                const int n = 3 + int(random() % 6);
                while (int(points.size()) < n) {
                    const Vec2 p(double(random() % 5), double(random() % 5));
                    if (points.empty() || p != points.back())
                        points.push_back(p);
                }
                if (points.front() == points.back())
                    points.pop_back();
                if (points.size() >= 3)
                    polygons.push_back(std::move(points));
            }
            const bool expected = anyEdgesMeet(polygons);
            const auto found = findSelfIntersection(polygons, SelfIntersectionSearch::Sweep);
            QVERIFY2(found.has_value() == expected, qPrintable(QString("trial %1").arg(trial)));
            QCOMPARE(findSelfIntersection(polygons, SelfIntersectionSearch::Grid).has_value(),
                     expected);
            if (!found) {
                ++simple;
                continue;
            }
            ++crossing;
            const auto edge = [&](int loop, int e) {
                const auto& points = polygons[size_t(loop)];
                return std::pair(points[size_t(e)], points[(size_t(e) + 1) % points.size()]);
            };
            const auto [a, b] = edge(found->loopA, found->edgeA);
            const auto [c, d] = edge(found->loopB, found->edgeB);
            QVERIFY(distanceToSegment(found->position, a, b) < 1e-9);
            QVERIFY(distanceToSegment(found->position, c, d) < 1e-9);
        }
        QVERIFY(crossing > 500 && simple > 500);
    }

    // A refusal takes O(n log n) whatever the edges' lengths: 100 000 random points cross
    // everywhere, and a comb of 50 000 long teeth is simple. (Timed by BM_SelfIntersection.)
    void selfIntersectionOfLongEdges() {
        std::mt19937 random(3);
        std::uniform_real_distribution<double> coordinate(0.0, 1000.0);
        std::vector<std::vector<Vec2>> scribble(1);
        for (int i = 0; i < 100000; ++i)
            scribble[0].emplace_back(coordinate(random), coordinate(random));
        QVERIFY(findSelfIntersection(scribble));
        std::vector<std::vector<Vec2>> comb(1);
        for (int tooth = 0; tooth < 25000; ++tooth) {
            comb[0].emplace_back(4.0 * tooth, 0.0);
            comb[0].emplace_back(4.0 * tooth, 1000.0);
            comb[0].emplace_back(4.0 * tooth + 2.0, 1000.0);
            comb[0].emplace_back(4.0 * tooth + 2.0, 1.0);
        }
        comb[0].emplace_back(100000.0, -10.0);
        comb[0].emplace_back(0.0, -10.0);
        QVERIFY(!findSelfIntersection(comb));
        comb[0][40001].x() += 3.0;  // one tooth leans onto its neighbour
        const auto found = findSelfIntersection(comb);
        QVERIFY(found);
        QVERIFY(found->position.x() > 40000.0 && found->position.x() < 40008.0);
    }

private:
    static double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }
    static double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
        const Vec2 ab = b - a;
        const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        return (a + t * ab - p).norm();
    }
    // Closed segments ab and cd share a point (exact on the small integers of the test).
    static bool segmentsShareAPoint(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
        const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
        const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
        if (d1 * d2 < 0 && d3 * d4 < 0)
            return true;
        return (d1 == 0 && distanceToSegment(c, a, b) == 0) ||
               (d2 == 0 && distanceToSegment(d, a, b) == 0) ||
               (d3 == 0 && distanceToSegment(a, c, d) == 0) ||
               (d4 == 0 && distanceToSegment(b, c, d) == 0);
    }
    // Every pair of edges: neighbours on a loop meet only when they fold back onto a line.
    static bool anyEdgesMeet(const std::vector<std::vector<Vec2>>& polygons) {
        for (size_t l = 0; l < polygons.size(); ++l)
            for (size_t m = l; m < polygons.size(); ++m) {
                const auto& p = polygons[l];
                const auto& q = polygons[m];
                for (size_t i = 0; i < p.size(); ++i)
                    for (size_t j = (l == m ? i + 1 : 0); j < q.size(); ++j) {
                        const Vec2 &a = p[i], &b = p[(i + 1) % p.size()];
                        const Vec2 &c = q[j], &d = q[(j + 1) % q.size()];
                        const bool next = l == m && (i + 1) % p.size() == j;
                        const bool previous = l == m && (j + 1) % p.size() == i;
                        if (next || previous) {
                            // Neighbours: the shared corner, and whether they fold back.
                            const Vec2& from = next ? a : c;
                            const Vec2& corner = next ? b : d;
                            const Vec2& to = next ? d : b;
                            if (cross(corner - from, to - corner) == 0 &&
                                (corner - from).dot(to - corner) < 0)
                                return true;
                            continue;
                        }
                        if (segmentsShareAPoint(a, b, c, d))
                            return true;
                    }
            }
        return false;
    }
};

QTEST_APPLESS_MAIN(TestContours)
#include "tst_contours.moc"
