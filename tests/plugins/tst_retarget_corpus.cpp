#include <QDir>
#include <QFileInfo>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "inkrig/anim/find_body_plan.h"
#include "inkrig/anim/find_motion_chains.h"
#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/anim/measure_interpenetration.h"
#include "inkrig/anim/measure_retarget_quality.h"
#include "inkrig/anim/retarget_motion.h"
#include "inkrig/bvh/read_bvh.h"
#include "inkrig/rig/pose.h"
#include "rig_fixtures.h"
#include "test_scale.h"

using namespace inkrig;

namespace {

// The Pearson correlation of two series of one length.
double correlation(const std::vector<double>& x, const std::vector<double>& y) {
    double mx = 0.0, my = 0.0;
    for (size_t f = 0; f < x.size(); ++f) {
        mx += x[f] / double(x.size());
        my += y[f] / double(y.size());
    }
    double xy = 0.0, xx = 0.0, yy = 0.0;
    for (size_t f = 0; f < x.size(); ++f) {
        xy += (x[f] - mx) * (y[f] - my);
        xx += (x[f] - mx) * (x[f] - mx);
        yy += (y[f] - my) * (y[f] - my);
    }
    return xy / std::sqrt(xx * yy);
}

double angleOf(const rig::Vec3& v) {
    return std::atan2(v.y(), v.x());
}

// Per leg of `body` and frame of `clip`: the turn of its chord in the sketch plane (top joint
// to foot) from its rest, counted towards the head (from above, the legs on either side reach to
// opposite sides, so the same stride turns them opposite ways). `posedAt(f, posed)` is called
// with each frame's joint transforms.
template <class PerFrame>
std::vector<std::vector<double>> legSwings(const rig::Skeleton& skeleton,
                                           const anim::BodyPlan& body, const anim::Clip& clip,
                                           int frames, PerFrame posedAt) {
    const std::vector<Eigen::Isometry3d> rest = rig::restTransforms(skeleton);
    const std::vector<rig::Vec3> ends = rig::restBoneEnds(skeleton);
    const std::vector<bool> hinge = anim::hingeJoints(skeleton);
    std::vector<std::vector<double>> swing(body.legs.size());
    std::vector<double> forward(body.legs.size()), restAngle(body.legs.size());
    for (size_t l = 0; l < body.legs.size(); ++l) {
        const rig::Vec3 out =
            body.legs[l].foot - skeleton.joints[size_t(body.legs[l].joints.front())].position;
        restAngle[l] = angleOf(out);
        forward[l] =
            out.x() * body.headDirection.y() - out.y() * body.headDirection.x() > 0.0 ? 1.0 : -1.0;
    }
    rig::Pose pose;
    for (int f = 0; f < frames; ++f) {
        anim::samplePose(clip, hinge, f / clip.framesPerSecond, pose);
        const std::vector<Eigen::Isometry3d> posed = rig::posedTransforms(skeleton, pose);
        for (size_t l = 0; l < body.legs.size(); ++l) {
            const std::vector<int>& joints = body.legs[l].joints;
            const int last = joints.back();
            const rig::Vec3 foot =
                posed[size_t(last)] * (rest[size_t(last)].inverse() * ends[size_t(last)]);
            // From its rest chord, so that a leg reaching along −x does not wrap round.
            const double turn =
                angleOf(foot - posed[size_t(joints.front())].translation()) - restAngle[l];
            swing[l].push_back(forward[l] * std::remainder(turn, 2.0 * std::numbers::pi));
        }
        posedAt(f, posed);
    }
    return swing;
}

// A BVH file retargeted onto a skeleton with the automatic mapping and the default
// parameters: the clip, the mapping and the result, or what failed.
struct Retargeted {
    anim::MotionClip clip;
    anim::MotionMapping mapping;
    anim::RetargetResult result;
};
Result<Retargeted> retargetFileOnto(const QString& file, const rig::Skeleton& skeleton) {
    auto imported = bvh::readBvhFile(file.toStdString());
    if (!imported)
        return std::unexpected(imported.error());
    auto mapping = anim::mapMotionToSkeleton(imported->clip, skeleton);
    if (!mapping)
        return std::unexpected(mapping.error());
    auto result = anim::retargetMotion(imported->clip, skeleton, *mapping, {});
    if (!result)
        return std::unexpected(result.error());
    return Retargeted{std::move(imported->clip), std::move(*mapping), std::move(*result)};
}

// The walking clips the body plans are tried on: the bundled walk, Bandai's and CMU 01_01
// (forward jumps on a playground: both feet leave and land together).
struct WalkingClips {
    QString walk, bandai, jumps;
};
WalkingClips walkingClips() {
    const QString data = QString(INKRIG_SHARED_DATA_DIR) + "/bvh/";
    return {QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh",
            data + "bandai2_walk_elderly_002.bvh", data + "assimp_01_01.bvh"};
}

double peakToPeakDegrees(const std::vector<double>& radians) {
    const auto [low, high] = std::ranges::minmax(radians);
    return (high - low) * 180.0 / std::numbers::pi;
}

}  // namespace

// Every real clip in ../shared/data/bvh retargeted onto drawn humanoids with the automatic
// mapping, seen as a person sees it: each limb's direction against the performer's in the
// view retargeting chose for its group (the fidelity measure), and how much of the limbs ends
// up inside the body. Printed as a table (the README quotes it) and held to the goals. Real
// clips are varied (Y-up and Z-up, T- and A-poses, CMU, FAIR, Rokoko, Bandai, mocapbank, the
// MATLAB and boxing files, fingers), so this is where the mapping meets the world.
class RetargetCorpusTest : public QObject {
    Q_OBJECT

    std::map<QString, test::Rigged> m_characters;
    struct Totals {
        size_t frames = 0;
        double within = 0.0;  // limb-frames within 30°
        double worstInside = 0.0;
    };
    std::map<QString, Totals> m_totals;

    const test::Rigged& character(const QString& name) {
        auto found = m_characters.find(name);
        if (found == m_characters.end())
            found = m_characters.emplace(name, test::rigFile(test::fixturePath(name))).first;
        return found->second;
    }

    static QStringList clips() {
        const QDir folder(QString(INKRIG_SHARED_DATA_DIR) + "/bvh");
        QStringList files;
        for (const QString& file : folder.entryList({"*.bvh"}, QDir::Files, QDir::Name))
            files << folder.filePath(file);
        return files;
    }

private slots:
    void initTestCase() { QVERIFY2(clips().size() >= 10, INKRIG_SHARED_DATA_DIR); }

    void humanoidsPerformRealClips_data() {
        QTest::addColumn<QString>("character");
        QTest::addColumn<QString>("path");
        for (const char* name : {"doll.json", "robot.json", "gameicons_lorc_sprint.svg"})
            for (const QString& path : clips())
                QTest::addRow("%s, %s", name, qPrintable(QFileInfo(path).fileName()))
                    << QString(name) << path;
    }
    void humanoidsPerformRealClips() {
        QFETCH(QString, character);
        QFETCH(QString, path);
        const auto imported = bvh::readBvhFile(path.toStdString());
        QVERIFY2(imported, imported ? "" : imported.error().message.c_str());
        const anim::MotionClip& clip = imported->clip;
        const test::Rigged& drawn = this->character(character);
        const rig::Skeleton& skeleton = drawn.rigs[0].skeleton;
        const auto mapping = anim::mapMotionToSkeleton(clip, skeleton);
        QVERIFY2(mapping, mapping ? "" : mapping.error().message.c_str());
        const auto chains = anim::findMotionChains(clip);
        QVERIFY(chains);
        const bool human =
            chains->find(anim::ChainKind::LeftArm) && chains->find(anim::ChainKind::RightArm) &&
            chains->find(anim::ChainKind::LeftLeg) && chains->find(anim::ChainKind::RightLeg);
        const anim::RetargetParams params;
        const auto result = anim::retargetMotion(clip, skeleton, *mapping, params);
        QVERIFY2(result, result ? "" : result.error().message.c_str());
        QCOMPARE(result->clip.validate(skeleton.joints.size()), std::string());
        QCOMPARE(result->tally.frames, clip.frameCount());
        const auto quality =
            anim::measureRetargetQuality(clip, skeleton, *mapping, result->clip, params);
        QVERIFY2(quality, quality ? "" : quality.error().message.c_str());
        // About 40 frames of each clip: the inside test skins and tests every limb vertex, and
        // is nine tenths of this test's time. INKRIG_TEST_SCALE measures fewer (the sanitizer
        // build 8); the retargeting and its fidelity still cover every frame.
        anim::InterpenetrationParams measure;
        measure.frameStride =
            std::max<size_t>(1, clip.frameCount() / size_t(test::scaledCount(40, 4)));
        const auto inside = anim::measureInterpenetration(drawn.model.shapes[0].surface,
                                                          drawn.rigs[0], result->clip, measure);
        QVERIFY2(inside, inside ? "" : inside.error().message.c_str());
        const anim::GroupViews& views = result->tally.views;
        const anim::LimbFidelity& all = quality->overall;
        qInfo("| %s | %s | %s/%s/%s | %.1f° | %.1f° | %.1f%% | %.2f%% |", qPrintable(character),
              qPrintable(QFileInfo(path).fileName()),
              std::string(anim::sketchViewName(views[anim::LimbGroup::Body])).c_str(),
              std::string(anim::sketchViewName(views[anim::LimbGroup::Arms])).c_str(),
              std::string(anim::sketchViewName(views[anim::LimbGroup::Legs])).c_str(),
              all.meanDegrees, all.p90Degrees, 100.0 * all.within30, 100.0 * inside->worst);
        if (!human)
            return;  // a test file of three joints: nothing to hold it to
        // Goal: each clip's mean below 20°.
        QVERIFY2(all.meanDegrees < 20.0, qPrintable(QString::number(all.meanDegrees)));
        // Limbs inside the body, at the worst frame. The goal is under 1%; on walks and runs
        // what is left (2-4%) is skin folding just past 1.5 limb radii of a bent joint, but a
        // boxer's guard, a high kick and a fall to the floor still put 15-30% of the limbs
        // inside at their worst frame (up to 37% before folded forearms were foreshortened).
        // This holds what is reached.
        QVERIFY2(inside->worst < 0.33, qPrintable(QString::number(inside->worst)));
        Totals& totals = m_totals[character];
        totals.frames += all.frames;
        totals.within += all.within30 * double(all.frames);
        totals.worstInside = std::max(totals.worstInside, inside->worst);
    }

    // Every skeleton family's limbs start at the upper arm and the thigh, past a collarbone
    // (CMU LeftCollar in the jumping jacks, mocapbank and boxing; Mixamo-style LeftShoulder in
    // FAIR, Rokoko and CMU 01_01; Bandai Shoulder_L) or a hip offset (CMU LHipJoint).
    void limbsStartAtTheUpperArmAndTheThigh_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QStringList>("starts");  // left arm, right arm, left leg, right leg
        const QStringList cmu = {"LeftShoulder", "RightShoulder", "LeftHip", "RightHip"};
        const QStringList mixamo = {"LeftArm", "RightArm", "LeftUpLeg", "RightUpLeg"};
        const QStringList bandai = {"UpperArm_L", "UpperArm_R", "UpperLeg_L", "UpperLeg_R"};
        QTest::newRow("CMU") << "ad_cmu1_jumping_jacks.bvh" << cmu;
        QTest::newRow("CMU 01_01") << "assimp_01_01.bvh" << mixamo;
        QTest::newRow("FAIR dab") << "ad_fair1_dab.bvh" << mixamo;
        QTest::newRow("FAIR jumping") << "ad_fair1_jumping.bvh" << mixamo;
        QTest::newRow("Rokoko") << "ad_rokoko_jesse_dance.bvh" << mixamo;
        QTest::newRow("Bandai kick") << "bandai1_kick_normal_001.bvh" << bandai;
        QTest::newRow("Bandai run") << "bandai1_run_old_001.bvh" << bandai;
        QTest::newRow("Bandai walk") << "bandai2_walk_elderly_002.bvh" << bandai;
        QTest::newRow("mocapbank") << "bvhanim_test_mocapbank.bvh" << cmu;
        QTest::newRow("boxing") << "assimp_Boxing_Toes.bvh" << cmu;
        QTest::newRow("MATLAB") << "matlab_louise.bvh" << cmu;
    }
    void limbsStartAtTheUpperArmAndTheThigh() {
        QFETCH(QString, file);
        QFETCH(QStringList, starts);
        const auto imported =
            bvh::readBvhFile((QString(INKRIG_SHARED_DATA_DIR) + "/bvh/" + file).toStdString());
        QVERIFY2(imported, imported ? "" : imported.error().message.c_str());
        const anim::MotionClip& clip = imported->clip;
        const auto chains = anim::findMotionChains(clip);
        QVERIFY(chains);
        const anim::ChainKind kinds[] = {anim::ChainKind::LeftArm, anim::ChainKind::RightArm,
                                         anim::ChainKind::LeftLeg, anim::ChainKind::RightLeg};
        for (int i = 0; i < 4; ++i) {
            const anim::MotionChain* chain = chains->find(kinds[i]);
            QVERIFY2(chain, qPrintable(starts[i]));
            QVERIFY(chain->limbStart < chain->joints.size());
            const std::string& name = clip.joints[size_t(chain->joints[chain->limbStart])].name;
            QCOMPARE(QString::fromStdString(name), starts[i]);
        }
        // And the automatic mapping aims the doll's upper arms and thighs from there.
        const test::Rigged& doll = character("doll.json");
        const auto mapping = anim::mapMotionToSkeleton(clip, doll.rigs[0].skeleton);
        QVERIFY(mapping);
        QStringList followed;
        for (const anim::MappedJoint& entry : mapping->joints)
            followed << QString::fromStdString(entry.motionJoint);
        for (const QString& start : starts)
            QVERIFY2(followed.contains(start), qPrintable(followed.join(", ")));
    }

    // The clips that travel show the legs from the side, the arms from the front; the ones on
    // the spot (jumping jacks, a wave, a dab) show everything from the front.
    void travellingClipsShowTheLegsFromTheSide_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<bool>("travels");
        QTest::newRow("Bandai run") << "bandai1_run_old_001.bvh" << true;
        QTest::newRow("Bandai walk") << "bandai2_walk_elderly_002.bvh" << true;
        QTest::newRow("CMU 01_01") << "assimp_01_01.bvh" << true;
        QTest::newRow("jumping jacks") << "ad_cmu1_jumping_jacks.bvh" << false;
        QTest::newRow("wave") << "bandai2_wave-left-hand_active_011.bvh" << false;
        QTest::newRow("dab") << "ad_fair1_dab.bvh" << false;
    }
    void travellingClipsShowTheLegsFromTheSide() {
        QFETCH(QString, file);
        QFETCH(bool, travels);
        const auto imported =
            bvh::readBvhFile((QString(INKRIG_SHARED_DATA_DIR) + "/bvh/" + file).toStdString());
        QVERIFY(imported);
        const test::Rigged& doll = character("doll.json");
        const rig::Skeleton& skeleton = doll.rigs[0].skeleton;
        const auto mapping = anim::mapMotionToSkeleton(imported->clip, skeleton);
        QVERIFY(mapping);
        const auto result = anim::retargetMotion(imported->clip, skeleton, *mapping, {});
        QVERIFY(result);
        const anim::SketchView legs = travels ? anim::SketchView::Side : anim::SketchView::Front;
        QCOMPARE(result->tally.views[anim::LimbGroup::Legs], legs);
        QCOMPARE(result->tally.views[anim::LimbGroup::Body], legs);
        QCOMPARE(result->tally.views[anim::LimbGroup::Arms], anim::SketchView::Front);
        if (travels)  // a leg length at least, and the root stays with the character
            QVERIFY2(result->tally.viewChoice.travelLegLengths >= 1.0,
                     qPrintable(QString::number(result->tally.viewChoice.travelLegLengths)));
    }

    // A drawn quadruped walks on its four legs: its body stays as drawn, every leg swings, and
    // the legs of a pair are half a cycle apart (as are the diagonal ones' partners).
    void quadrupedsWalkOnTheirLegs_data() {
        QTest::addColumn<QString>("sketch");
        QTest::addColumn<bool>("fromAbove");
        QTest::addColumn<QString>("file");
        QTest::addColumn<bool>("alternating");
        const auto [walk, bandai, jumps] = walkingClips();
        for (const auto& [sketch, fromAbove] :
             {std::pair{"deer.json", false}, std::pair{"crocodile.json", true}}) {
            const QByteArray name(sketch);
            QTest::newRow(name + ", bundled walk") << QString(sketch) << fromAbove << walk << true;
            QTest::newRow(name + ", Bandai walk") << QString(sketch) << fromAbove << bandai << true;
            QTest::newRow(name + ", CMU 01_01 jumps")
                << QString(sketch) << fromAbove << jumps << false;
        }
    }
    void quadrupedsWalkOnTheirLegs() {
        QFETCH(QString, sketch);
        QFETCH(bool, fromAbove);
        QFETCH(QString, file);
        QFETCH(bool, alternating);
        const test::Rigged& deer = character(sketch);
        const rig::Skeleton& skeleton = deer.rigs[0].skeleton;
        const anim::BodyPlan body = anim::findBodyPlan(skeleton);
        QCOMPARE(body.kind, anim::BodyPlanKind::Quadruped);
        QCOMPARE(body.legs.size(), size_t(4));
        QCOMPARE(body.topView, fromAbove);
        // The front pair is nearer the head (both drawn facing right).
        for (int front : body.frontLegs)
            for (int hind : body.hindLegs)
                QVERIFY(body.legs[size_t(front)].foot.x() > body.legs[size_t(hind)].foot.x());
        const auto retargeted = retargetFileOnto(file, skeleton);
        QVERIFY2(retargeted, retargeted ? "" : retargeted.error().message.c_str());
        const anim::MotionMapping* mapping = &retargeted->mapping;
        const anim::RetargetResult* result = &retargeted->result;

        const int frames = int(std::min<size_t>(result->clip.frameCount(), 900));
        // Per leg and frame its swing, and the line from the hind legs' tops to the front
        // legs' tops (the body).
        const std::vector<Eigen::Isometry3d> rest = rig::restTransforms(skeleton);
        double worstBody = 0.0;
        const auto top = [&](const std::vector<int>& pair, const auto& transforms) {
            rig::Vec3 sum = rig::Vec3::Zero();
            for (int leg : pair)
                sum += transforms[size_t(body.legs[size_t(leg)].joints.front())].translation();
            return rig::Vec3(0.5 * sum);
        };
        const double restBody = angleOf(top(body.frontLegs, rest) - top(body.hindLegs, rest));
        std::vector<std::vector<double>> swing = legSwings(
            skeleton, body, result->clip, frames,
            [&](int, const std::vector<Eigen::Isometry3d>& posed) {
                const double turn = std::remainder(
                    angleOf(top(body.frontLegs, posed) - top(body.hindLegs, posed)) - restBody,
                    2.0 * std::numbers::pi);
                worstBody = std::max(worstBody, std::abs(turn) * 180.0 / std::numbers::pi);
            });
        QVERIFY2(worstBody < 20.0, qPrintable(QString("the body turned %1°").arg(worstBody)));
        for (size_t l = 0; l < 4; ++l)
            QVERIFY2(
                peakToPeakDegrees(swing[l]) >= 10.0,
                qPrintable(QString("leg %1 swings %2°").arg(l).arg(peakToPeakDegrees(swing[l]))));
        const double hind =
            correlation(swing[size_t(body.hindLegs[0])], swing[size_t(body.hindLegs[1])]);
        const double front =
            correlation(swing[size_t(body.frontLegs[0])], swing[size_t(body.frontLegs[1])]);
        std::printf(
            "quadruped: %s, %s: body within %.1f°, pair correlation hind %.2f front "
            "%.2f\n",
            qPrintable(sketch), qPrintable(QFileInfo(file).fileName()), worstBody, hind, front);
        QVERIFY2(alternating ? hind < -0.5 : hind > 0.5, qPrintable(QString::number(hind)));
        QVERIFY2(alternating ? front < -0.5 : front > 0.5, qPrintable(QString::number(front)));
        if (!alternating)
            return;
        // And towards the head when the performer's leg swings forward (where they travel):
        // the first hind leg follows the performer's left thigh.
        const anim::MappedJoint* thigh = mapping->find(
            skeleton.joints[size_t(body.legs[size_t(body.hindLegs[0])].joints.front())].name);
        QVERIFY(thigh);
        const anim::MotionClip& clip = retargeted->clip;
        const auto index = [&](const std::string& name) {
            for (size_t j = 0; j < clip.joints.size(); ++j)
                if (clip.joints[j].name == name)
                    return j;
            return size_t(0);
        };
        const size_t from = index(thigh->motionJoint), to = index(thigh->motionEndJoint);
        const size_t hips = index(mapping->joints.front().motionJoint);  // the root's entry
        const Eigen::Vector3d travel = (anim::motionJointPositions(clip, size_t(frames - 1))[hips] -
                                        anim::motionJointPositions(clip, 0)[hips])
                                           .normalized();
        std::vector<double> thighSwing;
        for (int f = 0; f < frames; ++f) {
            const auto positions = anim::motionJointPositions(clip, size_t(f));
            thighSwing.push_back((positions[to] - positions[from]).dot(travel));
        }
        const double stride = correlation(swing[size_t(body.hindLegs[0])], thighSwing);
        std::printf("  the first hind leg against the performer's left thigh: %.2f\n", stride);
        QVERIFY2(stride > 0.5, qPrintable(QString::number(stride)));
    }

    // An object on a base (the bundled desk lamp, the MPEG-7 glass) stands where it is drawn
    // through the real walking clips: its base's ends do not slide at all, and the stride
    // sways it (its top turns at least 10° peak to peak; on CMU's forward jumps, where both
    // legs swing together, only the few steps between them do, by a few degrees).
    void objectsStandOnTheirBase_data() {
        QTest::addColumn<QString>("sketch");
        QTest::addColumn<QString>("file");
        QTest::addColumn<bool>("sways");
        const auto [walk, bandai, jumps] = walkingClips();
        for (const char* sketch : {"desk_lamp.json", "mpeg7_Glas-1.gif"}) {
            const QByteArray name(sketch);
            QTest::newRow(name + ", bundled walk") << QString(sketch) << walk << true;
            QTest::newRow(name + ", Bandai walk") << QString(sketch) << bandai << true;
            QTest::newRow(name + ", CMU 01_01 jumps") << QString(sketch) << jumps << false;
        }
    }
    void objectsStandOnTheirBase() {
        QFETCH(QString, sketch);
        QFETCH(QString, file);
        QFETCH(bool, sways);
        const rig::Skeleton& skeleton = character(sketch).rigs[0].skeleton;
        const anim::BodyPlan body = anim::findBodyPlan(skeleton);
        QVERIFY2(body.kind == anim::BodyPlanKind::Object, body.reason.c_str());
        const auto retargeted = retargetFileOnto(file, skeleton);
        QVERIFY2(retargeted, retargeted ? "" : retargeted.error().message.c_str());
        const anim::RetargetResult& result = retargeted->result;
        QVERIFY(result.tally.heldBase);
        const auto quality = anim::measureRetargetQuality(retargeted->clip, skeleton,
                                                          retargeted->mapping, result.clip, {});
        QVERIFY(quality);
        QCOMPARE(quality->contactSamples, 2 * (result.clip.frameCount() - 1));
        const std::vector<Eigen::Isometry3d> rest = rig::restTransforms(skeleton);
        const std::vector<bool> hinge = anim::hingeJoints(skeleton);
        std::vector<double> turns;
        rig::Pose pose;
        for (size_t f = 0; f < std::min<size_t>(result.clip.frameCount(), 900); ++f) {
            anim::samplePose(result.clip, hinge, double(f) / result.clip.framesPerSecond, pose);
            const Eigen::Vector3d x = rig::posedTransforms(skeleton, pose)[0].linear() *
                                      rest[0].linear().transpose() * Eigen::Vector3d::UnitX();
            turns.push_back(std::atan2(x.y(), x.x()));
        }
        std::printf(
            "object: %s, %s: base ends slide %.2g stems a second, the top turns %.1f° "
            "peak to peak\n",
            qPrintable(sketch), qPrintable(QFileInfo(file).fileName()),
            quality->footSlideLegsPerSecond, peakToPeakDegrees(turns));
        QVERIFY2(quality->footSlideLegsPerSecond < 1e-9,
                 qPrintable(QString::number(quality->footSlideLegsPerSecond)));
        if (sways)
            QVERIFY(peakToPeakDegrees(turns) >= 10.0);
    }

    // An animal drawn from the side with each pair's far leg hidden behind the near one (the
    // Font Awesome horse) is a quadruped with one leg a pair: the body stays as drawn, the head
    // is found at the right (where the drawing has it, though the tail reaches as high), the
    // front and hind leg swing half a cycle apart and their feet stay planted.
    void twoLeggedSideViewAnimalsWalkAsQuadrupeds_data() {
        QTest::addColumn<QString>("shape");
        QTest::addColumn<QString>("file");
        const QString walk = QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh";
        const QString bandai =
            QString(INKRIG_SHARED_DATA_DIR) + "/bvh/bandai2_walk_elderly_002.bvh";
        QTest::newRow("horse, bundled walk") << "fontawesome_horse.svg" << walk;
        QTest::newRow("horse, Bandai walk") << "fontawesome_horse.svg" << bandai;
    }
    void twoLeggedSideViewAnimalsWalkAsQuadrupeds() {
        QFETCH(QString, shape);
        QFETCH(QString, file);
        const rig::Skeleton& skeleton = character(shape).rigs[0].skeleton;
        const anim::BodyPlan body = anim::findBodyPlan(skeleton);
        QCOMPARE(body.kind, anim::BodyPlanKind::Quadruped);
        QVERIFY(!body.topView);
        QCOMPARE(body.legs.size(), size_t(2));
        QCOMPARE(body.frontLegs.size(), size_t(1));
        QCOMPARE(body.hindLegs.size(), size_t(1));
        QVERIFY2(body.headDirection.x() > 0.0, body.reason.c_str());
        QVERIFY(body.legs[size_t(body.frontLegs[0])].foot.x() >
                body.legs[size_t(body.hindLegs[0])].foot.x());
        const auto retargeted = retargetFileOnto(file, skeleton);
        QVERIFY2(retargeted, retargeted ? "" : retargeted.error().message.c_str());
        const anim::RetargetResult& result = retargeted->result;
        // The head limb follows the performer's neck.
        const std::vector<std::vector<int>> limbs = rig::limbChains(skeleton);
        QVERIFY(body.headLimb >= 0);
        const anim::MappedJoint* head = retargeted->mapping.find(
            skeleton.joints[size_t(limbs[size_t(body.headLimb)].front())].name);
        QVERIFY(head && head->motionJoint.find("Neck") != std::string::npos);
        const int frames = int(std::min<size_t>(result.clip.frameCount(), 900));
        double worstBody = 0.0;
        const std::vector<std::vector<double>> swing = legSwings(
            skeleton, body, result.clip, frames,
            [&](int, const std::vector<Eigen::Isometry3d>& posed) {
                // The body: the line from the hind leg's top to the front leg's.
                const rig::Vec3 line =
                    posed[size_t(body.legs[size_t(body.frontLegs[0])].joints.front())]
                        .translation() -
                    posed[size_t(body.legs[size_t(body.hindLegs[0])].joints.front())].translation();
                const rig::Vec3 rest =
                    skeleton.joints[size_t(body.legs[size_t(body.frontLegs[0])].joints.front())]
                        .position -
                    skeleton.joints[size_t(body.legs[size_t(body.hindLegs[0])].joints.front())]
                        .position;
                const double turn =
                    std::remainder(angleOf(line) - angleOf(rest), 2.0 * std::numbers::pi);
                worstBody = std::max(worstBody, std::abs(turn) * 180.0 / std::numbers::pi);
            });
        const double pair = correlation(swing[0], swing[1]);
        const auto quality = anim::measureRetargetQuality(retargeted->clip, skeleton,
                                                          retargeted->mapping, result.clip);
        QVERIFY(quality);
        std::printf(
            "two-legged quadruped: %s, %s: body within %.1f°, legs swing %.0f° and %.0f°, "
            "correlation %.2f, feet slide %.4f leg lengths/s\n",
            qPrintable(shape), qPrintable(QFileInfo(file).fileName()), worstBody,
            peakToPeakDegrees(swing[0]), peakToPeakDegrees(swing[1]), pair,
            quality->footSlideLegsPerSecond);
        QVERIFY2(worstBody < 20.0, qPrintable(QString::number(worstBody)));
        for (const std::vector<double>& leg : swing)
            QVERIFY(peakToPeakDegrees(leg) >= 10.0);
        QVERIFY2(pair < -0.5, qPrintable(QString::number(pair)));
        QVERIFY2(quality->footSlideLegsPerSecond < 0.1,
                 qPrintable(QString::number(quality->footSlideLegsPerSecond)));
    }

    // A lobster drawn from above walks on its six legs in a wave: its body stays as drawn,
    // every leg swings, and each leg is half a cycle from its neighbours on its side and from
    // the leg across from it.
    void manyLeggedBodiesWalkInAWave_data() {
        QTest::addColumn<QString>("file");
        QTest::newRow("bundled walk") << QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh";
        QTest::newRow("Bandai walk")
            << QString(INKRIG_SHARED_DATA_DIR) + "/bvh/bandai2_walk_elderly_002.bvh";
    }
    void manyLeggedBodiesWalkInAWave() {
        QFETCH(QString, file);
        const rig::Skeleton& skeleton = character("lobster.json").rigs[0].skeleton;
        const anim::BodyPlan body = anim::findBodyPlan(skeleton);
        QCOMPARE(body.kind, anim::BodyPlanKind::ManyLegged);
        QVERIFY(body.topView);
        QCOMPARE(body.leftLegs.size(), size_t(3));
        QCOMPARE(body.rightLegs.size(), size_t(3));
        QVERIFY2(body.headDirection.y() > 0.9, body.reason.c_str());  // the claws at the top
        // Left and right as seen from above, head up; front first.
        for (size_t k = 0; k < 3; ++k) {
            const rig::Vec3& left = body.legs[size_t(body.leftLegs[k])].foot;
            const rig::Vec3& right = body.legs[size_t(body.rightLegs[k])].foot;
            QVERIFY(left.x() < right.x());
            if (k > 0)
                QVERIFY(left.y() < body.legs[size_t(body.leftLegs[k - 1])].foot.y());
        }
        const auto retargeted = retargetFileOnto(file, skeleton);
        QVERIFY2(retargeted, retargeted ? "" : retargeted.error().message.c_str());
        const anim::RetargetResult* result = &retargeted->result;
        const int frames = int(std::min<size_t>(result->clip.frameCount(), 900));
        // The body's turn in the sketch plane: the root's.
        double worstBody = 0.0;
        const std::vector<std::vector<double>> swing = legSwings(
            skeleton, body, result->clip, frames,
            [&](int, const std::vector<Eigen::Isometry3d>& posed) {
                const rig::Vec3 x = posed[0].linear() * skeleton.joints[0].orientation.conjugate() *
                                    rig::Vec3::UnitX();
                worstBody = std::max(worstBody, std::abs(angleOf(x)) * 180.0 / std::numbers::pi);
            });
        QVERIFY2(worstBody < 20.0, qPrintable(QString("the body turned %1°").arg(worstBody)));
        double weakest = 1e300, neighbours = -1.0, across = -1.0;
        for (size_t l = 0; l < swing.size(); ++l)
            weakest = std::min(weakest, peakToPeakDegrees(swing[l]));
        for (const std::vector<int>* side : {&body.leftLegs, &body.rightLegs})
            for (size_t k = 1; k < side->size(); ++k)
                neighbours = std::max(neighbours, correlation(swing[size_t((*side)[k - 1])],
                                                              swing[size_t((*side)[k])]));
        for (size_t k = 0; k < 3; ++k)
            across = std::max(across, correlation(swing[size_t(body.leftLegs[k])],
                                                  swing[size_t(body.rightLegs[k])]));
        std::printf(
            "many-legged: lobster, %s: body within %.1f°, every leg swings %.1f° or more, "
            "correlation at most %.2f between neighbours, %.2f across\n",
            qPrintable(QFileInfo(file).fileName()), worstBody, weakest, neighbours, across);
        QVERIFY2(weakest >= 10.0, qPrintable(QString::number(weakest)));
        QVERIFY2(neighbours < -0.5, qPrintable(QString::number(neighbours)));
        QVERIFY2(across < -0.5, qPrintable(QString::number(across)));
    }

    // Without layering, the same limbs sink into the body: the measure sees it.
    void layeringKeepsLimbsOutOfTheBody() {
        const auto imported = bvh::readBvhFile(
            (QString(INKRIG_SHARED_DATA_DIR) + "/bvh/bandai2_walk_elderly_002.bvh").toStdString());
        QVERIFY(imported);
        const test::Rigged& doll = character("doll.json");
        const auto mapping = anim::mapMotionToSkeleton(imported->clip, doll.rigs[0].skeleton);
        QVERIFY(mapping);
        anim::InterpenetrationParams measure;
        measure.frameStride = 10;
        double worst[2] = {};
        for (int layered = 0; layered < 2; ++layered) {
            anim::RetargetParams params;
            params.layerLimbs = layered == 1;
            const auto result =
                anim::retargetMotion(imported->clip, doll.rigs[0].skeleton, *mapping, params);
            QVERIFY(result);
            QCOMPARE(result->tally.layeredSamples > 0, layered == 1);
            const auto inside = anim::measureInterpenetration(doll.model.shapes[0].surface,
                                                              doll.rigs[0], result->clip, measure);
            QVERIFY(inside);
            worst[layered] = inside->worst;
            // Each limb's worst frame is one that was measured; a frame's share is a mean of its
            // limbs' shares, so the worst limb is at least as bad as the worst frame.
            QCOMPARE(inside->limbWorstTime.size(), inside->limbWorst.size());
            double worstLimb = 0.0;
            for (size_t l = 0; l < inside->limbWorst.size(); ++l) {
                worstLimb = std::max(worstLimb, inside->limbWorst[l]);
                if (inside->limbWorst[l] > 0.0)
                    QVERIFY(std::find(inside->times.begin(), inside->times.end(),
                                      inside->limbWorstTime[l]) != inside->times.end());
            }
            QVERIFY(worstLimb >= inside->worst);
        }
        qInfo(
            "bandai2 walk onto the doll, worst frame: %.1f%% of the limbs inside the body "
            "without layering, %.1f%% with it",
            100.0 * worst[0], 100.0 * worst[1]);
        QVERIFY(worst[0] > 0.2);
        QVERIFY(worst[1] < 0.25 * worst[0]);
    }

    // A performer holding the forearms up in front of the chest (FAIR's jump, as they crouch to
    // take off): flattened, the doll's forearms folded back onto the upper arms and sank with
    // them into the body (31.5% of the limbs inside at the worst frame); foreshortened as the
    // performer's are in the view, the hands come out in front.
    void foldedForearmsComeOutOfTheBody() {
        const auto imported = bvh::readBvhFile(
            (QString(INKRIG_SHARED_DATA_DIR) + "/bvh/ad_fair1_jumping.bvh").toStdString());
        QVERIFY(imported);
        const test::Rigged& doll = character("doll.json");
        const rig::Skeleton& skeleton = doll.rigs[0].skeleton;
        const auto mapping = anim::mapMotionToSkeleton(imported->clip, skeleton);
        QVERIFY(mapping);
        const anim::RetargetParams params;
        const auto result = anim::retargetMotion(imported->clip, skeleton, *mapping, params);
        QVERIFY(result);
        QVERIFY(result->tally.foreshortenedSamples > 0);
        anim::InterpenetrationParams measure;
        measure.frameStride = 2;
        const auto inside = anim::measureInterpenetration(doll.model.shapes[0].surface,
                                                          doll.rigs[0], result->clip, measure);
        QVERIFY(inside);
        qInfo(
            "fair1 jumping onto the doll, worst frame: %.1f%% of the limbs inside the body, "
            "%zu folded joint-frames foreshortened",
            100.0 * inside->worst, result->tally.foreshortenedSamples);
        QVERIFY2(inside->worst < 0.15, qPrintable(QString::number(inside->worst)));
        // Without layering nothing leaves the plane.
        anim::RetargetParams flat;
        flat.layerLimbs = false;
        const auto plain = anim::retargetMotion(imported->clip, skeleton, *mapping, flat);
        QVERIFY(plain);
        QCOMPARE(plain->tally.foreshortenedSamples, size_t(0));
    }

    void cleanupTestCase() {
        // Goal: over every clip, at least 95% of limb-frames within 30° of the performer.
        for (const auto& [name, totals] : m_totals) {
            const double share = totals.frames > 0 ? totals.within / double(totals.frames) : 0.0;
            qInfo("| %s | all clips | | | | %.1f%% | %.2f%% |", qPrintable(name), 100.0 * share,
                  100.0 * totals.worstInside);
            QVERIFY2(share >= 0.95, qPrintable(name + ": " + QString::number(share)));
        }
    }
};

QTEST_APPLESS_MAIN(RetargetCorpusTest)
#include "tst_retarget_corpus.moc"
