#include <cmath>
#include <numbers>

#include <QTest>

#include "inkrig/viewport/orbit_camera.h"

using namespace inkrig::viewport;

namespace {

const Vec2 kSize(800, 600);

bool near(const Vec2& a, const Vec2& b, double tolerance = 1e-6) {
    return (a - b).norm() <= tolerance;
}

}  // namespace

class OrbitCameraTest : public QObject {
    Q_OBJECT

private slots:
    void frontViewLooksAtTheSketchPlane() {
        OrbitCamera camera;
        QVERIFY(camera.eye().isApprox(Vec3(0, 0, camera.distance)));
        QVERIFY(camera.up().isApprox(Vec3::UnitY()));
        QVERIFY(camera.right().isApprox(Vec3::UnitX()));
        // The target is in the middle; +x is to the right, +y up (pixels go down).
        QVERIFY(near(*camera.project(Vec3::Zero(), kSize), Vec2(400, 300)));
        const Vec2 p = *camera.project(Vec3(10, 10, 0), kSize);
        QVERIFY(p.x() > 400 && p.y() < 300);
    }

    void sketchPlanePointsRoundTrip_data() {
        QTest::addColumn<double>("yaw");
        QTest::addColumn<double>("pitch");
        QTest::addColumn<bool>("orthographic");
        QTest::newRow("front, perspective") << 0.0 << 0.0 << false;
        QTest::newRow("front, orthographic") << 0.0 << 0.0 << true;
        QTest::newRow("turned") << 0.6 << 0.3 << false;
        QTest::newRow("turned, orthographic") << -0.9 << -0.4 << true;
    }
    void sketchPlanePointsRoundTrip() {
        QFETCH(double, yaw);
        QFETCH(double, pitch);
        QFETCH(bool, orthographic);
        OrbitCamera camera;
        camera.yaw = yaw;
        camera.pitch = pitch;
        camera.orthographic = orthographic;
        camera.target = Vec3(20, -15, 5);
        for (const Vec2& point : {Vec2(0, 0), Vec2(120, -40), Vec2(-75, 66)}) {
            const auto pixel = camera.project(Vec3(point.x(), point.y(), 0), kSize);
            QVERIFY(pixel);
            const auto back = camera.toSketchPlane(*pixel, kSize);
            QVERIFY(back);
            QVERIFY2(near(*back, point, 1e-6),
                     qPrintable(QString("%1 %2").arg(back->x()).arg(back->y())));
        }
    }

    void projectionMatrixAgreesWithProject() {
        OrbitCamera camera;
        camera.yaw = 0.4;
        camera.pitch = 0.2;
        const Vec3 point(30, 40, -20);
        const Eigen::Vector4d clip = camera.projectionMatrix(kSize.x() / kSize.y(), 200) *
                                     camera.viewMatrix() * point.homogeneous();
        const Vec2 ndc = clip.head<2>() / clip.w();
        const Vec2 pixel((ndc.x() + 1) / 2 * kSize.x(), (1 - ndc.y()) / 2 * kSize.y());
        QVERIFY(near(pixel, *camera.project(point, kSize), 1e-6));
    }

    void presets() {
        OrbitCamera camera;
        camera.setPreset(ViewPreset::Side);
        QVERIFY(camera.eye().isApprox(Vec3(camera.distance, 0, 0)));
        camera.setPreset(ViewPreset::Top);
        QVERIFY((camera.eye() - Vec3(0, camera.distance, 0)).norm() < 1e-9);
        QVERIFY((camera.up() - Vec3(0, 0, -1)).norm() < 1e-9);  // the front at the bottom
        camera.setPreset(ViewPreset::Front);
        QVERIFY(camera.eye().isApprox(Vec3(0, 0, camera.distance)));
    }

    void orbitPanZoom() {
        OrbitCamera camera;
        camera.orbit(180, 0);  // 90° to the left: the eye moves to −x... or +x, but off z
        QVERIFY(std::abs(camera.eye().z()) < 1e-6 * camera.distance);
        camera.orbit(0, 1000);  // pitch stops at straight down
        QCOMPARE(camera.pitch, std::numbers::pi / 2);

        OrbitCamera panned;
        const Vec2 before = *panned.project(Vec3(10, 20, 0), kSize);
        panned.pan(25, -10, kSize);
        const Vec2 after = *panned.project(Vec3(10, 20, 0), kSize);
        QVERIFY(near(after - before, Vec2(25, -10), 1e-6));  // the drawing follows the pointer

        OrbitCamera zoomed;
        const double distance = zoomed.distance;
        zoomed.zoom(2);
        QVERIFY(std::abs(zoomed.distance - distance / 1.44) < 1e-9);
    }

    void frameFitsTheBox() {
        OrbitCamera camera;
        const Eigen::AlignedBox3d box(Vec3(100, 200, -30), Vec3(300, 500, 30));
        camera.frame(box, kSize);
        QVERIFY(camera.target.isApprox(box.center()));
        for (int corner = 0; corner < 8; ++corner) {
            const Vec2 p =
                *camera.project(box.corner(Eigen::AlignedBox3d::CornerType(corner)), kSize);
            QVERIFY(p.x() >= 0 && p.x() <= kSize.x() && p.y() >= 0 && p.y() <= kSize.y());
        }
    }
};

QTEST_GUILESS_MAIN(OrbitCameraTest)
#include "tst_orbit_camera.moc"
