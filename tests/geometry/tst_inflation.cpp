#include <QtTest>

#include <algorithm>

#include "inkrig/geometry/build_model.h"
#include "inkrig/geometry/winding_tree.h"
#include "mesh_invariants.h"
#include "synthetic_shapes.h"

using namespace inkrig;
using namespace inkrig::geometry;
using namespace inkrig::test;

Q_DECLARE_METATYPE(inkrig::geometry::InflationMode)

namespace {

std::vector<Outline> shapeById(int id) {
    switch (id) {
        case 0:
            return {circle(100)};
        case 1:
            return {ellipse(200, 40)};
        case 2:
            return {star(5)};
        case 3:
            return {star(8, 100, 70, 600)};
        case 4:
            return {capsule(400, 25)};
        case 5:
            return {circle(100), circle(60, 200, Vec2(140, 0))};
        default: {
            Outline hole = circle(30, 100, Vec2(20, 0));
            hole.hole = true;
            return {circle(100), hole};
        }
    }
}

Model buildOrDie(std::vector<Outline> outlines, const InflationParams& params) {
    auto model = buildModel(outlines, params);
    if (!model)
        qFatal("%s", model.error().message.c_str());
    return std::move(*model);
}

double maxHeight(const Surface& s) {
    double z = 0;
    for (const auto& p : s.positions)
        z = std::max(z, p.z());
    return z;
}

}  // namespace

class TestInflation : public QObject {
    Q_OBJECT

private slots:
    void invariantsHold_data() {
        QTest::addColumn<int>("shape");
        QTest::addColumn<InflationMode>("mode");
        QTest::addColumn<bool>("fillHoles");
        const char* names[] = {"circle",  "ellipse",     "star5", "star8",
                               "capsule", "two circles", "ring"};
        for (int id = 0; id < 7; ++id) {
            for (InflationMode mode : {InflationMode::Smooth, InflationMode::Teddy}) {
                const QString name = QString("%1 %2").arg(
                    names[id], mode == InflationMode::Smooth ? "smooth" : "teddy");
                QTest::newRow(qPrintable(name)) << id << mode << (id != 6);
            }
        }
    }
    void invariantsHold() {
        QFETCH(int, shape);
        QFETCH(InflationMode, mode);
        QFETCH(bool, fillHoles);
        InflationParams params;
        params.mode = mode;
        params.fillHoles = fillHoles;
        const Model model = buildOrDie(shapeById(shape), params);
        QCOMPARE(model.shapes.size(), size_t(1));
        const InvariantReport report = checkShapeInvariants(model.shapes[0]);
        QVERIFY2(report.ok(), report.problem.c_str());
        QVERIFY(report.silhouetteDistance <= 0.01 * report.diagonal);
    }

    void ringKeepsItsTunnel() {
        InflationParams params;
        params.fillHoles = false;
        const Model model = buildOrDie(shapeById(6), params);
        const Surface& s = model.shapes[0].surface;
        const auto check = checkSurface(s);
        QVERIFY(check.ok());
        // Euler characteristic V − E + F = 2 − 2g: a ring is a torus (g = 1).
        const long long V = s.positions.size(), F = s.triangles.size(), E = 3 * F / 2;
        QCOMPARE(V - E + F, 0LL);
    }

    // The winding number reads 1 inside the inflated ring, 0 in its hole and far away, and
    // follows the surface when it moves (refit): 2 where two copies overlap.
    // Far clusters count as dipoles, so it is right to a few hundredths, not exactly.
    void windingNumberSeesInsideAndOutside() {
        InflationParams params;
        params.fillHoles = false;
        const Model model = buildOrDie(shapeById(6), params);
        const Surface& s = model.shapes[0].surface;
        WindingTree tree(s.triangles);
        tree.build(s.positions);
        QVERIFY(std::abs(tree.windingNumber(Vec3(-80, 0, 0)) - 1.0) < 0.05);
        QVERIFY(std::abs(tree.windingNumber(Vec3(20, 0, 0))) < 0.05);
        QVERIFY(std::abs(tree.windingNumber(Vec3(0, 0, 500))) < 0.05);
        // Two copies, the second moved by 10: a point inside both counts twice.
        Surface both = s;
        const int V = int(s.positions.size());
        for (const Vec3& p : s.positions)
            both.positions.push_back(p + Vec3(10, 0, 0));
        for (const Tri& t : s.triangles)
            both.triangles.push_back({t[0] + V, t[1] + V, t[2] + V});
        WindingTree twice(both.triangles);
        twice.build(both.positions);
        QVERIFY(std::abs(twice.windingNumber(Vec3(-80, 0, 0)) - 2.0) < 0.05);
        std::vector<Vec3> moved = both.positions;
        for (Vec3& p : moved)
            p.x() += 1000.0;
        twice.refit(moved);
        QVERIFY(std::abs(twice.windingNumber(Vec3(-80, 0, 0))) < 0.05);
        QVERIFY(std::abs(twice.windingNumber(Vec3(920, 0, 0)) - 2.0) < 0.05);
    }

    void smoothStripIsRound() {
        // Across a long strip −Δh = 1 gives h = (w² − y²)/2, so √(2h) is a half circle.
        InflationParams params;
        params.mode = InflationMode::Smooth;
        const Model model = buildOrDie({capsule(600, 30, 60, 300)}, params);
        const Surface& s = model.shapes[0].surface;
        for (size_t v = 0; v < s.positions.size(); ++v) {
            const Vec3& p = s.positions[v];
            if (std::abs(p.x()) > 150 || p.z() <= 0)
                continue;
            const double expected = std::sqrt(std::max(0.0, 30.0 * 30.0 - p.y() * p.y()));
            QVERIFY2(
                std::abs(p.z() - expected) < 0.06 * 30.0,
                qPrintable(QString("y %1: z %2, expected %3").arg(p.y()).arg(p.z()).arg(expected)));
        }
    }

    void smoothDiscIsAHalfEllipsoid() {
        // On a disc h = (R² − r²)/4, so the top is at R/√2. The coarse solve on the spine
        // triangulation puts it higher (a third more h at the centre of a fan), never lower;
        // every cross-section stays a quarter ellipse: z² / top² + r² / R² = 1.
        InflationParams params;
        const Model model = buildOrDie({circle(100)}, params);
        const Surface& s = model.shapes[0].surface;
        const double top = maxHeight(s), expected = 100.0 / std::sqrt(2.0);
        QVERIFY2(top >= expected && top <= 1.2 * expected, qPrintable(QString::number(top)));
        for (const Vec3& p : s.positions) {
            if (p.z() <= 0)
                continue;
            const double r = p.head<2>().norm();
            QVERIFY2(std::abs(p.z() * p.z() / (top * top) + r * r / 1e4 - 1.0) < 0.08,
                     qPrintable(QString("r %1 z %2").arg(r).arg(p.z())));
        }
    }

    void teddyNodesStandAtTheirRadius() {
        InflationParams params;
        params.mode = InflationMode::Teddy;
        params.amount = 0.5;
        const Model model = buildOrDie({star(5)}, params);
        const ShapeModel& shape = model.shapes[0];
        for (size_t v = 0; v < shape.surface.positions.size(); ++v) {
            const VertexOrigin& o = shape.surface.origins[v];
            if (o.source != VertexSource::AxisNode)
                continue;
            const double expected = 0.5 * shape.prunedAxis.radius[o.axisNode] * (o.back ? -1 : 1);
            QVERIFY(std::abs(shape.surface.positions[v].z() - expected) < 1e-9);
        }
    }

    void amountScalesHeights() {
        InflationParams params;
        const double full = maxHeight(buildOrDie({star(5)}, params).shapes[0].surface);
        params.amount = 0.5;
        const double half = maxHeight(buildOrDie({star(5)}, params).shapes[0].surface);
        QVERIFY(std::abs(half - 0.5 * full) < 1e-9 * full);
    }

    void originsNameTheirElement() {
        const Model model = buildOrDie({star(5)}, {});
        const ShapeModel& shape = model.shapes[0];
        const int P = static_cast<int>(shape.triangulation.points.size());
        int refined = 0;
        for (size_t v = 0; v < shape.surface.positions.size(); ++v) {
            const VertexOrigin& o = shape.surface.origins[v];
            const Vec3& p = shape.surface.positions[v];
            switch (o.source) {
                case VertexSource::ContourSample:
                    QVERIFY(o.contourPoint >= 0 && o.contourPoint < P);
                    QVERIFY((shape.triangulation.points[o.contourPoint] - p.head<2>()).norm() <
                            1e-12);
                    QCOMPARE(p.z(), 0.0);
                    break;
                case VertexSource::AxisNode:
                    QVERIFY((shape.prunedAxis.nodes[o.axisNode].position - p.head<2>()).norm() <
                            1e-12);
                    break;
                case VertexSource::CrossSection: {
                    // On the segment from its node to its contour sample.
                    const Vec2 a = shape.prunedAxis.nodes[o.axisNode].position;
                    const Vec2 b = shape.triangulation.points[o.contourPoint];
                    const Vec2 q = p.head<2>();
                    QVERIFY(std::abs((b - a).x() * (q - a).y() - (b - a).y() * (q - a).x()) <
                            1e-6 * (b - a).squaredNorm());
                    break;
                }
                case VertexSource::Refinement:
                    // Inside the shape, off the rim, bound to a node of the axis.
                    QVERIFY(o.axisNode >= 0 &&
                            o.axisNode < static_cast<int>(shape.prunedAxis.nodes.size()));
                    QVERIFY(p.z() != 0.0);
                    ++refined;
                    break;
            }
            QCOMPARE(o.back, p.z() < 0);
        }
        // The star's middle is one wide junction: its long edges are split.
        QVERIFY(refined > 0);
    }

    // In the Teddy mode every ray has rings − 1 samples; the smooth mode then merges the
    // samples of rays that run side by side and splits long edges, so it only grows with them.
    void ringsSetTheVertexCount() {
        InflationParams params;
        params.mode = InflationMode::Teddy;
        params.rings = 3;
        const Model three = buildOrDie({star(5)}, params);
        params.rings = 6;
        const Model six = buildOrDie({star(5)}, params);
        const ShapeModel& a = three.shapes[0];
        const ShapeModel& b = six.shapes[0];
        // The vertices of the rays, without the midpoints of split edges.
        auto sampled = [](const ShapeModel& shape) {
            return static_cast<long long>(std::count_if(
                shape.surface.origins.begin(), shape.surface.origins.end(),
                [](const VertexOrigin& o) { return o.source != VertexSource::Refinement; }));
        };
        // Per half: contour + nodes + (rings − 1) per ray; the rim is shared.
        const long long rays = (sampled(a) + a.triangulation.points.size()) / 2 -
                               a.triangulation.points.size() - a.prunedAxis.nodes.size();
        QCOMPARE(rays % 2, 0LL);
        const long long perHalfB =
            a.triangulation.points.size() + a.prunedAxis.nodes.size() + rays / 2 * 5;
        QCOMPARE(sampled(b), 2 * perHalfB - static_cast<long long>(a.triangulation.points.size()));
        params.mode = InflationMode::Smooth;
        params.rings = 3;
        const Model smoothThree = buildOrDie({star(5)}, params);
        params.rings = 6;
        const Model smoothSix = buildOrDie({star(5)}, params);
        QVERIFY(smoothSix.shapes[0].surface.positions.size() >
                smoothThree.shapes[0].surface.positions.size() + rays);
        QVERIFY(smoothSix.shapes[0].surface.positions.size() <= b.surface.positions.size() * 3 / 2);
    }

    void deterministic() {
        const Model a = buildOrDie({star(5)}, {});
        const Model b = buildOrDie({star(5)}, {});
        QCOMPARE(a.shapes[0].surface.positions.size(), b.shapes[0].surface.positions.size());
        for (size_t v = 0; v < a.shapes[0].surface.positions.size(); ++v)
            QCOMPARE(a.shapes[0].surface.positions[v], b.shapes[0].surface.positions[v]);
        QVERIFY(a.shapes[0].surface.triangles == b.shapes[0].surface.triangles);
    }
};

QTEST_APPLESS_MAIN(TestInflation)
#include "tst_inflation.moc"
