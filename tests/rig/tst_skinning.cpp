#include <QtTest>

#include <QDir>

#include "inkrig/geometry/winding_tree.h"
#include "inkrig/rig/make_demo_motion.h"
#include "inkrig/rig/pose.h"
#include "inkrig/rig/skin_mesh.h"
#include "rig_fixtures.h"

using namespace inkrig;
using namespace inkrig::rig;
using namespace inkrig::test;

Q_DECLARE_METATYPE(inkrig::rig::WeightMethod)

namespace {

double diagonal(const geometry::Surface& s) {
    Eigen::AlignedBox3d box;
    for (const auto& p : s.positions)
        box.extend(p);
    return box.diagonal().norm();
}

std::vector<float> skin(const SkinningMesh& mesh, const std::vector<SkinMatrix>& matrices,
                        bool dualQuaternion) {
    std::vector<float> out(mesh.positions.size());
    if (dualQuaternion)
        skinDualQuaternion(mesh, matrices, out.data());
    else
        skinLinear(mesh, matrices, out.data());
    return out;
}

// Two joints on the x axis, one vertex ring around the second joint, weighted half and half:
// the textbook case where linear blending collapses under twist and dual quaternions do not.
struct TwoBones {
    Skeleton skeleton;
    SkinningMesh mesh;
};
TwoBones twoBones() {
    TwoBones t;
    Joint root;
    root.name = "root";
    Joint child;
    child.name = "limb_1_joint_1";
    child.parent = 0;
    child.type = JointType::Ball;
    child.limits = {0, 0, 3.14, 3.14};
    child.position = Vec3(10, 0, 0);
    t.skeleton.joints = {root, child};
    for (int k = 0; k < 16; ++k) {
        const double a = 2 * M_PI * k / 16;
        for (float v :
             {10.0f, static_cast<float>(2 * std::cos(a)), static_cast<float>(2 * std::sin(a))})
            t.mesh.positions.push_back(v);
        for (float v : {0.0f, static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a))})
            t.mesh.normals.push_back(v);
        t.mesh.joints.push_back({0, 1, 0, 0});
        t.mesh.weights.push_back({0.5f, 0.5f, 0.0f, 0.0f});
    }
    return t;
}

// The limb's radius at a joint: the median half-width along the bones it starts (its own
// part; the node it sits on may be a junction as wide as the body).
double limbRadius(const geometry::ShapeModel& shape, const Skeleton& skeleton, int joint) {
    std::vector<double> radii;
    for (const Bone& bone : skeleton.bones)
        if (bone.joint == joint)
            for (const BoneFrame& frame : bone.frames)
                radii.push_back(frame.radius);
    if (radii.empty())
        return shape.prunedAxis.radius[size_t(skeleton.joints[size_t(joint)].node)];
    std::nth_element(radii.begin(), radii.begin() + ptrdiff_t(radii.size() / 2), radii.end());
    return radii[radii.size() / 2];
}

// How many of a ball's grid points are inside the surface (winding number above ½): the solid
// volume within the ball, a fold through itself counted once.
int pointsInside(const geometry::WindingTree& tree, const Vec3& centre, double reach) {
    constexpr int kSteps = 7;  // grid points per ball radius
    const double h = reach / kSteps;
    int inside = 0;
    for (int i = -kSteps; i <= kSteps; ++i)
        for (int j = -kSteps; j <= kSteps; ++j)
            for (int k = -kSteps; k <= kSteps; ++k) {
                const Vec3 offset = h * Vec3(i, j, k);
                if (offset.norm() <= reach && tree.windingNumber(centre + offset) > 0.5)
                    ++inside;
            }
    return inside;
}

// The skin around a joint bent by `angle` about the sketch normal, against its rest: the
// solid volume within 1.5 limb radii of the joint (a collapse or a candy wrapper loses it),
// and the triangles there whose normal turned against their main bone's turn (a fold
// through itself).
struct Bend {
    double volumeKept = 1.0;
    int flipped = 0;
};
Bend bendJoint(const geometry::ShapeModel& shape, const Skeleton& skeleton,
               const SkinWeights& weights, int joint, double angle, bool dualQuaternion) {
    const geometry::Surface& surface = shape.surface;
    const SkinningMesh mesh = SkinningMesh::from(surface, weights);
    Pose pose = Pose::rest(skeleton);
    pose.rotations[size_t(joint)] = Eigen::AngleAxisd(angle, Vec3::UnitZ());
    const auto matrices = skinningMatrices(skeleton, pose);
    const std::vector<float> skinned = skin(mesh, matrices, dualQuaternion);
    std::vector<Vec3> posed(surface.positions.size());
    for (size_t v = 0; v < posed.size(); ++v)
        posed[v] = Vec3(skinned[3 * v], skinned[3 * v + 1], skinned[3 * v + 2]);
    const Vec3 centre = skeleton.joints[size_t(joint)].position;
    const Vec3 moved = posedTransforms(skeleton, pose)[size_t(joint)].translation();
    const double reach = 1.5 * limbRadius(shape, skeleton, joint);

    geometry::WindingTree tree(surface.triangles);
    tree.build(surface.positions);
    const int rest = pointsInside(tree, centre, reach);
    tree.refit(posed);
    const int bent = pointsInside(tree, moved, reach);
    Bend bend;
    bend.volumeKept = rest > 0 ? double(bent) / rest : 1.0;
    for (const geometry::Tri& t : surface.triangles) {
        const Vec3 &a = surface.positions[size_t(t[0])], &b = surface.positions[size_t(t[1])],
                   &c = surface.positions[size_t(t[2])];
        if ((a - centre).norm() > reach || (b - centre).norm() > reach ||
            (c - centre).norm() > reach)
            continue;
        const Vec3 &pa = posed[size_t(t[0])], &pb = posed[size_t(t[1])], &pc = posed[size_t(t[2])];
        // The main bone of the triangle's first vertex turns its rest normal.
        const Eigen::Matrix3d turn =
            matrices[weights.joints[size_t(t[0])][0]].leftCols<3>().cast<double>();
        if ((turn * (b - a).cross(c - a)).dot((pb - pa).cross(pc - pa)) < 0.0)
            ++bend.flipped;
    }
    return bend;
}

}  // namespace

class TestSkinning : public QObject {
    Q_OBJECT

private slots:
    void weightsAreValidEverywhere_data() {
        QTest::addColumn<QString>("path");
        QTest::addColumn<WeightMethod>("method");
        QStringList paths;
        for (const QFileInfo& f : QDir(QString(INKRIG_RESOURCES_DIR) + "/sketches")
                                      .entryInfoList({"*.json"}, QDir::Files, QDir::Name))
            paths << f.filePath();
        for (const QFileInfo& f : QDir(QString(INKRIG_SHARED_DATA_DIR) + "/shapes")
                                      .entryInfoList(QDir::Files, QDir::Name))
            paths << f.filePath();
        for (const QString& path : paths) {
            QTest::newRow(qPrintable(QFileInfo(path).fileName() + " heat"))
                << path << WeightMethod::Heat;
            QTest::newRow(qPrintable(QFileInfo(path).fileName() + " smooth"))
                << path << WeightMethod::Smooth;
            QTest::newRow(qPrintable(QFileInfo(path).fileName() + " paper"))
                << path << WeightMethod::Paper;
        }
    }
    void weightsAreValidEverywhere() {
        QFETCH(QString, path);
        QFETCH(WeightMethod, method);
        RigParams params;
        params.weights.method = method;
        const Rigged r = rigFile(path, params);
        for (size_t s = 0; s < r.rigs.size(); ++s) {
            const ShapeRig& rig = r.rigs[s];
            QCOMPARE(rig.weights.joints.size(), r.model.shapes[s].surface.positions.size());
            const std::string problem =
                rig.weights.validate(static_cast<int>(rig.skeleton.joints.size()));
            QVERIFY2(problem.empty(), problem.c_str());
        }
    }

    // Bone heat leaves no tear: across no edge of any drawing do the weights jump by more than
    // 0.35 (the falloff along the spine jumps by more than 0.9 on 34 of these 48 drawings, by
    // a whole bone's weight).
    void heatWeightsDoNotTear_data() { weightsAreValidEverywhere_data(); }
    void heatWeightsDoNotTear() {
        QFETCH(QString, path);
        QFETCH(WeightMethod, method);
        if (method != WeightMethod::Heat)
            QSKIP("bone heat only");
        const Rigged r = rigFile(path, {});
        for (size_t s = 0; s < r.rigs.size(); ++s) {
            const WeightJumps jumps =
                measureWeightJumps(r.model.shapes[s].surface.triangles, r.rigs[s].weights);
            QVERIFY(jumps.edges > 0);
            QVERIFY2(jumps.largest <= 0.35,
                     qPrintable(QString("shape %1: %2").arg(s).arg(jumps.largest)));
            QCOMPARE(jumps.overHalf, 0);
        }
    }

    // Every joint of the bundled samples bent 90° each way in the drawing's plane: the skin
    // within 1.5 limb radii of the joint (its solid volume, its triangles turned inside out),
    // with bone heat against the falloff along the spine, for linear blend skinning (what the
    // glb carries) and dual quaternions (the studio's choice for volume). Bone heat folds fewer
    // triangles in both, and keeps at least 80% of the volume at every bend with dual
    // quaternions, 75% with linear blending (which shrinks a bend's middle by cos 45° across
    // and along the limb alike).
    void bentJointsFoldLessWithBoneHeat_data() {
        QTest::addColumn<QString>("sample");
        for (const QFileInfo& f : QDir(QString(INKRIG_RESOURCES_DIR) + "/sketches")
                                      .entryInfoList({"*.json"}, QDir::Files, QDir::Name))
            QTest::newRow(qPrintable(f.baseName())) << f.baseName();
    }
    void bentJointsFoldLessWithBoneHeat() {
        QFETCH(QString, sample);
        struct Worst {
            double least = 1.0;
            int flipped = 0;
        };
        auto bendAll = [&](WeightMethod method, bool dualQuaternion) {
            RigParams params;
            params.weights.method = method;
            const Rigged r = rigFile(samplePath(sample), params);
            Worst worst;
            for (size_t s = 0; s < r.rigs.size(); ++s) {
                const Skeleton& skeleton = r.rigs[s].skeleton;
                for (int j = 1; j < int(skeleton.joints.size()); ++j)
                    for (const double angle : {M_PI / 2, -M_PI / 2}) {
                        const Bend bend = bendJoint(r.model.shapes[s], skeleton, r.rigs[s].weights,
                                                    j, angle, dualQuaternion);
                        worst.least = std::min(worst.least, bend.volumeKept);
                        worst.flipped += bend.flipped;
                    }
            }
            return worst;
        };
        for (const bool dualQuaternion : {false, true}) {
            const Worst heat = bendAll(WeightMethod::Heat, dualQuaternion);
            const Worst smooth = bendAll(WeightMethod::Smooth, dualQuaternion);
            qInfo(
                "%s, %s: least volume kept %.1f%% with bone heat, %.1f%% with the falloff; "
                "folded triangles %d and %d",
                qPrintable(sample), dualQuaternion ? "dual quaternions" : "linear blending",
                100.0 * heat.least, 100.0 * smooth.least, heat.flipped, smooth.flipped);
            QVERIFY(heat.flipped <= smooth.flipped);
            QVERIFY2(heat.least >= (dualQuaternion ? 0.8 : 0.75),
                     qPrintable(QString::number(heat.least)));
        }
    }

    // A joint edit keeps the surface, the spine and the binding, so the bone-heat system is
    // used again, and the weights are those a fresh one gives; another surface gets its own.
    void heatSystemIsUsedAgainAfterAJointEdit() {
        const Rigged r = rigFile(samplePath("doll"));
        const ShapeRig& first = r.rigs[0];
        QVERIFY(first.heat);
        const geometry::ShapeModel& shape = r.model.shapes[0];
        // A joint removed: its place is the first non-root joint's.
        const JointEdit edit = JointEdit::remove(first.skeleton.joints[1].position.head<2>());
        const std::vector<std::pair<int, JointEdit>> edits{{0, edit}};
        const ShapeRig again = buildShapeRig(shape, {}, edits, nullptr, first.heat);
        QVERIFY(again.skeleton.joints.size() < first.skeleton.joints.size());
        QCOMPARE(again.heat.get(), first.heat.get());
        const ShapeRig fresh = buildShapeRig(shape, {}, edits);
        QVERIFY(fresh.heat.get() != first.heat.get());
        QVERIFY(again.weights.joints == fresh.weights.joints);
        QVERIFY(again.weights.weights == fresh.weights.weights);
        const Rigged other = rigFile(samplePath("robot"));
        const ShapeRig robot = buildShapeRig(other.model.shapes[0], {}, {}, nullptr, first.heat);
        QVERIFY(robot.heat.get() != first.heat.get());
        QVERIFY(robot.weights.weights == other.rigs[0].weights.weights);
    }

    // The measure itself: a jump is half the L1 change of the weight vector.
    void weightJumpsAreHalfTheChange() {
        SkinWeights weights;
        weights.joints = {{0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}};
        weights.weights = {{1.0f, 0, 0, 0}, {1.0f, 0, 0, 0}, {0.75f, 0.25f, 0, 0}};
        const WeightJumps jumps = measureWeightJumps({{0, 1, 2}}, weights);
        // A closed surface holds each edge once each way: the ones running up are counted,
        // here 0-1 (a jump of 1) and 1-2 (0.75).
        QCOMPARE(jumps.edges, 2);
        QCOMPARE(jumps.largest, 1.0);
        QCOMPARE(jumps.overHalf, 2);
        QCOMPARE(jumps.overNineTenths, 1);
    }

    void restPoseReproducesTheMesh_data() {
        QTest::addColumn<QString>("sample");
        QTest::addColumn<bool>("dualQuaternion");
        for (const char* name : {"doll", "hand", "lobster", "robot", "egg"}) {
            QTest::newRow(qPrintable(QString(name) + " lbs")) << QString(name) << false;
            QTest::newRow(qPrintable(QString(name) + " dqs")) << QString(name) << true;
        }
    }
    void restPoseReproducesTheMesh() {
        QFETCH(QString, sample);
        QFETCH(bool, dualQuaternion);
        const Rigged r = rigFile(samplePath(sample));
        const auto& surface = r.model.shapes[0].surface;
        const SkinningMesh mesh = SkinningMesh::from(surface, r.rigs[0].weights);
        const auto matrices = skinningMatrices(r.rigs[0].skeleton, Pose::rest(r.rigs[0].skeleton));
        const std::vector<float> out = skin(mesh, matrices, dualQuaternion);
        const double tolerance = 1e-6 * diagonal(surface);
        for (size_t v = 0; v < surface.positions.size(); ++v)
            for (int k = 0; k < 3; ++k)
                QVERIFY(std::abs(out[3 * v + k] - mesh.positions[3 * v + k]) <= tolerance);
    }

    void oneJointMovesOnlyItsPart_data() {
        QTest::addColumn<QString>("sample");
        QTest::addColumn<bool>("dualQuaternion");
        for (const char* name : {"doll", "lobster", "deer"}) {
            QTest::newRow(qPrintable(QString(name) + " lbs")) << QString(name) << false;
            QTest::newRow(qPrintable(QString(name) + " dqs")) << QString(name) << true;
        }
    }
    void oneJointMovesOnlyItsPart() {
        QFETCH(QString, sample);
        QFETCH(bool, dualQuaternion);
        const Rigged r = rigFile(samplePath(sample));
        const Skeleton& skeleton = r.rigs[0].skeleton;
        const auto& weights = r.rigs[0].weights;
        const SkinningMesh mesh = SkinningMesh::from(r.model.shapes[0].surface, weights);
        const double tolerance = 1e-6 * diagonal(r.model.shapes[0].surface);
        for (size_t j = 1; j < skeleton.joints.size(); ++j) {
            std::vector<bool> moving(skeleton.joints.size(), false);
            moving[j] = true;
            for (size_t k = j + 1; k < skeleton.joints.size(); ++k)
                moving[k] = moving[skeleton.joints[k].parent];
            Pose pose = Pose::rest(skeleton);
            pose.rotations[j] = Eigen::AngleAxisd(0.5, Vec3::UnitZ());
            const std::vector<float> out =
                skin(mesh, skinningMatrices(skeleton, pose), dualQuaternion);
            int moved = 0;
            for (size_t v = 0; v < weights.joints.size(); ++v) {
                bool influenced = false;
                for (int k = 0; k < kMaxInfluences; ++k)
                    influenced |= weights.weights[v][k] > 0 && moving[weights.joints[v][k]];
                const double shift = Eigen::Vector3f(out[3 * v] - mesh.positions[3 * v],
                                                     out[3 * v + 1] - mesh.positions[3 * v + 1],
                                                     out[3 * v + 2] - mesh.positions[3 * v + 2])
                                         .norm();
                if (!influenced)
                    QVERIFY2(shift <= tolerance,
                             qPrintable(QString("joint %1 moved vertex %2").arg(j).arg(v)));
                moved += shift > tolerance;
            }
            QVERIFY2(moved > 0, qPrintable(QString("joint %1 moves nothing").arg(j)));
        }
    }

    void posedTransformsCompose() {
        const Rigged r = rigFile(samplePath("doll"));
        const Skeleton& skeleton = r.rigs[0].skeleton;
        const auto rest = restTransforms(skeleton);
        Pose pose = Pose::rest(skeleton);
        for (size_t j = 0; j < pose.rotations.size(); ++j)
            pose.rotations[j] = Eigen::AngleAxisd(0.1 * j, Vec3(0.3, 0.4, 1).normalized());
        pose.rootTranslation = Vec3(5, -3, 2);
        const auto posed = posedTransforms(skeleton, pose);
        for (size_t j = 1; j < skeleton.joints.size(); ++j) {
            const int p = skeleton.joints[j].parent;
            const Eigen::Isometry3d expected =
                posed[p] * rest[p].inverse() * rest[j] * Eigen::Isometry3d(pose.rotations[j]);
            QVERIFY((expected.matrix() - posed[j].matrix()).norm() < 1e-9);
        }
        QVERIFY((posed[0].translation() - (rest[0].translation() + pose.rootTranslation)).norm() <
                1e-9);
    }

    void brokenPosesGiveNoNaN() {
        const Rigged r = rigFile(samplePath("hand"));
        const Skeleton& skeleton = r.rigs[0].skeleton;
        Pose pose = Pose::rest(skeleton);
        pose.rotations[1] = Eigen::Quaterniond(0, 0, 0, 0);
        if (pose.rotations.size() > 2)
            pose.rotations[2] = Eigen::Quaterniond(std::nan(""), 0, 0, 1);
        pose.rotations.pop_back();  // one rotation missing
        pose.rootTranslation = Vec3(std::nan(""), 0, 0);
        const SkinningMesh mesh = SkinningMesh::from(r.model.shapes[0].surface, r.rigs[0].weights);
        for (bool dq : {false, true}) {
            const std::vector<float> out = skin(mesh, skinningMatrices(skeleton, pose), dq);
            for (float v : out)
                QVERIFY(std::isfinite(v));
        }
    }

    void degenerateBoneGivesNoNaN() {
        TwoBones t = twoBones();
        t.skeleton.joints[1].position = t.skeleton.joints[0].position;  // zero-length bone
        Pose pose = Pose::rest(t.skeleton);
        pose.rotations[1] = Eigen::AngleAxisd(1.0, Vec3::UnitZ());
        for (bool dq : {false, true})
            for (float v : skin(t.mesh, skinningMatrices(t.skeleton, pose), dq))
                QVERIFY(std::isfinite(v));
    }

    void dualQuaternionsKeepVolumeUnderTwist() {
        TwoBones t = twoBones();
        Pose pose = Pose::rest(t.skeleton);
        pose.rotations[1] = Eigen::AngleAxisd(M_PI * 0.9, Vec3::UnitX());  // twist about the bone
        const auto matrices = skinningMatrices(t.skeleton, pose);
        const std::vector<float> linear = skin(t.mesh, matrices, false);
        const std::vector<float> dual = skin(t.mesh, matrices, true);
        double linearRadius = 0, dualRadius = 0;
        for (size_t v = 0; v < t.mesh.vertexCount(); ++v) {
            linearRadius += std::hypot(linear[3 * v + 1], linear[3 * v + 2]) / t.mesh.vertexCount();
            dualRadius += std::hypot(dual[3 * v + 1], dual[3 * v + 2]) / t.mesh.vertexCount();
        }
        QVERIFY2(linearRadius < 0.5,
                 qPrintable(QString::number(linearRadius)));  // the candy wrapper
        QVERIFY2(std::abs(dualRadius - 2.0) < 1e-3, qPrintable(QString::number(dualRadius)));
    }

    void limitsAreEnforced() {
        Skeleton skeleton;
        Joint root;
        root.name = "root";
        Joint hinge;
        hinge.name = "h";
        hinge.parent = 0;
        hinge.type = JointType::Hinge;
        hinge.limits = {-0.5, 1.0, 0, 0};
        Joint ball;
        ball.name = "b";
        ball.parent = 1;
        ball.type = JointType::Ball;
        ball.limits = {0, 0, 0.4, 0.2};
        skeleton.joints = {root, hinge, ball};
        Pose pose = Pose::rest(skeleton);
        pose.rotations[1] =
            Eigen::AngleAxisd(2.0, Vec3::UnitZ()) * Eigen::AngleAxisd(0.7, Vec3::UnitX());
        pose.rotations[2] = Eigen::AngleAxisd(1.2, Vec3::UnitY());
        const Pose clamped = clampToLimits(skeleton, pose);
        const Eigen::AngleAxisd h(clamped.rotations[1]);
        QVERIFY(std::abs(h.angle() - 1.0) < 1e-9 && std::abs(std::abs(h.axis().z()) - 1.0) < 1e-9);
        const Eigen::AngleAxisd b(clamped.rotations[2]);
        QVERIFY(std::abs(b.angle() - 0.4) < 1e-9);
        const Pose again = clampToLimits(skeleton, clamped);
        for (int j = 0; j < 3; ++j)
            QVERIFY(again.rotations[j].angularDistance(clamped.rotations[j]) < 1e-9);
    }

    void demoMotionStaysInLimits() {
        const Rigged r = rigFile(samplePath("lobster"));
        const Skeleton& skeleton = r.rigs[0].skeleton;
        const SampledClip clip = makeDemoMotion(skeleton, 2.0, 24.0);
        QCOMPARE(clip.frames.size(), size_t(49));
        QCOMPARE(clip.durationSeconds(), 2.0);
        double largest = 0.0;
        for (const Pose& pose : clip.frames) {
            const Pose clamped = clampToLimits(skeleton, pose);
            for (size_t j = 0; j < skeleton.joints.size(); ++j) {
                QVERIFY(pose.rotations[j].angularDistance(clamped.rotations[j]) < 1e-6);
                largest = std::max(
                    largest, pose.rotations[j].angularDistance(Eigen::Quaterniond::Identity()));
            }
        }
        QVERIFY(largest > 0.2);  // it does move
        for (size_t j = 0; j < skeleton.joints.size(); ++j) {
            QVERIFY(clip.frames.front().rotations[j].angularDistance(
                        Eigen::Quaterniond::Identity()) < 1e-9);
            QVERIFY(clip.frames.back().rotations[j].angularDistance(
                        Eigen::Quaterniond::Identity()) < 1e-9);
        }
        QVERIFY(makeDemoMotion(skeleton, 0.0).frames.empty());
    }
};

QTEST_GUILESS_MAIN(TestSkinning)
#include "tst_skinning.moc"
