#include <QtTest>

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
};

QTEST_APPLESS_MAIN(TestContours)
#include "tst_contours.moc"
