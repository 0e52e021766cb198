#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <QElapsedTimer>
#include <QImage>
#include <QTest>

#include "inkrig/viewport/orbit_camera.h"
#include "inkrig/viewport/scene_renderer.h"

using namespace inkrig::viewport;

#define REQUIRE_DISPLAY()                                                                   \
    do {                                                                                    \
        if (!SceneRenderer::displayAvailable())                                             \
            QSKIP("no X display with GLX: the pixel checks need one (run under xvfb-run)"); \
    } while (false)

namespace {

const QSize kSize(800, 600);
const Vec2 kSizeF(800, 600);

/// A UV sphere: (stacks + 1) × slices vertices, 2 × slices × (stacks − 1) triangles,
/// counter-clockwise seen from outside.
MeshData makeSphere(const Vec3& centre, double radius, int stacks, int slices) {
    MeshData mesh;
    for (int i = 0; i <= stacks; ++i) {
        const double theta = std::numbers::pi * i / stacks;  // from +y down to −y
        for (int j = 0; j < slices; ++j) {
            const double phi = 2.0 * std::numbers::pi * j / slices;
            const Vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta),
                         std::sin(theta) * std::cos(phi));
            const Vec3 p = centre + radius * n;
            for (int k = 0; k < 3; ++k) {
                mesh.positions.push_back(static_cast<float>(p[k]));
                mesh.normals.push_back(static_cast<float>(n[k]));
            }
        }
    }
    const auto index = [&](int i, int j) { return i * slices + (j % slices); };
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            const int a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1),
                      d = index(i, j + 1);
            if (i != 0)
                mesh.triangles.insert(mesh.triangles.end(), {a, b, d});
            if (i != stacks - 1)
                mesh.triangles.insert(mesh.triangles.end(), {d, b, c});
        }
    }
    return mesh;
}

// The lit side of the clay is warm (red over blue), the background cool (blue over red).
bool isClay(QRgb c) {
    return qRed(c) > qBlue(c) + 20 && qRed(c) > 70;
}
bool isBackground(QRgb c) {
    return qBlue(c) > qRed(c) + 10;
}

/// The picture of an empty scene: the background alone (it does not depend on the camera).
QImage backgroundImage() {
    static const QImage image = SceneRenderer().render(kSize);
    return image;
}

QString describe(QRgb c) {
    return QString("(%1, %2, %3)").arg(qRed(c)).arg(qGreen(c)).arg(qBlue(c));
}

/// The centroid of the pixels that are not background (the shading darkens the clay's far
/// side, so its colour alone would bias the centre towards the light), or nothing when there
/// are none.
std::optional<Vec2> surfaceCentroid(const QImage& image) {
    const QImage background = backgroundImage();
    if (image.size() != background.size())
        return std::nullopt;
    Vec2 sum = Vec2::Zero();
    long count = 0;
    for (int y = 0; y < image.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
        const auto* empty = reinterpret_cast<const QRgb*>(background.constScanLine(y));
        for (int x = 0; x < image.width(); ++x) {
            const QRgb a = row[x], b = empty[x];
            if (std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) +
                    std::abs(qBlue(a) - qBlue(b)) >
                12) {
                sum += Vec2(x + 0.5, y + 0.5);
                ++count;
            }
        }
    }
    if (count == 0)
        return std::nullopt;
    return sum / double(count);
}

QRgb pixelAt(const QImage& image, const Vec2& p) {
    return image.pixel(int(std::floor(p.x())), int(std::floor(p.y())));
}

QString text(const Vec2& p) {
    return QString("(%1, %2)").arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2);
}

}  // namespace

class SceneRendererTest : public QObject {
    Q_OBJECT

private slots:
    void withoutDisplayNothingFails() {
        SceneRenderer renderer;
        QCOMPARE(renderer.available(), SceneRenderer::displayAvailable());
        renderer.setMeshes({makeSphere(Vec3::Zero(), 100, 12, 16)});
        QCOMPARE(renderer.meshCount(), 1);
        const MeshData sphere = makeSphere(Vec3(5, 0, 0), 100, 12, 16);
        renderer.updateMesh(0, sphere.positions.data(), nullptr);
        renderer.updateMesh(3, sphere.positions.data(), sphere.normals.data());  // ignored
        renderer.setSkeletons({{{Vec3::Zero(), Vec3(0, 50, 0)},
                                {-1, 0},
                                {JointKind::Root, JointKind::Hinge},
                                {{Vec3::Zero(), Vec3(0, 25, 5), Vec3(0, 50, 0)}}}});
        renderer.setHighlightedJoint(0, 1);
        renderer.setSkeletonVisible(false);
        renderer.setCamera(OrbitCamera());
        QVERIFY(!renderer.sceneBounds().isEmpty());
        QVERIFY(renderer.render(QSize(0, 0)).isNull());
        if (renderer.available())
            QSKIP("a display is available: the null-image case cannot be checked here");
        QVERIFY(renderer.render(kSize).isNull());
    }

    void badMeshesAreDrawnEmpty() {
        SceneRenderer renderer;
        MeshData outOfRange = makeSphere(Vec3::Zero(), 100, 8, 8);
        outOfRange.triangles.back() = 100000;
        MeshData ragged = makeSphere(Vec3::Zero(), 100, 8, 8);
        ragged.positions.pop_back();
        renderer.setMeshes({outOfRange, ragged});
        QCOMPARE(renderer.meshCount(), 2);
        QVERIFY(renderer.sceneBounds().isEmpty());
        renderer.updateMesh(0, outOfRange.positions.data(), nullptr);
        if (!renderer.available())
            return;
        const QImage image = renderer.render(kSize);
        QVERIFY(isBackground(image.pixel(400, 300)));
    }

    void sphereFillsTheMiddle() {
        REQUIRE_DISPLAY();
        SceneRenderer renderer;
        QVERIFY(renderer.available());
        renderer.setMeshes({makeSphere(Vec3::Zero(), 100, 48, 64)});
        renderer.setCamera(OrbitCamera());
        const QImage image = renderer.render(kSize);
        QCOMPARE(image.size(), kSize);
        QVERIFY(image.format() == QImage::Format_RGB32 || image.format() == QImage::Format_ARGB32);
        const QRgb centre = image.pixel(400, 300);
        QVERIFY2(isClay(centre), qPrintable(describe(centre)));
        for (const QPoint corner : {QPoint(0, 0), QPoint(799, 0), QPoint(0, 599), QPoint(799, 599)})
            QVERIFY2(isBackground(image.pixel(corner)), qPrintable(describe(image.pixel(corner))));
        // The gradient: lighter at the top.
        QVERIFY(qGray(image.pixel(5, 5)) > qGray(image.pixel(5, 594)) + 20);
        // The silhouette's top is where the camera says (100 model units above the centre).
        const Vec2 top = *OrbitCamera().project(Vec3(0, 100, 0), kSizeF);
        QVERIFY(isBackground(pixelAt(image, top - Vec2(0, 4))));
        QVERIFY(isClay(pixelAt(image, top + Vec2(0, 4))));
        // Another size re-sizes the window.
        const QImage small = renderer.render(QSize(320, 240));
        QCOMPARE(small.size(), QSize(320, 240));
        QVERIFY(isClay(small.pixel(160, 120)));
    }

    void theImageFollowsTheCamera_data() {
        QTest::addColumn<double>("yaw");
        QTest::addColumn<double>("pitch");
        QTest::addColumn<bool>("orthographic");
        QTest::newRow("front") << 0.0 << 0.0 << false;
        QTest::newRow("front, orthographic") << 0.0 << 0.0 << true;
        QTest::newRow("turned") << 0.7 << 0.4 << false;
        QTest::newRow("turned, orthographic") << -1.1 << -0.3 << true;
    }
    void theImageFollowsTheCamera() {
        REQUIRE_DISPLAY();
        QFETCH(double, yaw);
        QFETCH(double, pitch);
        QFETCH(bool, orthographic);
        const Vec3 centre(30, -20, 10);
        SceneRenderer renderer;
        renderer.setMeshes({makeSphere(centre, 40, 48, 64)});
        OrbitCamera camera;
        camera.yaw = yaw;
        camera.pitch = pitch;
        camera.orthographic = orthographic;
        for (const Vec2& drag : {Vec2(0, 0), Vec2(150, -70), Vec2(-220, 90)}) {
            camera.pan(drag.x(), drag.y(), kSizeF);
            renderer.setCamera(camera);
            const auto seen = surfaceCentroid(renderer.render(kSize));
            QVERIFY(seen);
            const Vec2 predicted = *camera.project(centre, kSizeF);
            QVERIFY2((*seen - predicted).norm() < 2.0,
                     qPrintable(text(*seen) + " seen, " + text(predicted) + " predicted"));
        }
    }

    void updateMeshMovesTheSurface() {
        REQUIRE_DISPLAY();
        SceneRenderer renderer;
        renderer.setMeshes({makeSphere(Vec3::Zero(), 60, 32, 48)});
        const OrbitCamera camera;
        renderer.setCamera(camera);
        const QImage before = renderer.render(kSize);
        const MeshData moved = makeSphere(Vec3(90, 40, 0), 60, 32, 48);
        renderer.updateMesh(0, moved.positions.data(), moved.normals.data());
        const QImage after = renderer.render(kSize);
        // (Also: a frame the caller still holds is never drawn over by the next one.)
        QVERIFY(before != after);
        const Vec2 predicted = *camera.project(Vec3(90, 40, 0), kSizeF);
        const auto seen = surfaceCentroid(after);
        QVERIFY(seen);
        QVERIFY2((*seen - predicted).norm() < 2.0, qPrintable(text(*seen) + " " + text(predicted)));
        QVERIFY(isBackground(after.pixel(400, 300)));
        // Without normals they are recomputed: the surface is still shaded smoothly and there.
        const MeshData back = makeSphere(Vec3::Zero(), 60, 32, 48);
        renderer.updateMesh(0, back.positions.data(), nullptr);
        QVERIFY(isClay(renderer.render(kSize).pixel(400, 300)));
    }

    // A joint's weights shown on the skin: red where it is 1, blue where 0, through a pose;
    // no weights give the clay back.
    void weightsColourTheMesh() {
        SceneRenderer renderer;
        const MeshData sphere = makeSphere(Vec3::Zero(), 100, 48, 64);
        renderer.setMeshes({sphere});
        std::vector<float> weights;
        for (size_t v = 0; v < sphere.positions.size() / 3; ++v)
            weights.push_back(sphere.positions[3 * v + 1] > 0.0f ? 1.0f : 0.0f);
        renderer.setMeshWeights(0, weights);
        renderer.setMeshWeights(4, weights);       // no such mesh: ignored
        renderer.setMeshWeights(0, {0.5f, 0.5f});  // not one a vertex: the clay
        renderer.setMeshWeights(0, weights);
        if (!renderer.available())
            QSKIP("no display: the colours cannot be seen");
        renderer.setCamera(OrbitCamera());
        const auto check = [&](const QImage& image) {
            const QRgb top = image.pixel(400, 240), bottom = image.pixel(400, 360);
            QVERIFY2(qRed(top) > qGreen(top) + 60 && qRed(top) > qBlue(top) + 60,
                     qPrintable(describe(top)));
            QVERIFY2(qBlue(bottom) > qRed(bottom) + 40 && qBlue(bottom) > qGreen(bottom),
                     qPrintable(describe(bottom)));
        };
        check(renderer.render(kSize));
        const MeshData moved = makeSphere(Vec3(0, 1, 0), 100, 48, 64);
        renderer.updateMesh(0, moved.positions.data(), nullptr);
        check(renderer.render(kSize));
        renderer.setMeshWeights(0, {});
        QVERIFY(isClay(renderer.render(kSize).pixel(400, 240)));
    }

    void jointsAppearWhereTheCameraProjectsThem() {
        REQUIRE_DISPLAY();
        SceneRenderer renderer;
        renderer.setMeshes({makeSphere(Vec3::Zero(), 100, 48, 64)});
        // The root and the hinge lie inside the sphere: the overlay draws them over it.
        const std::vector<Vec3> joints{Vec3(0, 0, 0), Vec3(0, 60, 0), Vec3(150, 60, 0),
                                       Vec3(-150, -80, 20)};
        SkeletonOverlay skeleton;
        skeleton.jointPositions = joints;
        skeleton.parents = {-1, 0, 1, 0};
        skeleton.kinds = {JointKind::Root, JointKind::Hinge, JointKind::Ball, JointKind::Ball};
        skeleton.bones = {{joints[0], Vec3(5, 30, 0), joints[1]},
                          {joints[1], Vec3(75, 70, 0), joints[2]},
                          {joints[0], Vec3(-75, -50, 10), joints[3]}};
        renderer.setSkeletons({skeleton});
        OrbitCamera camera;
        camera.yaw = 0.3;
        camera.pitch = 0.2;
        renderer.setCamera(camera);
        QVERIFY(renderer.jointRadius() > 0.0);

        const auto colourAt = [&](const QImage& image, int joint) {
            return pixelAt(image, *camera.project(joints[joint], kSizeF));
        };
        const auto isRoot = [](QRgb c) {
            return qRed(c) > qGreen(c) + 30 && qGreen(c) > qBlue(c) + 30;
        };
        const auto isHinge = [](QRgb c) {
            return qBlue(c) > qGreen(c) && qGreen(c) > qRed(c) + 30;
        };
        const auto isBall = [](QRgb c) { return qRed(c) > qBlue(c) && qBlue(c) > qGreen(c) + 30; };
        const auto isHighlight = [](QRgb c) {
            return qRed(c) > 200 && qGreen(c) > 200 && qBlue(c) < qGreen(c) - 60;
        };

        QImage image = renderer.render(kSize);
        QVERIFY2(isRoot(colourAt(image, 0)), qPrintable(describe(colourAt(image, 0))));
        QVERIFY2(isHinge(colourAt(image, 1)), qPrintable(describe(colourAt(image, 1))));
        QVERIFY2(isBall(colourAt(image, 2)), qPrintable(describe(colourAt(image, 2))));
        QVERIFY2(isBall(colourAt(image, 3)), qPrintable(describe(colourAt(image, 3))));
        // The sphere is as big as the scene says: a few radii off the joint it is gone.
        const double pixelsPerUnit = 1.0 / camera.unitsPerPixel(kSizeF);
        const Vec2 ball = *camera.project(joints[3], kSizeF);
        const Vec2 beside = ball + Vec2(0, 3.0 * renderer.jointRadius() * pixelsPerUnit);
        QVERIFY2(isBackground(pixelAt(image, beside)),
                 qPrintable(describe(pixelAt(image, beside))));

        renderer.setHighlightedJoint(0, 2);
        image = renderer.render(kSize);
        QVERIFY2(isHighlight(colourAt(image, 2)), qPrintable(describe(colourAt(image, 2))));
        QVERIFY(isBall(colourAt(image, 3)));

        // Posing moves the joints.
        skeleton.jointPositions[3] = Vec3(-150, 80, 20);
        renderer.setSkeletons({skeleton});
        image = renderer.render(kSize);
        QVERIFY(isBall(pixelAt(image, *camera.project(skeleton.jointPositions[3], kSizeF))));
        QVERIFY(isBackground(pixelAt(image, ball)));

        renderer.setSkeletonVisible(false);
        image = renderer.render(kSize);
        QVERIFY(isClay(colourAt(image, 0)));
        QVERIFY(isBackground(colourAt(image, 2)));
    }

    /// Not an assertion (speed belongs to benchmarks): reports the posing frame time.
    void posingFrameTime() {
        REQUIRE_DISPLAY();
        SceneRenderer renderer;
        const MeshData rest = makeSphere(Vec3::Zero(), 100, 101, 100);  // 20 000 triangles
        QCOMPARE(rest.triangles.size() / 3, std::size_t(20000));
        renderer.setMeshes({rest});
        SkeletonOverlay skeleton;
        skeleton.jointPositions = {Vec3::Zero(), Vec3(0, 60, 0), Vec3(0, 120, 0)};
        skeleton.parents = {-1, 0, 1};
        skeleton.kinds = {JointKind::Root, JointKind::Hinge, JointKind::Ball};
        skeleton.bones = {{skeleton.jointPositions[0], skeleton.jointPositions[1]},
                          {skeleton.jointPositions[1], skeleton.jointPositions[2]}};
        renderer.setSkeletons({skeleton});
        renderer.setCamera(OrbitCamera());
        renderer.render(kSize);  // compiles the shaders

        MeshData posed = rest;
        constexpr int kFrames = 120;
        QElapsedTimer timer;
        std::vector<double> milliseconds;
        for (int frame = 0; frame < kFrames; ++frame) {
            const float bend = 0.3f * std::sin(0.1f * frame);
            for (std::size_t v = 0; v < posed.positions.size(); v += 3) {
                const float y = rest.positions[v + 1];
                posed.positions[v] = rest.positions[v] + bend * std::max(y, 0.0f);
            }
            skeleton.jointPositions[2].x() = bend * 120.0;
            skeleton.bones[1].back() = skeleton.jointPositions[2];
            timer.start();
            renderer.updateMesh(0, posed.positions.data(), rest.normals.data());
            renderer.setSkeletons({skeleton});
            const QImage image = renderer.render(kSize);
            milliseconds.push_back(timer.nsecsElapsed() * 1e-6);
            QVERIFY(!image.isNull());
        }
        std::sort(milliseconds.begin(), milliseconds.end());
        double sum = 0.0;
        for (const double ms : milliseconds)
            sum += ms;
        qInfo(
            "updateMesh + setSkeletons + render(800x600), 20000 triangles, %d frames: mean %.2f "
            "ms, "
            "median %.2f ms, fastest %.2f ms, 90th percentile %.2f ms",
            kFrames, sum / kFrames, milliseconds[kFrames / 2], milliseconds[0],
            milliseconds[kFrames * 9 / 10]);
    }
};

QTEST_GUILESS_MAIN(SceneRendererTest)
#include "tst_scene_renderer.moc"
