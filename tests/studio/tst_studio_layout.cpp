// What the studio's widgets show, computed without a widget: the timeline's time axis and key
// rows, and the viewport's posed scene.

#include <cmath>
#include <numbers>

#include <QTest>

#include "inkrig/rig/attach_pieces.h"
#include "posed_scene.h"
#include "rig_fixtures.h"
#include "timeline_layout.h"

using namespace inkrig;
using studio::KeyRows;
using studio::PosedScene;
using studio::TimeAxis;

namespace {

// A 5 s clip at 30 frames/s on a track from x = 158, 600 pixels wide.
TimeAxis fiveSeconds() {
    TimeAxis axis;
    axis.setClip(5.0, 30.0);
    axis.setTrack(158.0, 600.0);
    return axis;
}

double largestDifference(const std::vector<float>& a, const std::vector<float>& b) {
    double largest = a.size() == b.size() ? 0.0 : INFINITY;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i)
        largest = std::max(largest, double(std::abs(a[i] - b[i])));
    return largest;
}

}  // namespace

class TestStudioLayout : public QObject {
    Q_OBJECT

private slots:
    void timeAxisShowsTheWholeClipUntilZoomed() {
        TimeAxis axis = fiveSeconds();
        QVERIFY(!axis.zoomed());
        QCOMPARE(axis.visibleLength(), 5.0);
        QCOMPARE(axis.viewStart(), 0.0);
        QCOMPARE(axis.xAt(0.0), 158.0);
        QCOMPARE(axis.xAt(5.0), 758.0);
        for (double t : {0.0, 0.4, 2.5, 4.99})
            QVERIFY(std::abs(axis.timeAt(axis.xAt(t)) - t) < 1e-12);
        QCOMPARE(axis.timeAt(0.0), 0.0);  // left of the track: never before 0
        // A short clip (or none) still shows 2 s.
        axis.setClip(0.5, 30.0);
        QCOMPARE(axis.visibleLength(), 2.0);
        axis.setClip(0.0, 0.0);  // no clip: 30 frames a second for snapping
        QCOMPARE(axis.snap(0.51), 0.5);
    }

    void zoomKeepsTheTimeUnderThePointer() {
        TimeAxis axis = fiveSeconds();
        const double x = axis.xAt(2.0);
        axis.zoom(4.0, 2.0);
        QVERIFY(axis.zoomed());
        QCOMPARE(axis.visibleLength(), 1.25);
        QVERIFY(std::abs(axis.xAt(2.0) - x) < 1e-9);
        // Closest: ten frames across; farthest: the whole clip, and no longer zoomed.
        axis.zoom(1000.0, 2.0);
        QVERIFY(std::abs(axis.visibleLength() - 10.0 / 30.0) < 1e-12);
        axis.zoom(1e-6, 2.0);
        QVERIFY(!axis.zoomed());
        QCOMPARE(axis.visibleLength(), 5.0);
        // Near the end the view stops at the clip's end.
        axis.zoom(5.0, 4.9);
        QVERIFY(axis.viewStart() + axis.visibleLength() <= 5.0 + 1e-12);
        axis.showWholeClip();
        QVERIFY(!axis.zoomed());
        QCOMPARE(axis.viewStart(), 0.0);
    }

    void panningAndFollowingStayInTheClip() {
        TimeAxis axis = fiveSeconds();
        axis.zoom(5.0, 0.0);  // 1 s in view from 0
        QCOMPARE(axis.viewStart(), 0.0);
        axis.pan(0.5);
        QCOMPARE(axis.viewStart(), 0.5);
        axis.pan(-10.0);
        QCOMPARE(axis.viewStart(), 0.0);
        axis.pan(100.0);
        QCOMPARE(axis.viewStart(), 4.0);
        // The cursor leaves the view: it pages along to show it near the left edge.
        QVERIFY(!axis.follow(4.5));
        QVERIFY(axis.follow(1.0));
        QVERIFY(axis.viewStart() <= 1.0 && 1.0 <= axis.viewStart() + axis.visibleLength());
        QVERIFY(!axis.follow(1.2));
        // Not zoomed, there is nothing to follow.
        axis.showWholeClip();
        QVERIFY(!axis.follow(4.9));
    }

    void rulerTicksAreSixPixelsApartAtLeast() {
        const TimeAxis axis = fiveSeconds();  // 4 pixels a frame: a tick every second frame
        const auto ticks = axis.ticks();
        QVERIFY(!ticks.empty());
        QCOMPARE(ticks.front().frame, 0);
        QCOMPARE(ticks.back().frame, 150);
        int seconds = 0;
        for (size_t i = 0; i < ticks.size(); ++i) {
            QCOMPARE(ticks[i].second, ticks[i].frame % 30 == 0);
            QCOMPARE(ticks[i].x, axis.xAt(ticks[i].frame / 30.0));
            if (i > 0)
                QVERIFY(ticks[i].x - ticks[i - 1].x >= 6.0 - 1e-9);
            seconds += ticks[i].second;
        }
        QCOMPARE(seconds, 6);
        // Zoomed to ten frames across: a tick every frame.
        TimeAxis close = fiveSeconds();
        close.zoom(1000.0, 1.0);
        const auto closeTicks = close.ticks();
        QVERIFY(closeTicks.size() >= 10);
        for (size_t i = 1; i < closeTicks.size(); ++i)
            QCOMPARE(closeTicks[i].frame, closeTicks[i - 1].frame + 1);
    }

    void keyRowsFollowTheLimbRule() {
        // 0 root; 1 under 0 starts limb 1; 2 continues it (1's first child); 3 is 1's second
        // child: limb 2; 4 is the root's second child: limb 3.
        KeyRows rows;
        rows.rebuild({-1, 0, 1, 1, 0});
        QCOMPARE(rows.limbCount(), 3);
        QCOMPARE(rows.limbOfJoint(), (std::vector<int>{0, 1, 1, 2, 3}));
        using Kind = KeyRows::Row::Kind;
        const std::vector<std::pair<Kind, int>> expected = {{Kind::RootTranslation, -1},
                                                            {Kind::Joint, 0},
                                                            {Kind::Limb, -1},
                                                            {Kind::Joint, 1},
                                                            {Kind::Joint, 2},
                                                            {Kind::Limb, -1},
                                                            {Kind::Joint, 3},
                                                            {Kind::Limb, -1},
                                                            {Kind::Joint, 4}};
        QCOMPARE(rows.rows().size(), expected.size());
        for (size_t r = 0; r < expected.size(); ++r) {
            QCOMPARE(rows.rows()[r].kind, expected[r].first);
            QCOMPARE(rows.rows()[r].joint, expected[r].second);
        }
        QCOMPARE(rows.rowOfKey({-1, 0}), 0);
        QCOMPARE(rows.rowOfKey({2, 3}), 4);
        QCOMPARE(rows.headerRow(2), 5);
        QCOMPARE(rows.headerRow(4), -1);
    }

    void foldedLimbsShowTheirKeysOnTheHeader() {
        KeyRows rows;
        rows.rebuild({-1, 0, 1, 1, 0});
        QVERIFY(rows.setCollapsed(1, true));
        QVERIFY(!rows.setCollapsed(1, true));  // already folded
        QVERIFY(!rows.setCollapsed(0, true));  // the root is no limb
        QVERIFY(!rows.setCollapsed(4, true));  // no such limb
        QCOMPARE(rows.rows().size(), size_t(7));
        QCOMPARE(rows.rowOfKey({1, 0}), 2);
        QCOMPARE(rows.rowOfKey({2, 0}), 2);
        QCOMPARE(rows.rowOfKey({3, 0}), 4);
        // A new skeleton keeps the folds of the limbs it still has.
        rows.rebuild({-1, 0, 1});
        QVERIFY(rows.collapsed(1));
        QCOMPARE(rows.rows().size(), size_t(3));
        rows.rebuild({-1});
        QVERIFY(!rows.collapsed(1));
        QCOMPARE(rows.rows().size(), size_t(2));
    }

    void posedSceneAtRestIsTheSurface() {
        const test::Rigged doll = test::rigFile(test::samplePath("doll"));
        PosedScene scene;
        const auto meshes = scene.bind(doll.model, doll.rigs);
        QCOMPARE(meshes.size(), size_t(1));
        QCOMPARE(scene.shapeCount(), size_t(1));
        const auto& surface = doll.model.shapes[0].surface;
        QCOMPARE(meshes[0].positions.size(), 3 * surface.positions.size());
        QCOMPARE(meshes[0].triangles.size(), 3 * surface.triangles.size());
        QCOMPARE(scene.rigCount(), size_t(0));  // bound, not posed yet
        scene.pose(doll.rigs, {rig::Pose::rest(doll.rigs[0].skeleton)});
        QCOMPARE(scene.rigCount(), size_t(1));
        QVERIFY(largestDifference(scene.positions(0), meshes[0].positions) < 1e-3);
        const auto& joints = doll.rigs[0].skeleton.joints;
        QCOMPARE(scene.joints(0).size(), joints.size());
        for (size_t j = 0; j < joints.size(); ++j)
            QVERIFY((scene.joints(0)[j] - joints[j].position).norm() < 1e-9);
        QCOMPARE(scene.bones(0).size(), doll.rigs[0].skeleton.bones.size());
        QVERIFY(scene.joints(5).empty());
        QVERIFY(scene.pieceMotion(0).isApprox(Eigen::Isometry3d::Identity()));
    }

    void posedSceneMovesOnlyWhatAJointCarries() {
        const test::Rigged doll = test::rigFile(test::samplePath("doll"));
        const rig::Skeleton& skeleton = doll.rigs[0].skeleton;
        PosedScene scene;
        const auto rest = scene.bind(doll.model, doll.rigs)[0].positions;
        // The last joint: a limb's tip, or near it. Turning its parent a quarter turn moves the
        // vertices it and the tip weigh, and nothing else.
        const int turned = skeleton.joints.back().parent;
        QVERIFY(turned > 0);
        rig::Pose pose = rig::Pose::rest(skeleton);
        pose.rotations[size_t(turned)] =
            Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()));
        scene.pose(doll.rigs, {pose});
        std::vector<bool> carried(skeleton.joints.size(), false);
        for (size_t j = 0; j < skeleton.joints.size(); ++j)
            for (int a = int(j); a >= 0; a = skeleton.joints[size_t(a)].parent)
                carried[j] = carried[j] || a == turned;
        const auto& weights = doll.rigs[0].weights;
        int moved = 0;
        for (size_t v = 0; v < rest.size() / 3; ++v) {
            double carriedWeight = 0.0;
            for (int k = 0; k < rig::kMaxInfluences; ++k)
                if (carried[weights.joints[v][size_t(k)]])
                    carriedWeight += weights.weights[v][size_t(k)];
            const double shift = std::hypot(scene.positions(0)[3 * v] - rest[3 * v],
                                            scene.positions(0)[3 * v + 1] - rest[3 * v + 1]);
            if (carriedWeight == 0.0)
                QVERIFY2(shift < 1e-3, qPrintable(QString("vertex %1 moved %2").arg(v).arg(shift)));
            moved += shift > 1.0;
        }
        QVERIFY2(moved > 20, qPrintable(QString::number(moved)));
        for (size_t j = 0; j < skeleton.joints.size(); ++j) {
            const double shift = (scene.joints(0)[j] - skeleton.joints[j].position).norm();
            QVERIFY(carried[j] && int(j) != turned ? shift > 1.0 : shift < 1e-9);
        }
    }

    void piecesMoveWithTheJointTheyHangFrom() {
        // The person icon's head is a circle of its own above the body.
        const test::Rigged person = test::rigFile(test::shapePath("fontawesome_person.svg"));
        QVERIFY(person.model.shapes.size() >= 2);
        const auto attachments = rig::attachPieces(person.model, person.rigs);
        QVERIFY(attachments[1].attached());
        PosedScene scene;
        const auto meshes = scene.bind(person.model, person.rigs);
        std::vector<rig::Pose> poses;
        for (const rig::ShapeRig& r : person.rigs)
            poses.push_back(rig::Pose::rest(r.skeleton));
        // The body steps 10 units to the right: the head goes with it, whole.
        poses[0].rootTranslation = geometry::Vec3(10.0, 0.0, 0.0);
        scene.pose(person.rigs, poses);
        QVERIFY(scene.pieceMotion(0).isApprox(Eigen::Isometry3d::Identity()));
        QVERIFY((scene.pieceMotion(1).translation() - geometry::Vec3(10.0, 0.0, 0.0)).norm() <
                1e-9);
        const auto& head = scene.positions(1);
        QCOMPARE(head.size(), meshes[1].positions.size());
        for (size_t v = 0; v < head.size() / 3; ++v) {
            QVERIFY(std::abs(head[3 * v] - meshes[1].positions[3 * v] - 10.0f) < 1e-3);
            QVERIFY(std::abs(head[3 * v + 1] - meshes[1].positions[3 * v + 1]) < 1e-3);
        }
        const auto& headJoints = person.rigs[1].skeleton.joints;
        for (size_t j = 0; j < headJoints.size(); ++j)
            QVERIFY((scene.joints(1)[j] - headJoints[j].position - geometry::Vec3(10.0, 0.0, 0.0))
                        .norm() < 1e-9);
    }
};

QTEST_GUILESS_MAIN(TestStudioLayout)
#include "tst_studio_layout.moc"
