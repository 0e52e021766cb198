#include <QtTest>

#include <random>

#include "inkrig/geometry/build_model.h"
#include "inkrig/geometry/nearest_sample_tree.h"
#include "synthetic_shapes.h"

using namespace inkrig;
using namespace inkrig::geometry;
using namespace inkrig::test;

namespace {

double area2(const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

Shape shapeOf(std::vector<Outline> outlines, InflationParams params = {}) {
    auto set = buildContours(outlines, params);
    if (!set)
        qFatal("%s", set.error().message.c_str());
    return set->shapes[0];
}

Outline squareWithHole() {
    Outline hole = circle(30, 80);
    hole.hole = true;
    return hole;
}

}  // namespace

class TestTriangulation : public QObject {
    Q_OBJECT

private slots:
    void classifiesTriangles_data() {
        QTest::addColumn<int>("shape");
        QTest::newRow("ellipse") << 0;
        QTest::newRow("star 5") << 1;
        QTest::newRow("star 3") << 2;
        QTest::newRow("capsule") << 3;
    }
    void classifiesTriangles() {
        QFETCH(int, shape);
        const Outline outline = shape == 0   ? ellipse(120, 50)
                                : shape == 1 ? star(5)
                                : shape == 2 ? star(3)
                                             : capsule(300, 30);
        const Shape s = shapeOf({outline});
        auto tri = triangulateShape(s);
        QVERIFY(tri);
        const int P = static_cast<int>(tri->points.size());
        QCOMPARE(static_cast<int>(tri->triangles.size()), P - 2);  // a simple polygon
        QCOMPARE(tri->countOf(TriangleClass::Terminal) - tri->countOf(TriangleClass::Junction), 2);
        double area = 0.0;
        for (int t = 0; t < static_cast<int>(tri->triangles.size()); ++t) {
            const auto& c = tri->triangles[t];
            QVERIFY(area2(tri->points[c[0]], tri->points[c[1]], tri->points[c[2]]) > 0);
            area += 0.5 * area2(tri->points[c[0]], tri->points[c[1]], tri->points[c[2]]);
            int contourEdges = 0;
            for (int k = 0; k < 3; ++k) {
                const int n = tri->neighbors[t][k];
                const int a = c[(k + 1) % 3], b = c[(k + 2) % 3];
                if (n < 0) {
                    ++contourEdges;
                    QVERIFY(tri->nextOnLoop(a) == b);  // a contour edge, in loop order
                } else {
                    QVERIFY(std::count(tri->neighbors[n].begin(), tri->neighbors[n].end(), t) == 1);
                }
            }
            const TriangleClass expected = contourEdges == 2   ? TriangleClass::Terminal
                                           : contourEdges == 1 ? TriangleClass::Sleeve
                                                               : TriangleClass::Junction;
            QCOMPARE(tri->classes[t], expected);
        }
        QVERIFY(std::abs(area - 0.5 * signedArea2(s.loops[0])) < 1e-9 * std::abs(area));
    }

    void starArmsGiveTerminals() {
        auto tri = triangulateShape(shapeOf({star(5)}));
        QVERIFY(tri);
        QVERIFY(tri->countOf(TriangleClass::Terminal) >= 5);
    }

    void holeIsLeftOut() {
        InflationParams params;
        params.fillHoles = false;
        const Shape s = shapeOf({circle(100), squareWithHole()}, params);
        auto tri = triangulateShape(s);
        QVERIFY(tri);
        const int P = static_cast<int>(tri->points.size());
        QCOMPARE(static_cast<int>(tri->triangles.size()), P);  // P + 2·holes − 2
        QCOMPARE(tri->countOf(TriangleClass::Terminal) - tri->countOf(TriangleClass::Junction), 0);
        for (const auto& c : tri->triangles) {
            const Vec2 centroid = (tri->points[c[0]] + tri->points[c[1]] + tri->points[c[2]]) / 3.0;
            QVERIFY(centroid.norm() > 29.0);
        }
    }

    void chordalAxisJoinsMidpointsAndCentroids() {
        const Shape s = shapeOf({star(5)});
        auto tri = triangulateShape(s);
        const ChordalAxis axis = computeChordalAxis(*tri);
        QCOMPARE(axis.junctions.size(), size_t(tri->countOf(TriangleClass::Junction)));
        QCOMPARE(axis.edges.size() + 1, axis.nodes.size());  // a tree
        for (const auto& j : axis.junctions) {
            for (int v : tri->triangles[j.triangle])
                QVERIFY(std::abs((tri->points[v] - j.circumcircle.center).norm() -
                                 j.circumcircle.radius) < 1e-9 * j.circumcircle.radius);
            QVERIFY(j.area > 0);
            QCOMPARE(axis.nodes[j.node].kind, AxisNodeKind::JunctionCentroid);
        }
        for (int t = 0; t < static_cast<int>(tri->triangles.size()); ++t)
            for (int k = 0; k < 3; ++k)
                QCOMPARE(axis.edgeNode[t][k] >= 0, tri->neighbors[t][k] >= 0);
    }

    void pruningKeepsJunctionsAndTilesTheShape_data() {
        QTest::addColumn<int>("shape");
        QTest::addColumn<bool>("prune");
        QTest::newRow("star pruned") << 0 << true;
        QTest::newRow("star unpruned") << 0 << false;
        QTest::newRow("ellipse pruned") << 1 << true;
        QTest::newRow("capsule pruned") << 2 << true;
        QTest::newRow("disc pruned") << 3 << true;
    }
    void pruningKeepsJunctionsAndTilesTheShape() {
        QFETCH(int, shape);
        QFETCH(bool, prune);
        const Outline outline = shape == 0   ? star(5)
                                : shape == 1 ? ellipse(150, 60)
                                : shape == 2 ? capsule(300, 30)
                                             : circle(100);
        const Shape s = shapeOf({outline});
        auto tri = triangulateShape(s);
        const ChordalAxis axis = computeChordalAxis(*tri);
        const PrunedAxis pruned = pruneChordalAxis(*tri, axis, prune);
        const int P = static_cast<int>(tri->points.size());

        int centroids = 0;
        for (const auto& node : pruned.nodes)
            centroids += node.kind == AxisNodeKind::JunctionCentroid;
        QCOMPARE(centroids, static_cast<int>(axis.junctions.size()));
        QVERIFY(pruned.nodes.size() <= axis.nodes.size());
        QCOMPARE(pruned.edges.size() + 1, pruned.nodes.size());  // still a tree
        for (int merged : pruned.mergedBranches)
            QVERIFY(merged <= 2);

        double area = 0.0;
        auto at = [&](int v) { return v < P ? tri->points[v] : pruned.nodes[v - P].position; };
        for (const auto& t : pruned.spineTriangles) {
            const int nodes = (t[0] >= P) + (t[1] >= P) + (t[2] >= P);
            QVERIFY(nodes == 1 || nodes == 2);
            const double a = area2(at(t[0]), at(t[1]), at(t[2]));
            QVERIFY(a > 0);
            area += 0.5 * a;
        }
        QVERIFY(std::abs(area - 0.5 * signedArea2(s.loops[0])) < 1e-9 * area);
        for (size_t n = 0; n < pruned.nodes.size(); ++n)
            QVERIFY(pruned.radius[n] > 0);
        if (!prune)
            QCOMPARE(pruned.branches.size(), size_t(tri->countOf(TriangleClass::Terminal)));
    }

    // The k-d tree's nearest distances and labels are the brute-force ones, for queries far
    // from the samples too: samples along two long thin spikes (the fuzz input that took
    // minutes), queried from points mirrored off them and from random places.
    void nearestSampleTreeMatchesBruteForce() {
        std::vector<geometry::Vec2> points;
        for (int i = 0; i < 4000; ++i) {
            const double t = i / 4000.0;
            points.emplace_back(500.0 + 53000.0 * t, 510.0 + 2.0 * std::sin(40.0 * t));
            points.emplace_back(535.0 + 3.0 * std::cos(30.0 * t), 516.0 + 51000.0 * t);
        }
        for (int i = 0; i < 300; ++i)
            points.emplace_back(250.0 + 100.0 * std::cos(i * 0.021),
                                300.0 + 100.0 * std::sin(i * 0.021));
        const geometry::NearestSampleTree tree(points);
        std::mt19937 random(7);
        std::uniform_real_distribution<double> coordinate(-60000.0, 60000.0);
        std::vector<geometry::Vec2> queries;
        for (int i = 0; i < 400; ++i) {
            queries.emplace_back(coordinate(random), coordinate(random));
            const geometry::Vec2& p = points[size_t(i) * points.size() / 400];
            queries.emplace_back(2.0 * 18000.0 - p.x(), p.y());
        }
        for (const geometry::Vec2& q : queries) {
            double best = std::numeric_limits<double>::infinity();
            for (const geometry::Vec2& p : points)
                best = std::min(best, (p - q).norm());
            QCOMPARE(tree.distance(q), best);
            QCOMPARE(tree.distance(q, best * 1.5), best);
            QCOMPARE((points[size_t(tree.nearestLabel(q))] - q).norm(), best);
        }
    }

    void pruningShortensTheAxis() {
        const Shape s = shapeOf({ellipse(150, 60)});
        auto tri = triangulateShape(s);
        const ChordalAxis axis = computeChordalAxis(*tri);
        const PrunedAxis pruned = pruneChordalAxis(*tri, axis, true);
        const PrunedAxis unpruned = pruneChordalAxis(*tri, axis, false);
        QVERIFY(pruned.nodes.size() < unpruned.nodes.size());
        // What is left of an ellipse's axis lies along its major axis.
        for (const auto& node : pruned.nodes)
            QVERIFY(std::abs(node.position.y()) < 30);
    }
};

QTEST_APPLESS_MAIN(TestTriangulation)
#include "tst_triangulation.moc"
