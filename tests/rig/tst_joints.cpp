#include <QtTest>

#include <QDir>

#include "inkrig/rig/symmetrise_joints.h"
#include "rig_fixtures.h"
#include "synthetic_shapes.h"

using namespace inkrig;
using namespace inkrig::rig;
using namespace inkrig::test;

namespace {

Rigged rigOutlines(std::vector<geometry::Outline> outlines, const RigParams& params = {}) {
    auto model = geometry::buildModel(outlines, {});
    if (!model)
        qFatal("%s", model.error().message.c_str());
    auto rigs = buildRig(*model, params);
    if (!rigs)
        qFatal("%s", rigs.error().message.c_str());
    return {std::move(*model), std::move(*rigs)};
}

std::vector<const Joint*> limbJoints(const Skeleton& skeleton) {
    std::vector<const Joint*> joints;
    for (const auto& j : skeleton.joints)
        if (j.origin == JointOrigin::Limb || j.origin == JointOrigin::Connection)
            joints.push_back(&j);
    return joints;
}

QStringList allSamples() {
    QStringList names;
    for (const QFileInfo& f : QDir(QString(INKRIG_RESOURCES_DIR) + "/sketches")
                                  .entryInfoList({"*.json"}, QDir::Files, QDir::Name))
        names << f.completeBaseName();
    return names;
}

}  // namespace

class TestJoints : public QObject {
    Q_OBJECT

private slots:
    void spineTreeIsAPreOrderTree_data() {
        QTest::addColumn<QString>("sample");
        for (const QString& name : allSamples())
            QTest::newRow(qPrintable(name)) << name;
    }
    void spineTreeIsAPreOrderTree() {
        QFETCH(QString, sample);
        const Rigged r = rigFile(samplePath(sample));
        for (size_t s = 0; s < r.rigs.size(); ++s) {
            const SpineTree& tree = r.rigs[s].tree;
            const auto& shape = r.model.shapes[s];
            const size_t N = shape.prunedAxis.nodes.size();
            QCOMPARE(tree.order.size(), N);
            QCOMPARE(tree.order.front(), tree.root);
            std::vector<int> position(N);
            for (size_t i = 0; i < N; ++i)
                position[tree.order[i]] = static_cast<int>(i);
            for (size_t n = 0; n < N; ++n) {
                if (static_cast<int>(n) == tree.root)
                    continue;
                QVERIFY(position[tree.parent[n]] < position[n]);
                QVERIFY(tree.distance[n] > tree.distance[tree.parent[n]] - 1e-12);
            }
            // The root is the centroid of the largest junction triangle.
            double largest = 0.0;
            for (const auto& j : shape.chordalAxis.junctions)
                largest = std::max(largest, j.area);
            QVERIFY(!tree.rigid);
            const int chordal = shape.prunedAxis.chordalNode[tree.root];
            bool rootIsLargest = false;
            for (const auto& j : shape.chordalAxis.junctions)
                rootIsLargest |= j.node == chordal && j.area == largest;
            QVERIFY(rootIsLargest);
        }
    }

    void skeletonsAreValid_data() {
        QTest::addColumn<QString>("path");
        for (const QString& name : allSamples())
            QTest::newRow(qPrintable(name)) << samplePath(name);
        for (const QFileInfo& f : QDir(QString(INKRIG_SHARED_DATA_DIR) + "/shapes")
                                      .entryInfoList(QDir::Files, QDir::Name))
            QTest::newRow(qPrintable(f.fileName())) << f.filePath();
    }
    void skeletonsAreValid() {
        QFETCH(QString, path);
        const Rigged r = rigFile(path);
        QCOMPARE(r.rigs.size(), r.model.shapes.size());
        for (size_t s = 0; s < r.rigs.size(); ++s) {
            const Skeleton& skeleton = r.rigs[s].skeleton;
            const std::string problem = skeleton.validate();
            QVERIFY2(problem.empty(), problem.c_str());
            QCOMPARE(skeleton.joints.front().name, std::string("root"));
            for (const Bone& bone : skeleton.bones)
                QCOMPARE(bone.nodes.front(), skeleton.joints[bone.joint].node);
            for (const Joint& joint : skeleton.joints) {
                QVERIFY(joint.position.allFinite());
                QVERIFY(std::abs(joint.orientation.norm() - 1.0) < 1e-9);
            }
        }
    }

    void eggIsRigid() {
        const Rigged r = rigFile(samplePath("egg"));
        QCOMPARE(r.rigs[0].skeleton.joints.size(), size_t(1));
        QVERIFY(r.model.shapes[0].chordalAxis.junctions.size() > 0);  // as the paper notes
    }

    void seaStarHasFiveArms() {
        const Rigged r = rigFile(samplePath("sea_star"));
        const Skeleton& skeleton = r.rigs[0].skeleton;
        const auto limbs = limbJoints(skeleton);
        QCOMPARE(limbs.size(), size_t(5));
        for (const Joint* j : limbs)
            QCOMPARE(j->parent, 0);
    }

    void dollHasHeadArmsAndLegs() {
        const Rigged r = rigFile(samplePath("doll"));
        const Skeleton& skeleton = r.rigs[0].skeleton;
        auto limbs = limbJoints(skeleton);
        QCOMPARE(limbs.size(), size_t(5));
        const Vec3 root = skeleton.joints[0].position;
        std::sort(limbs.begin(), limbs.end(),
                  [](const Joint* a, const Joint* b) { return a->position.y() > b->position.y(); });
        // Head on top, legs at the bottom, one arm each side, the root in the torso between.
        const Joint* head = limbs[0];
        QVERIFY(head->position.y() > root.y());
        QVERIFY(std::abs(head->position.x() - root.x()) < 40);
        QVERIFY(limbs[3]->position.y() < root.y() && limbs[4]->position.y() < root.y());
        const double armSide =
            (limbs[1]->position.x() - root.x()) * (limbs[2]->position.x() - root.x());
        QVERIFY(armSide < 0);
        QVERIFY(limbs[1]->position.y() > root.y() && limbs[2]->position.y() > root.y());
    }

    void handHasFiveFingers() {
        const Rigged r = rigFile(samplePath("hand"));
        const auto limbs = limbJoints(r.rigs[0].skeleton);
        QVERIFY2(limbs.size() == 5 || limbs.size() == 6,
                 qPrintable(QString::number(limbs.size())));  // a wrist is acceptable
    }

    void robotIsJointedWhereItsPartsWereDrawnOn() {
        const Rigged r = rigFile(samplePath("robot"));
        QCOMPARE(r.model.shapes.size(), size_t(1));
        const Skeleton& skeleton = r.rigs[0].skeleton;
        QCOMPARE(countOrigin(skeleton, JointOrigin::Connection), 5);
        QCOMPARE(countOrigin(skeleton, JointOrigin::Limb), 0);
    }

    void sensitivityGivesMoreJoints_data() {
        QTest::addColumn<QString>("path");
        QTest::newRow("lobster") << samplePath("lobster");
        QTest::newRow("deer") << samplePath("deer");
        QTest::newRow("octopus") << shapePath("mpeg7_octopus-1.gif");
        QTest::newRow("gecko") << shapePath("gameicons_lorc_gecko.svg");
    }
    void sensitivityGivesMoreJoints() {
        QFETCH(QString, path);
        size_t previous = 0;
        for (double sensitivity : {0.25, 0.5, 1.0, 2.0, 4.0}) {
            RigParams params;
            params.joints.sensitivity = sensitivity;
            params.joints.chains = false;
            const size_t count = limbJoints(rigFile(path, params).rigs[0].skeleton).size();
            QVERIFY2(
                count >= previous,
                qPrintable(
                    QString("sensitivity %1: %2 < %3").arg(sensitivity).arg(count).arg(previous)));
            previous = count;
        }
    }

    void smallPartsAreRemoved() {
        RigParams keepAll;
        keepAll.joints.minPartSize = 0.0;
        const size_t all = limbJoints(rigFile(samplePath("egg"), keepAll).rigs[0].skeleton).size();
        const size_t filtered = limbJoints(rigFile(samplePath("egg")).rigs[0].skeleton).size();
        QVERIFY(filtered < all || all == 0);
        QCOMPARE(filtered, size_t(0));
    }

    void longPartGetsAChain() {
        const Rigged snake = rigOutlines({capsule(800, 30)});
        const Skeleton& skeleton = snake.rigs[0].skeleton;
        QCOMPARE(countOrigin(skeleton, JointOrigin::Limb), 0);
        const int chain = countOrigin(skeleton, JointOrigin::Chain);
        QVERIFY2(chain >= 3, qPrintable(QString::number(chain)));
        // Evenly along it: about chainSpacing (3) widths (60 units) apart.
        std::vector<double> xs;
        for (const Joint& j : skeleton.joints) {
            xs.push_back(j.position.x());
            if (j.origin == JointOrigin::Chain)
                QCOMPARE(j.type, JointType::Hinge);
        }
        std::sort(xs.begin(), xs.end());
        for (size_t i = 1; i < xs.size(); ++i)
            QVERIFY2(xs[i] - xs[i - 1] > 90 && xs[i] - xs[i - 1] < 270,
                     qPrintable(QString::number(xs[i] - xs[i - 1])));
    }

    void compactBlobStaysRigid() {
        const Rigged blob = rigOutlines({ellipse(120, 90)});
        QCOMPARE(blob.rigs[0].skeleton.joints.size(), size_t(1));
    }

    void chainsCanBeSwitchedOff() {
        RigParams params;
        params.joints.chains = false;
        QCOMPARE(rigOutlines({capsule(800, 30)}, params).rigs[0].skeleton.joints.size(), size_t(1));
    }

    void bendGetsAJoint() {
        // An L-shaped tube: a joint near the corner, besides the chains along both arms.
        const Rigged r = rigOutlines({geometry::Outline{
            {{0, 0}, {600, 0}, {600, 60}, {60, 60}, {60, 600}, {0, 600}}, {}, false}});
        bool nearCorner = false;
        for (const Joint& j : r.rigs[0].skeleton.joints)
            nearCorner |= j.parent >= 0 && (j.position.head<2>() - Vec2(30, 30)).norm() < 90;
        QVERIFY(nearCorner);
    }

    void namesAreReadable() {
        const Rigged r = rigFile(samplePath("lobster"));
        const Skeleton& skeleton = r.rigs[0].skeleton;
        QCOMPARE(skeleton.joints[0].name, std::string("root"));
        const QRegularExpression pattern("^limb_[0-9]+_joint_[0-9]+$");
        for (size_t j = 1; j < skeleton.joints.size(); ++j)
            QVERIFY(pattern.match(QString::fromStdString(skeleton.joints[j].name)).hasMatch());
    }

    void fingersAreHinges() {
        const Rigged r = rigFile(samplePath("hand"));
        const Skeleton& skeleton = r.rigs[0].skeleton;
        int hinges = 0;
        for (const Joint& j : skeleton.joints) {
            if (j.origin != JointOrigin::Limb)
                continue;
            hinges += j.type == JointType::Hinge;
            if (j.type == JointType::Hinge)
                QVERIFY(j.limits.minAngle < 0 && j.limits.maxAngle > 0);
        }
        QVERIFY2(hinges >= 4, qPrintable(QString::number(hinges)));
        QCOMPARE(skeleton.joints[0].type, JointType::Ball);
    }

    // Symmetric drawings get symmetric skeletons: the doll's arms both get an elbow (once only
    // its right arm had one), mirrored joints sit at mirrored places with the same types.
    void symmetricDrawingsGetSymmetricSkeletons_data() {
        QTest::addColumn<QString>("name");
        for (const char* name : {"doll", "robot", "sea_star"})
            QTest::newRow(name) << name;
    }
    void symmetricDrawingsGetSymmetricSkeletons() {
        QFETCH(QString, name);
        const Rigged r = rigFile(samplePath(name));
        const MirrorAxis axis = findMirrorAxis(r.model.shapes[0].shape);
        QVERIFY2(axis.symmetric, qPrintable(QString("%1 %2").arg(axis.meanError).arg(axis.maxError)));
        QVERIFY(axis.meanError <= kMirrorMeanTolerance && axis.maxError <= kMirrorMaxTolerance);
        const Skeleton& skeleton = r.rigs[0].skeleton;
        // Every joint away from the axis has a mirror joint of the same type.
        Eigen::AlignedBox3d box;
        for (const auto& p : r.model.shapes[0].surface.positions)
            box.extend(p);
        const double reach = 0.04 * box.diagonal().norm();
        for (const Joint& joint : skeleton.joints) {
            const Vec2 mirror(2.0 * axis.x - joint.position.x(), joint.position.y());
            if (std::abs(joint.position.x() - axis.x) < reach)
                continue;  // on the axis: the head, the root
            const Joint* twin = nullptr;
            for (const Joint& other : skeleton.joints)
                if ((other.position.head<2>() - mirror).norm() < reach)
                    twin = &other;
            QVERIFY2(twin, qPrintable(QString::fromStdString(joint.name) + " has no mirror joint"));
            QCOMPARE(twin->type, joint.type);
        }
        // Off, the doll is as it was: one elbow only.
        if (name == "doll") {
            RigParams params;
            params.joints.symmetric = false;
            const Rigged lopsided = rigFile(samplePath(name), params);
            QCOMPARE(lopsided.rigs[0].skeleton.joints.size() + 1, skeleton.joints.size());
        }
    }

    // A drawing and its mirror image get mirrored skeletons: the same joints at mirrored places
    // (the rules do not favour a side), over the bundled samples and the real shapes.
    void mirroredDrawingsGetMirroredSkeletons_data() {
        QTest::addColumn<QString>("path");
        for (const QString& name : allSamples())
            QTest::newRow(qPrintable(name)) << samplePath(name);
        for (const char* file : {"fontawesome_horse.svg", "gameicons_lorc_sprint.svg",
                                 "mpeg7_dog-1.gif", "gameicons_lorc_scorpion.svg",
                                 "fontawesome_spider.svg", "mpeg7_teddy-01.gif"})
            QTest::newRow(file) << shapePath(file);
    }
    void mirroredDrawingsGetMirroredSkeletons() {
        QFETCH(QString, path);
        auto file = io::readOutlines(path);
        QVERIFY(file);
        std::vector<geometry::Outline> mirroredOutlines = file->outlines;
        for (geometry::Outline& outline : mirroredOutlines) {
            for (Vec2& p : outline.points)
                p.x() = -p.x();
            std::reverse(outline.points.begin(), outline.points.end());
            if (!outline.pressure.empty())
                std::reverse(outline.pressure.begin(), outline.pressure.end());
        }
        const Rigged a = rigOutlines(file->outlines);
        const Rigged b = rigOutlines(mirroredOutlines);
        QCOMPARE(b.rigs.size(), a.rigs.size());
        for (size_t s = 0; s < a.rigs.size(); ++s) {
            const Skeleton& left = a.rigs[s].skeleton;
            const Skeleton& right = b.rigs[s].skeleton;
            Eigen::AlignedBox3d box;
            for (const auto& p : a.model.shapes[s].surface.positions)
                box.extend(p);
            const double reach = 0.05 * box.diagonal().norm();
            size_t matched = 0, counted = 0;
            for (const Joint& joint : left.joints) {
                if (joint.parent < 0)
                    continue;  // the largest junction triangle of a round body is a near tie
                ++counted;
                for (const Joint& other : right.joints)
                    if ((Vec2(-other.position.x(), other.position.y()) - joint.position.head<2>())
                            .norm() < reach) {
                        ++matched;
                        break;
                    }
            }
            // Meshing a mirror image is not bit-exact (samples start elsewhere on the outline),
            // so a joint on a borderline part may come or go: at most one in ten.
            QVERIFY2(std::abs(double(left.joints.size()) - double(right.joints.size())) <=
                         std::max(1.0, 0.1 * double(left.joints.size())),
                     qPrintable(QString("%1 vs %2").arg(left.joints.size()).arg(right.joints.size())));
            QVERIFY2(matched + 1 >= counted || double(matched) >= 0.85 * double(counted),
                     qPrintable(QString("%1 of %2").arg(matched).arg(counted)));
        }
    }

    void invalidParametersFail() {
        auto model = geometry::buildModel(std::vector<geometry::Outline>{circle(100)}, {});
        QVERIFY(model);
        RigParams params;
        params.joints.sensitivity = 0;
        auto rigs = buildRig(*model, params);
        QVERIFY(!rigs);
        QCOMPARE(rigs.error().code, ErrorCode::InvalidParameter);
        params = {};
        params.weights.blend = -1;
        QCOMPARE(buildRig(*model, params).error().code, ErrorCode::InvalidParameter);
    }
};

QTEST_GUILESS_MAIN(TestJoints)
#include "tst_joints.moc"
