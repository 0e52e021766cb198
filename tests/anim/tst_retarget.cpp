#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <QFile>
#include <QTest>

#include "inkrig/anim/find_body_plan.h"
#include "inkrig/anim/find_motion_chains.h"
#include "inkrig/anim/make_procedural_motion.h"
#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/anim/measure_retarget_quality.h"
#include "inkrig/anim/plant_feet.h"
#include "inkrig/anim/retarget_motion.h"
#include "inkrig/rig/pose.h"
#include "rig_fixtures.h"
#include "synthetic_shapes.h"

using namespace inkrig;
using namespace inkrig::anim;
using Eigen::Quaterniond;
using Eigen::Vector3d;

Q_DECLARE_METATYPE(inkrig::anim::ProceduralMotionParams)
Q_DECLARE_METATYPE(inkrig::anim::RetargetPlane)

namespace {

ProceduralMotionParams motionParams(MotionNaming naming, bool zUp = false,
                                    MotionRestPose rest = MotionRestPose::TPose) {
    ProceduralMotionParams params;
    params.naming = naming;
    params.zUp = zUp;
    params.restPose = rest;
    return params;
}

const rig::Skeleton& dollSkeleton() {
    static const test::Rigged doll = test::rigFile(test::samplePath("doll"));
    return doll.rigs[0].skeleton;
}

rig::Skeleton skeletonOf(const std::vector<geometry::Outline>& outlines) {
    auto model = geometry::buildModel(outlines, {});
    if (!model)
        qFatal("%s", model.error().message.c_str());
    auto rigs = rig::buildRig(*model, {});
    if (!rigs)
        qFatal("%s", rigs.error().message.c_str());
    return (*rigs)[0].skeleton;
}

// The chain kind a mapped joint follows, from the name of its first mocap joint.
ChainKind followedKind(const MotionClip& clip, const MotionChains& chains,
                       const MappedJoint& entry) {
    for (const MotionChain& chain : chains.chains)
        for (int j : chain.joints)
            if (clip.joints[size_t(j)].name == entry.motionJoint)
                return chain.kind;
    return ChainKind::Other;
}

// The rest pose of a clip at every frame.
MotionClip stillClip(MotionClip clip) {
    for (size_t f = 0; f < clip.frameCount(); ++f)
        for (size_t j = 0; j < clip.joints.size(); ++j) {
            clip.rotations[f * clip.joints.size() + j] = Quaterniond::Identity();
            clip.translations[f * clip.joints.size() + j] = clip.joints[j].offset;
        }
    return clip;
}

// The clip without its legs (every joint from an "UpLeg" down): an upper-body clip.
MotionClip withoutLegs(const MotionClip& clip) {
    std::vector<int> kept(clip.joints.size(), -1);
    MotionClip upper;
    upper.framesPerSecond = clip.framesPerSecond;
    for (size_t j = 0; j < clip.joints.size(); ++j) {
        const MotionJoint& joint = clip.joints[j];
        if (joint.name.find("UpLeg") != std::string::npos ||
            (joint.parent >= 0 && kept[size_t(joint.parent)] < 0))
            continue;
        kept[j] = int(upper.joints.size());
        upper.joints.push_back(joint);
        upper.joints.back().parent = joint.parent < 0 ? -1 : kept[size_t(joint.parent)];
    }
    for (size_t f = 0; f < clip.frameCount(); ++f)
        for (size_t j = 0; j < clip.joints.size(); ++j)
            if (kept[j] >= 0) {
                upper.rotations.push_back(clip.rotation(f, j));
                upper.translations.push_back(clip.translation(f, j));
            }
    return upper;
}

MotionClip scaled(MotionClip clip, double factor) {
    for (MotionJoint& joint : clip.joints)
        joint.offset *= factor;
    for (Vector3d& t : clip.translations)
        t *= factor;
    return clip;
}

double angleOf(const Quaterniond& q) {
    return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

}  // namespace

class TestRetarget : public QObject {
    Q_OBJECT

private slots:
    void proceduralMotionIsValid_data() {
        QTest::addColumn<ProceduralMotionParams>("params");
        QTest::newRow("walk") << ProceduralMotionParams{};
        ProceduralMotionParams jump;
        jump.kind = ProceduralMotionKind::Jump;
        QTest::newRow("jump") << jump;
        QTest::newRow("walk, z-up, mixamo, a-pose")
            << motionParams(MotionNaming::Mixamo, true, MotionRestPose::APose);
    }
    void proceduralMotionIsValid() {
        QFETCH(ProceduralMotionParams, params);
        const MotionClip clip = makeProceduralMotion(params);
        QCOMPARE(QString::fromStdString(clip.validate()), QString());
        QVERIFY(clip.frameCount() > 30);
        // Feet planted: in the walk, an ankle on the ground does not move.
        if (params.kind != ProceduralMotionKind::Walk || params.zUp)
            return;
        const auto chains = findMotionChains(clip);
        QVERIFY(chains);
        const int ankle = chains->find(ChainKind::LeftLeg)->contactJoint;
        QCOMPARE(clip.joints[size_t(ankle)].name, std::string("LeftFoot"));
        int planted = 0;
        for (size_t f = 0; f + 1 < clip.frameCount(); ++f) {
            const Vector3d a = motionJointPositions(clip, f)[size_t(ankle)];
            const Vector3d b = motionJointPositions(clip, f + 1)[size_t(ankle)];
            if (a.y() < 8.01 && b.y() < 8.01) {
                QVERIFY2((a - b).norm() < 1e-6, qPrintable(QString::number((a - b).norm())));
                ++planted;
            }
        }
        QVERIFY(planted > int(clip.frameCount()) / 3);
    }

    // A motion clip's numbers stay where every later sum stays finite: offsets and
    // translations within ±10^7, 1–1000 frames a second.
    void motionClipsKeepTheirBounds() {
        const MotionClip walk = makeProceduralMotion({});
        MotionClip clip = walk;
        clip.joints[1].offset.x() = 1e200;
        QVERIFY(QString::fromStdString(clip.validate()).contains("beyond 10^7"));
        clip = walk;
        clip.translations[0].y() = 1.1e7;
        QVERIFY(QString::fromStdString(clip.validate()).contains("beyond 10^7"));
        clip.translations[0].y() = 9.9e6;
        QCOMPARE(QString::fromStdString(clip.validate()), QString());
        // Not-a-number anywhere in a component: a max over the components must not skip it.
        const double nan = std::numeric_limits<double>::quiet_NaN();
        for (int axis = 0; axis < 3; ++axis) {
            clip = walk;
            clip.translations.back()[axis] = nan;
            QVERIFY(QString::fromStdString(clip.validate()).contains("beyond 10^7"));
            clip = walk;
            clip.joints.back().offset[axis] = nan;
            QVERIFY(QString::fromStdString(clip.validate()).contains("beyond 10^7"));
        }
        clip = walk;
        clip.rotations.back().w() = nan;
        QVERIFY(QString::fromStdString(clip.validate()).contains("unit quaternion"));
        clip = walk;
        for (const double fps : {0.0, 0.5, 1e-300, 1e308}) {
            clip.framesPerSecond = fps;
            QVERIFY(QString::fromStdString(clip.validate()).contains("frame rate"));
        }
    }

    void classifiesChains_data() {
        QTest::addColumn<ProceduralMotionParams>("params");
        QTest::addColumn<int>("upAxis");
        QTest::addColumn<int>("evidence");
        QTest::newRow("bvh names, y-up")
            << motionParams(MotionNaming::Bvh) << 1 << int(SideEvidence::Names);
        QTest::newRow("bvh names, z-up")
            << motionParams(MotionNaming::Bvh, true) << 2 << int(SideEvidence::Names);
        QTest::newRow("mixamo names, a-pose")
            << motionParams(MotionNaming::Mixamo, false, MotionRestPose::APose) << 1
            << int(SideEvidence::Names);
        QTest::newRow("no names, y-up")
            << motionParams(MotionNaming::Anonymous) << 1 << int(SideEvidence::Toes);
        QTest::newRow("no names, z-up")
            << motionParams(MotionNaming::Anonymous, true) << 2 << int(SideEvidence::Toes);
        ProceduralMotionParams extras = motionParams(MotionNaming::Anonymous, true);
        extras.fingers = true;
        extras.tail = true;
        QTest::newRow("no names, fingers and a tail") << extras << 2 << int(SideEvidence::Toes);
    }
    void classifiesChains() {
        QFETCH(ProceduralMotionParams, params);
        QFETCH(int, upAxis);
        QFETCH(int, evidence);
        const MotionClip clip = makeProceduralMotion(params);
        const MotionClip named = makeProceduralMotion([&] {
            ProceduralMotionParams p = params;
            p.naming = MotionNaming::Bvh;
            return p;
        }());
        const auto chains = findMotionChains(clip);
        QVERIFY2(chains, chains ? "" : chains.error().message.c_str());
        QCOMPARE(int(chains->sideEvidence), evidence);
        Vector3d up = Vector3d::Zero();
        up[upAxis] = 1.0;
        QCOMPARE(chains->up, up);
        // Each chain starts where the named skeleton says it does.
        const std::pair<ChainKind, const char*> expected[] = {
            {ChainKind::Spine, "Hips"},           {ChainKind::Head, "Neck"},
            {ChainKind::LeftArm, "LeftShoulder"}, {ChainKind::RightArm, "RightShoulder"},
            {ChainKind::LeftLeg, "LeftUpLeg"},    {ChainKind::RightLeg, "RightUpLeg"}};
        for (const auto& [kind, first] : expected) {
            const MotionChain* chain = chains->find(kind);
            QVERIFY2(chain, chainKindName(kind).data());
            QCOMPARE(named.joints[size_t(chain->joints.front())].name, std::string(first));
        }
        QCOMPARE(chains->find(ChainKind::Spine)->joints.size(), size_t(3));
        QCOMPARE(chains->find(ChainKind::LeftLeg)->joints.size(), size_t(5));
        int fingers = 0, tails = 0;
        for (const MotionChain& chain : chains->chains) {
            fingers += chain.kind == ChainKind::Finger;
            tails += chain.kind == ChainKind::Tail;
        }
        QCOMPARE(fingers, params.fingers ? 4 : 0);
        QCOMPARE(tails, params.tail ? 1 : 0);
        // The performer's left goes to the sketch's +x, forward to +z.
        const auto rest = motionRestPositions(clip);
        const Vector3d leftFoot =
            chains->toSketch *
            (rest[size_t(chains->find(ChainKind::LeftLeg)->joints.back())] - rest[0]);
        QVERIFY(leftFoot.x() > 5.0 && leftFoot.z() > 5.0);
        QVERIFY(std::abs(chains->legLength - 90.0) < 1e-9);
    }

    void sidesFromNames_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("side");
        for (const char* left : {"LeftArm", "mixamorig:LeftUpLeg", "L_Hand", "hand_l", "thigh.L",
                                 "LThigh", "lfemur", "Bip01 L Thigh", "LeftFoot_End"})
            QTest::newRow(left) << QString(left) << 1;
        for (const char* right : {"RightArm", "R_Hand", "hand_r", "RThigh", "rhumerus"})
            QTest::newRow(right) << QString(right) << -1;
        for (const char* none : {"Hips", "lowerback", "LowerBack", "j12", "Head_End", "Chest"})
            QTest::newRow(none) << QString(none) << 0;
    }
    void sidesFromNames() {
        QFETCH(QString, name);
        QFETCH(int, side);
        QCOMPARE(sideFromName(name.toStdString()), side);
    }

    void mapsTheDoll_data() {
        QTest::addColumn<ProceduralMotionParams>("params");
        QTest::newRow("bvh") << motionParams(MotionNaming::Bvh);
        QTest::newRow("mixamo, a-pose")
            << motionParams(MotionNaming::Mixamo, false, MotionRestPose::APose);
        QTest::newRow("no names, z-up") << motionParams(MotionNaming::Anonymous, true);
    }
    void mapsTheDoll() {
        QFETCH(ProceduralMotionParams, params);
        const MotionClip clip = makeProceduralMotion(params);
        const rig::Skeleton& doll = dollSkeleton();
        const auto mapping = mapMotionToSkeleton(clip, doll);
        QVERIFY(mapping);
        const auto chains = findMotionChains(clip);
        const auto limbs = findCharacterLimbs(doll);
        QCOMPARE(limbs.size(), size_t(5));
        QVERIFY(mapping->find("root"));
        QCOMPARE(mapping->find("root")->motionJoint, clip.joints[0].name);
        if (params.naming == MotionNaming::Bvh)
            for (const MappedJoint& entry : mapping->joints)
                qInfo("%s (%s) follows %s → %s", entry.joint.c_str(),
                      doll.joints[0].name == entry.joint ? "root"
                      : doll.joints[size_t(std::find_if(doll.joints.begin(), doll.joints.end(),
                                                        [&](const rig::Joint& j) {
                                                            return j.name == entry.joint;
                                                        }) -
                                           doll.joints.begin())]
                                  .type == rig::JointType::Hinge
                          ? "hinge"
                          : "ball",
                      entry.motionJoint.c_str(), entry.motionEndJoint.c_str());
        const Vector3d root = doll.joints[0].position;
        for (const CharacterLimb& limb : limbs) {
            const Vector3d first = doll.joints[size_t(limb.joints.front())].position;
            const Vector3d tip = limb.tip;
            // The drawing's own layout: head up, legs down, arms out; the character's left
            // (the performer's left) on the viewer's right, +x.
            ChainKind expected;
            if (tip.y() > root.y() && std::abs(tip.x() - root.x()) < 40)
                expected = ChainKind::Head;
            else if (tip.y() < root.y() - 100)
                expected = first.x() > root.x() ? ChainKind::LeftLeg : ChainKind::RightLeg;
            else
                expected = tip.x() > root.x() ? ChainKind::LeftArm : ChainKind::RightArm;
            for (int j : limb.joints) {
                const MappedJoint* entry = mapping->find(doll.joints[size_t(j)].name);
                QVERIFY(entry);
                QCOMPARE(chainKindName(followedKind(clip, *chains, *entry)),
                         chainKindName(expected));
                QVERIFY(!entry->mirrored);
            }
        }
    }

    void mapsOtherShapes_data() {
        QTest::addColumn<QString>("shape");
        QTest::addColumn<int>("limbs");
        QTest::newRow("sea star") << "sea_star.json" << 5;
        QTest::newRow("egg") << "egg.json" << 0;
        QTest::newRow("snake") << "snake" << -1;
        QTest::newRow("octopus") << "mpeg7_octopus-1.gif" << 8;
    }
    void mapsOtherShapes() {
        QFETCH(QString, shape);
        QFETCH(int, limbs);
        rig::Skeleton skeleton;
        if (shape == "snake") {
            skeleton = skeletonOf({test::capsule(600, 40)});
        } else {
            const QString path = test::fixturePath(shape);
            if (!QFile::exists(path))
                QSKIP("the shared shapes are not here");
            skeleton = test::rigFile(path).rigs[0].skeleton;
        }
        const MotionClip clip = makeProceduralMotion();
        const auto chains = findMotionChains(clip);
        const auto mapping = mapMotionToSkeleton(clip, skeleton);
        QVERIFY(mapping);
        const auto found = findCharacterLimbs(skeleton);
        if (limbs == 0) {
            QCOMPARE(found.size(), size_t(0));
            QVERIFY(mapping->joints.empty());
            const auto result = retargetMotion(clip, skeleton, *mapping);
            QVERIFY(result);
            QCOMPARE(result->tally.mappedJoints, size_t(0));
            QCOMPARE(QString::fromStdString(result->clip.validate(skeleton.joints.size())),
                     QString());
            return;
        }
        if (limbs > 0) {
            QVERIFY2(found.size() >= size_t(limbs), qPrintable(QString::number(found.size())));
        }
        // Every joint of every limb follows something, and every chain kind is one of the
        // human ones; the snake's follow the spine.
        std::vector<int> kinds(size_t(ChainKind::Other) + 1, 0);
        for (const CharacterLimb& limb : found) {
            const MappedJoint* entry = mapping->find(skeleton.joints[size_t(limb.joints[0])].name);
            QVERIFY(entry);
            const ChainKind kind = followedKind(clip, *chains, *entry);
            ++kinds[size_t(kind)];
            if (limbs < 0)
                QVERIFY(kind == ChainKind::Spine || kind == ChainKind::Head);
        }
        if (shape == "sea_star.json")
            for (ChainKind kind : {ChainKind::Head, ChainKind::LeftArm, ChainKind::RightArm,
                                   ChainKind::LeftLeg, ChainKind::RightLeg})
                QCOMPARE(kinds[size_t(kind)], 1);
        if (limbs == 8) {
            // The octopus stands on its eight arms (many-legged): they follow the performer's
            // two legs in turn along the body, so that they swing in both phases, each from
            // the direction it was drawn in.
            QCOMPARE(findBodyPlan(skeleton).kind, BodyPlanKind::ManyLegged);
            QVERIFY(kinds[size_t(ChainKind::LeftLeg)] >= 3);
            QVERIFY(kinds[size_t(ChainKind::RightLeg)] >= 3);
            for (const CharacterLimb& limb : found)
                QVERIFY(mapping->find(skeleton.joints[size_t(limb.joints[0])].name)->relative);
        }
        const auto result = retargetMotion(clip, skeleton, *mapping);
        QVERIFY(result);
        QCOMPARE(QString::fromStdString(result->clip.validate(skeleton.joints.size())), QString());
        QCOMPARE(result->tally.skippedEntries, size_t(0));
    }

    // A chain without legs (a snake) takes the performer's stride as a wave that runs down
    // it: every joint bends, one wavelength a stride, each joint later than the one before by
    // its share of the chain; an upper-body clip (no stride) bends nothing.
    void chainsTakeTheStrideAsATravellingWave() {
        const rig::Skeleton skeleton = skeletonOf({test::capsule(600, 40)});
        const std::vector<CharacterLimb> limbs = findCharacterLimbs(skeleton);
        QCOMPARE(limbs.size(), size_t(1));
        const CharacterLimb& limb = limbs[0];
        QVERIFY2(limb.joints.size() >= 2, qPrintable(QString::number(limb.joints.size())));
        ProceduralMotionParams params;
        params.cycleSeconds = 1.2;
        params.cycles = 5;
        const MotionClip clip = makeProceduralMotion(params);
        const auto mapping = mapMotionToSkeleton(clip, skeleton);
        QVERIFY(mapping);
        const auto result = retargetMotion(clip, skeleton, *mapping);
        QVERIFY(result);
        QCOMPARE(result->tally.wavedJoints, limb.joints.size());
        QVERIFY2(std::abs(result->tally.wavePeriodSeconds - 1.2) < 0.1,
                 qPrintable(QString::number(result->tally.wavePeriodSeconds)));
        // Each joint's turn about the sketch normal, frame by frame, without its mean.
        const std::vector<bool> hinge = hingeJoints(skeleton);
        const size_t frames = result->clip.frameCount();
        const auto bends = [&](int joint) {
            std::vector<double> angles;
            double mean = 0.0;
            for (size_t f = 0; f < frames; ++f) {
                const Eigen::Quaterniond q = result->clip.rotations[size_t(joint)].sample(
                    double(f) / clip.framesPerSecond, hinge[size_t(joint)]);
                angles.push_back(2.0 * std::atan2(q.z(), q.w()));
                mean += angles.back() / double(frames);
            }
            for (double& a : angles)
                a -= mean;
            return angles;
        };
        const std::vector<double> head = bends(limb.joints.front());
        const std::vector<double> tail = bends(limb.joints.back());
        double swing = 0.0;
        for (double a : tail)
            swing = std::max(swing, std::abs(a));
        QVERIFY2(swing > 5.0 * M_PI / 180.0, qPrintable(QString::number(swing * 180.0 / M_PI)));
        // The lag at which the tail best repeats the head: the tail's later place.
        const double period = 1.2 * clip.framesPerSecond;
        const double expected = (limb.starts.back() - limb.starts.front()) * period;
        int bestLag = 0;
        double best = -1e300;
        for (int lag = 0; lag < int(period); ++lag) {
            double sum = 0.0;
            for (size_t f = size_t(lag); f < frames; ++f)
                sum += head[f - size_t(lag)] * tail[f];
            if (sum > best) {
                best = sum;
                bestLag = lag;
            }
        }
        std::printf(
            "chain wave: %zu joints, period %.2f s, tail swings %.1f°, lags the head by "
            "%d frames (its place: %.1f)\n",
            limb.joints.size(), result->tally.wavePeriodSeconds, swing * 180.0 / M_PI, bestLag,
            expected);
        QVERIFY2(std::abs(bestLag - expected) <= 3.0,
                 qPrintable(QString("lag %1, expected %2").arg(bestLag).arg(expected)));

        const auto upper = retargetMotion(withoutLegs(clip), skeleton,
                                          *mapMotionToSkeleton(withoutLegs(clip), skeleton));
        QVERIFY(upper);
        QCOMPARE(upper->tally.wavedJoints, size_t(0));
    }

    void retargetsTheWalk_data() {
        QTest::addColumn<ProceduralMotionParams>("params");
        QTest::addColumn<RetargetPlane>("plane");
        QTest::addColumn<double>("maxMeanError");
        // In the sketch plane every rotation is about z, so only limits and the parents'
        // clamps cost direction; 15° leaves room for the arms' swing limit.
        QTest::newRow("walk, sketch")
            << motionParams(MotionNaming::Bvh) << RetargetPlane::Sketch << 15.0;
        QTest::newRow("walk, a-pose, sketch")
            << motionParams(MotionNaming::Mixamo, false, MotionRestPose::APose)
            << RetargetPlane::Sketch << 15.0;
        // In 3D hinges cannot follow a segment out of their plane: the error is larger.
        QTest::newRow("walk, full 3d")
            << motionParams(MotionNaming::Bvh) << RetargetPlane::Full3D << 25.0;
        ProceduralMotionParams jump;
        jump.kind = ProceduralMotionKind::Jump;
        QTest::newRow("jump, sketch") << jump << RetargetPlane::Sketch << 15.0;
    }
    void retargetsTheWalk() {
        QFETCH(ProceduralMotionParams, params);
        QFETCH(RetargetPlane, plane);
        QFETCH(double, maxMeanError);
        const MotionClip clip = makeProceduralMotion(params);
        const rig::Skeleton& doll = dollSkeleton();
        const auto mapping = mapMotionToSkeleton(clip, doll);
        QVERIFY(mapping);
        RetargetParams rp;
        rp.plane = plane;
        rp.respectGuessedLimits = true;  // so that every key is within the joint's limits
        rp.layerLimbs = false;           // and in the sketch plane
        const auto result = retargetMotion(clip, doll, *mapping, rp);
        QVERIFY2(result, result ? "" : result.error().message.c_str());
        const Clip& out = result->clip;
        QCOMPARE(QString::fromStdString(out.validate(doll.joints.size())), QString());
        QCOMPARE(result->tally.frames, clip.frameCount());
        QCOMPARE(result->tally.mappedJoints + result->tally.unmappedJoints, doll.joints.size());
        QCOMPARE(result->tally.skippedEntries, size_t(0));
        QCOMPARE(out.rootTranslation.size(), clip.frameCount());
        for (size_t j = 0; j < doll.joints.size(); ++j) {
            const rig::Joint& joint = doll.joints[j];
            QCOMPARE(out.rotations[j].size(), clip.frameCount());
            for (const RotationKey& key : out.rotations[j].keys()) {
                QVERIFY(key.value.coeffs().allFinite());
                QCOMPARE(key.interpolation, Interpolation::Linear);
                if (plane == RetargetPlane::Sketch || joint.type == rig::JointType::Hinge) {
                    // On the z axis (hinges always; everything in the sketch plane).
                    QVERIFY(std::abs(key.value.x()) < 1e-9 && std::abs(key.value.y()) < 1e-9);
                }
                if (joint.parent < 0)
                    continue;
                rig::Pose one = rig::Pose::rest(doll);
                one.rotations[j] = key.value;
                const rig::Pose clamped = rig::clampToLimits(doll, one);
                QVERIFY2(angleOf(clamped.rotations[j].conjugate() * key.value) < 1e-7,
                         joint.name.c_str());
            }
        }
        for (const TranslationKey& key : out.rootTranslation.keys()) {
            QVERIFY(key.value.allFinite());
            if (plane == RetargetPlane::Sketch)
                QCOMPARE(key.value.z(), 0.0);
        }
        const auto quality = measureRetargetQuality(clip, doll, *mapping, out, rp);
        QVERIFY(quality);
        qInfo(
            "direction error %.2f° mean, %.2f° max; raw %.2f°; foot slide %.2f units/s "
            "(%.3f legs/s, %zu samples); clamped %zu, held %zu of %zu",
            quality->meanTargetErrorDegrees, quality->maxTargetErrorDegrees,
            quality->meanBoneToSegmentDegrees, quality->footSlideSpeed,
            quality->footSlideLegsPerSecond, quality->contactSamples, result->tally.clampedSamples,
            result->tally.heldSamples, result->tally.frames * result->tally.mappedJoints);
        QVERIFY2(quality->meanTargetErrorDegrees < maxMeanError,
                 qPrintable(QString::number(quality->meanTargetErrorDegrees)));
        QVERIFY(quality->contactSamples > 0);
    }

    // The doll's body is the performer's whole trunk: it turns as the hips-to-chest line does,
    // not as the pelvis alone (which rolls under a side kick while the chest stays up), in the
    // sketch plane and in 3D; and it still leans with the trunk.
    void rootTurnsAsTheTrunk_data() {
        QTest::addColumn<RetargetPlane>("plane");
        QTest::addColumn<double>("spineCounterTurn");  // the chest's turn against the hips'
        QTest::newRow("pelvis rolls, chest stays, sketch") << RetargetPlane::Sketch << -1.0;
        QTest::newRow("pelvis rolls, chest stays, 3d") << RetargetPlane::Full3D << -1.0;
        QTest::newRow("whole trunk leans, sketch") << RetargetPlane::Sketch << 0.0;
    }
    void rootTurnsAsTheTrunk() {
        QFETCH(RetargetPlane, plane);
        QFETCH(double, spineCounterTurn);
        MotionClip clip = stillClip(makeProceduralMotion());
        size_t hips = 0, spine = 0;
        for (size_t j = 0; j < clip.joints.size(); ++j) {
            hips = clip.joints[j].name == "Hips" ? j : hips;
            spine = clip.joints[j].name == "Spine" ? j : spine;
        }
        QVERIFY(spine > 0);
        // The pelvis rolls 40° about the performer's forward (+z), in every frame (less than
        // the 45° at which a clip counts as lying at rest, rebaseOnStandingFrame()).
        const double roll = 40.0 * std::numbers::pi / 180.0;
        const Quaterniond pelvis(Eigen::AngleAxisd(roll, Vector3d::UnitZ()));
        const Quaterniond counter(Eigen::AngleAxisd(spineCounterTurn * roll, Vector3d::UnitZ()));
        for (size_t f = 0; f < clip.frameCount(); ++f) {
            clip.rotations[f * clip.joints.size() + hips] = pelvis;
            clip.rotations[f * clip.joints.size() + spine] = counter;
        }
        // Hips to chest: the spine's offset turned with the pelvis, the chest's with both.
        const Vector3d rest = Vector3d(0, 10, 0) + Vector3d(0, 15, 0);
        const Vector3d now = pelvis * Vector3d(0, 10, 0) + pelvis * counter * Vector3d(0, 15, 0);
        const double expected = std::acos(rest.normalized().dot(now.normalized()));
        const rig::Skeleton& doll = dollSkeleton();
        const auto mapping = mapMotionToSkeleton(clip, doll);
        QVERIFY(mapping);
        RetargetParams rp;
        rp.plane = plane;
        rp.layerLimbs = false;
        const auto result = retargetMotion(clip, doll, *mapping, rp);
        QVERIFY(result);
        size_t root = 0;
        while (doll.joints[root].parent >= 0)
            ++root;
        for (const RotationKey& key : result->clip.rotations[root].keys()) {
            const double turn = angleOf(key.value);
            QVERIFY2(std::abs(turn - expected) < 1e-3,
                     qPrintable(QString("the body turned %1°, its trunk %2°")
                                    .arg(turn * 180.0 / std::numbers::pi)
                                    .arg(expected * 180.0 / std::numbers::pi)));
        }
        // It turns about its hips (the middle of where its legs join it), which stay where the
        // performer's (still) hips put them across the ground; turning about the root, in the
        // middle of the body, would swing them aside.
        rig::Vec3 legsTop = rig::Vec3::Zero();
        for (const DrawnLeg& leg : findBodyPlan(doll).legs)
            legsTop += 0.5 * doll.joints[size_t(leg.joints.front())].position;
        const std::vector<bool> hinge = hingeJoints(doll);
        rig::Pose pose;
        for (double time : {0.0, 0.5 * result->clip.length, result->clip.length}) {
            samplePose(result->clip, hinge, time, pose);
            const Eigen::Isometry3d body = rig::posedTransforms(doll, pose)[root];
            const rig::Vec3 posed = body * (rig::restTransforms(doll)[root].inverse() * legsTop);
            QVERIFY2(std::abs(posed.x() - legsTop.x()) < 1e-6 * doll.joints[root].position.norm(),
                     qPrintable(QString("the hips moved %1 across").arg(posed.x() - legsTop.x())));
        }
    }

    // By default retargeting follows the performer's range: the guessed limits do not hold, a
    // limit the user set does, and respectGuessedLimits brings the guessed ones back.
    void limitsFollowThePerformerUnlessTheUserSetThem() {
        const MotionClip clip = makeProceduralMotion();
        rig::Skeleton doll = dollSkeleton();
        const auto mapping = mapMotionToSkeleton(clip, doll);
        QVERIFY(mapping);
        // Tight limits everywhere, as if guessed: the performer's range goes past them.
        for (rig::Joint& joint : doll.joints)
            joint.limits = joint.type == rig::JointType::Hinge ? rig::JointLimits{-0.1, 0.1, 0, 0}
                                                               : rig::JointLimits{0, 0, 0.1, 0.1};
        RetargetParams rp;
        rp.layerLimbs = false;
        const auto free = retargetMotion(clip, doll, *mapping, rp);
        QVERIFY(free);
        QCOMPARE(free->tally.clampedSamples, size_t(0));
        rp.respectGuessedLimits = true;
        const auto guessed = retargetMotion(clip, doll, *mapping, rp);
        QVERIFY(guessed);
        QVERIFY(guessed->tally.clampedSamples > clip.frameCount());
        // The user's limits on one joint hold either way.
        rp.respectGuessedLimits = false;
        const int leg =
            int(std::find_if(doll.joints.begin(), doll.joints.end(),
                             [](const rig::Joint& j) { return j.name == "limb_1_joint_1"; }) -
                doll.joints.begin());
        doll.joints[size_t(leg)].limitsSetByUser = true;
        const auto user = retargetMotion(clip, doll, *mapping, rp);
        QVERIFY(user);
        QVERIFY(user->tally.clampedSamples > 0);
        for (const RotationKey& key : user->clip.rotations[size_t(leg)].keys()) {
            rig::Pose one = rig::Pose::rest(doll);
            one.rotations[size_t(leg)] = key.value;
            const rig::Pose clamped = rig::clampToLimits(doll, one);
            QVERIFY(angleOf(clamped.rotations[size_t(leg)].conjugate() * key.value) < 1e-7);
        }
    }

    // A still clip in its rest pose: relative entries keep the drawing as it is drawn, absolute
    // ones (the automatic mapping's arms, legs and head) take the performer's T-pose.
    void restFramesGiveIdentity() {
        const MotionClip clip = stillClip(makeProceduralMotion());
        const rig::Skeleton& doll = dollSkeleton();
        auto mapping = mapMotionToSkeleton(clip, doll);
        QVERIFY(mapping);
        for (RetargetPlane plane : {RetargetPlane::Sketch, RetargetPlane::Full3D}) {
            RetargetParams rp;
            rp.plane = plane;
            rp.layerLimbs = false;  // a T-pose's limbs cross nothing; the doll's rest legs touch
            const auto absolute = retargetMotion(clip, doll, *mapping, rp);
            QVERIFY(absolute);
            const auto quality = measureRetargetQuality(clip, doll, *mapping, absolute->clip, rp);
            QVERIFY(quality);
            QVERIFY2(quality->meanBoneToSegmentDegrees < 1.0,
                     qPrintable(QString::number(quality->meanBoneToSegmentDegrees)));
        }
        for (MappedJoint& entry : mapping->joints)
            entry.relative = true;
        for (RetargetPlane plane : {RetargetPlane::Sketch, RetargetPlane::Full3D}) {
            RetargetParams rp;
            rp.plane = plane;
            const auto result = retargetMotion(clip, doll, *mapping, rp);
            QVERIFY(result);
            QVERIFY(result->tally.mappedJoints == doll.joints.size());
            for (const RotationTrack& track : result->clip.rotations)
                for (const RotationKey& key : track.keys())
                    QVERIFY2(angleOf(key.value) < 1e-9,
                             qPrintable(QString::number(angleOf(key.value))));
            for (const TranslationKey& key : result->clip.rootTranslation.keys())
                QVERIFY(key.value.norm() < 1e-9);
        }
    }

    void sameKeysWhateverTheFileAxesAndUnits_data() {
        QTest::addColumn<ProceduralMotionParams>("params");
        QTest::addColumn<double>("unit");
        QTest::addColumn<RetargetPlane>("plane");
        QTest::newRow("z-up, sketch")
            << motionParams(MotionNaming::Bvh, true) << 1.0 << RetargetPlane::Sketch;
        QTest::newRow("z-up, full 3d")
            << motionParams(MotionNaming::Bvh, true) << 1.0 << RetargetPlane::Full3D;
        QTest::newRow("z-up, no names")
            << motionParams(MotionNaming::Anonymous, true) << 1.0 << RetargetPlane::Full3D;
        QTest::newRow("metres") << motionParams(MotionNaming::Bvh) << 0.01 << RetargetPlane::Full3D;
        QTest::newRow("inches") << motionParams(MotionNaming::Bvh) << 1 / 2.54
                                << RetargetPlane::Sketch;
    }
    void sameKeysWhateverTheFileAxesAndUnits() {
        QFETCH(ProceduralMotionParams, params);
        QFETCH(double, unit);
        QFETCH(RetargetPlane, plane);
        const rig::Skeleton& doll = dollSkeleton();
        RetargetParams rp;
        rp.plane = plane;
        auto run = [&](const MotionClip& clip) {
            const auto mapping = mapMotionToSkeleton(clip, doll);
            if (!mapping)
                qFatal("mapping failed");
            auto result = retargetMotion(clip, doll, *mapping, rp);
            if (!result)
                qFatal("%s", result.error().message.c_str());
            return std::move(result->clip);
        };
        const Clip reference = run(makeProceduralMotion(motionParams(MotionNaming::Bvh)));
        const Clip other = run(scaled(makeProceduralMotion(params), unit));
        for (size_t j = 0; j < doll.joints.size(); ++j)
            for (size_t k = 0; k < reference.rotations[j].size(); ++k) {
                const Quaterniond a = reference.rotations[j].keys()[k].value;
                const Quaterniond b = other.rotations[j].keys()[k].value;
                QVERIFY2(angleOf(a.conjugate() * b) < 1e-6,
                         qPrintable(QString("%1 frame %2").arg(j).arg(k)));
            }
        for (size_t k = 0; k < reference.rootTranslation.size(); ++k)
            QVERIFY(
                (reference.rootTranslation.keys()[k].value - other.rootTranslation.keys()[k].value)
                    .norm() < 1e-6);
    }

    // An upper-body clip on a drawing with legs: the arms and the head follow, the legs stay
    // at rest (they used to copy the arms' swing).
    void upperBodyClipLeavesTheLegsAtRest() {
        const MotionClip clip = withoutLegs(makeProceduralMotion());
        QCOMPARE(clip.validate(), std::string());
        const auto chains = findMotionChains(clip);
        QVERIFY(chains && !chains->find(ChainKind::LeftLeg) && !chains->find(ChainKind::RightLeg));
        const rig::Skeleton& doll = dollSkeleton();
        const BodyPlan body = findBodyPlan(doll);
        QCOMPARE(body.legs.size(), size_t(2));
        const auto mapping = mapMotionToSkeleton(clip, doll);
        QVERIFY(mapping);
        for (const DrawnLeg& leg : body.legs)
            for (int j : leg.joints)
                QVERIFY2(!mapping->find(doll.joints[size_t(j)].name),
                         doll.joints[size_t(j)].name.c_str());
        int arms = 0;
        for (const MappedJoint& entry : mapping->joints)
            arms += followedKind(clip, *chains, entry) == ChainKind::LeftArm ||
                    followedKind(clip, *chains, entry) == ChainKind::RightArm;
        QVERIFY(arms >= 2);
        // With the legs, the same drawing's legs follow them.
        const MotionClip walk = makeProceduralMotion();
        const auto full = mapMotionToSkeleton(walk, doll);
        QVERIFY(full);
        for (const DrawnLeg& leg : body.legs)
            QVERIFY(full->find(doll.joints[size_t(leg.joints.front())].name));
    }

    // Leg roles by hand: the deer's pairs swapped turn its head the other way and swap which of
    // the performer's legs each pair follows; a doll's legs named front and hind make it a
    // quadruped; a leg the plan missed (the robot's arm) takes a role; bad roles are refused by
    // their index and change nothing.
    void legRolesByHandOverrideTheBodyPlan() {
        const test::Rigged deer = test::rigFile(test::samplePath("deer"));
        const rig::Skeleton& skeleton = deer.rigs[0].skeleton;
        const BodyPlan found = findBodyPlan(skeleton);
        QCOMPARE(found.kind, BodyPlanKind::Quadruped);
        QCOMPARE(found.frontLegs.size(), size_t(2));
        QCOMPARE(found.hindLegs.size(), size_t(2));
        const auto top = [&](const BodyPlan& plan, int leg) {
            return skeleton.joints[size_t(plan.legs[size_t(leg)].joints.front())].name;
        };
        std::vector<LegRoleEdit> swapped;
        for (int leg : found.frontLegs)
            swapped.push_back({top(found, leg), LegRole::Hind});
        for (int leg : found.hindLegs)
            swapped.push_back({top(found, leg), LegRole::Front});
        const auto plan = applyLegRoles(found, skeleton, swapped);
        QVERIFY2(plan, plan ? "" : plan.error().message.c_str());
        QCOMPARE(plan->kind, BodyPlanKind::Quadruped);
        QCOMPARE(plan->headDirection.x(), -found.headDirection.x());
        QVERIFY2(plan->reason.find("by hand") != std::string::npos, plan->reason.c_str());
        std::vector<std::string> frontNow, hindBefore;
        for (int leg : plan->frontLegs)
            frontNow.push_back(top(*plan, leg));
        for (int leg : found.hindLegs)
            hindBefore.push_back(top(found, leg));
        std::ranges::sort(frontNow);
        std::ranges::sort(hindBefore);
        QCOMPARE(frontNow, hindBefore);
        // Each pair away from the (new) head first.
        for (const std::vector<int>* pair : {&plan->frontLegs, &plan->hindLegs})
            QVERIFY(plan->legs[size_t((*pair)[0])].foot.dot(plan->headDirection) <=
                    plan->legs[size_t((*pair)[1])].foot.dot(plan->headDirection));

        // The mapping follows the roles and keeps them; the retarget moves every leg.
        const MotionClip clip = makeProceduralMotion();
        MappingParams params;
        params.legRoles = swapped;
        const auto automatic = mapMotionToSkeleton(clip, skeleton);
        const auto byHand = mapMotionToSkeleton(clip, skeleton, params);
        QVERIFY(automatic && byHand);
        QCOMPARE(byHand->legRoles, swapped);
        QVERIFY(automatic->legRoles.empty());
        QVERIFY(byHand->joints != automatic->joints);
        for (const LegRoleEdit& role : swapped)
            QVERIFY2(byHand->find(role.joint), role.joint.c_str());

        // The doll's two legs as a front and a hind leg: a quadruped of one leg a pair.
        const rig::Skeleton& doll = dollSkeleton();
        const BodyPlan biped = findBodyPlan(doll);
        QCOMPARE(biped.kind, BodyPlanKind::Biped);
        QCOMPARE(biped.legs.size(), size_t(2));
        const std::string leftLeg = doll.joints[size_t(biped.legs[0].joints.front())].name;
        const std::string rightLeg = doll.joints[size_t(biped.legs[1].joints.front())].name;
        const auto fourLegged = applyLegRoles(
            biped, doll,
            std::vector<LegRoleEdit>{{leftLeg, LegRole::Front}, {rightLeg, LegRole::Hind}});
        QVERIFY(fourLegged);
        QCOMPARE(fourLegged->kind, BodyPlanKind::Quadruped);
        QCOMPARE(fourLegged->frontLegs.size(), size_t(1));
        QCOMPARE(fourLegged->hindLegs.size(), size_t(1));
        QVERIFY(fourLegged->headLimb >= 0);

        // A joint that is no leg's top becomes a leg: its first children down to a tip.
        const std::string arm = doll.joints.back().name;
        const auto withArm = applyLegRoles(
            biped, doll,
            std::vector<LegRoleEdit>{
                {leftLeg, LegRole::Left}, {rightLeg, LegRole::Right}, {arm, LegRole::Left}});
        QVERIFY(withArm);
        QCOMPARE(withArm->kind, BodyPlanKind::ManyLegged);
        QCOMPARE(withArm->legs.size(), size_t(3));
        QCOMPARE(withArm->leftLegs.size(), size_t(2));

        // Refusals, each naming its role.
        const struct {
            std::vector<LegRoleEdit> roles;
            const char* words;
        } bad[] = {
            {{{leftLeg, LegRole::Front}, {"limb_99_joint_1", LegRole::Hind}},
             "legRoles[1]: there is no joint \"limb_99_joint_1\""},
            {{{doll.joints[0].name, LegRole::Front}}, "legRoles[0]: \"root\" is the root"},
            {{{leftLeg, LegRole::Front}, {leftLeg, LegRole::Hind}}, "legRoles[1]: the leg of \""},
            {{{leftLeg, LegRole::Front}, {rightLeg, LegRole::Left}},
             "legRoles[1]: a leg is front or hind"},
        };
        for (const auto& b : bad) {
            const auto refused = applyLegRoles(biped, doll, b.roles);
            QVERIFY(!refused);
            QCOMPARE(refused.error().code, ErrorCode::InvalidParameter);
            QVERIFY2(refused.error().message.starts_with(b.words), refused.error().message.c_str());
            MappingParams refusedParams;
            refusedParams.legRoles = b.roles;
            QVERIFY(!mapMotionToSkeleton(clip, doll, refusedParams));
        }
        // No roles: the plan as found.
        const auto same = applyLegRoles(biped, doll, {});
        QVERIFY(same);
        QCOMPARE(same->kind, biped.kind);
        QCOMPARE(same->reason, biped.reason);
    }

    // The same on the other body plans: a quadruped's and a many-legged body's legs, seen from
    // the side or from above, take nothing from a clip without legs and stay at rest (the
    // retargeting then leaves their keys at the identity), and the warning names them.
    void upperBodyClipLeavesEveryBodyPlansLegsAtRest_data() {
        QTest::addColumn<QString>("sample");
        QTest::addColumn<BodyPlanKind>("kind");
        QTest::newRow("deer") << "deer" << BodyPlanKind::Quadruped;
        QTest::newRow("crocodile") << "crocodile" << BodyPlanKind::Quadruped;
        QTest::newRow("lobster") << "lobster" << BodyPlanKind::ManyLegged;
    }
    void upperBodyClipLeavesEveryBodyPlansLegsAtRest() {
        QFETCH(QString, sample);
        QFETCH(BodyPlanKind, kind);
        const test::Rigged rigged = test::rigFile(test::samplePath(sample));
        const rig::Skeleton& skeleton = rigged.rigs[0].skeleton;
        const BodyPlan body = findBodyPlan(skeleton);
        QCOMPARE(body.kind, kind);
        const MotionClip clip = withoutLegs(makeProceduralMotion());
        const auto mapping = mapMotionToSkeleton(clip, skeleton);
        QVERIFY(mapping);
        const auto result = retargetMotion(clip, skeleton, *mapping);
        QVERIFY(result);
        const std::vector<std::string>& notes = result->tally.notes;
        for (const DrawnLeg& leg : body.legs) {
            // The limb the leg is (or ends), by its first joint, is said to stay at rest.
            bool said = false;
            for (int j = leg.joints.front(); j > 0; j = skeleton.joints[size_t(j)].parent)
                for (const std::string& note : notes)
                    said = said || note == skeleton.joints[size_t(j)].name +
                                               ": stays at rest (the mapping gives it no chain "
                                               "of the clip)";
            QVERIFY2(said, skeleton.joints[size_t(leg.joints.front())].name.c_str());
            for (int j : leg.joints) {
                const std::string& name = skeleton.joints[size_t(j)].name;
                QVERIFY2(!mapping->find(name), name.c_str());
                for (const RotationKey& key : result->clip.rotations[size_t(j)].keys())
                    QVERIFY(key.value.isApprox(Eigen::Quaterniond::Identity(), 1e-12));
            }
        }
    }

    void rootMotionScalesWithLegLength() {
        const MotionClip clip = makeProceduralMotion();
        const rig::Skeleton& doll = dollSkeleton();
        const auto mapping = mapMotionToSkeleton(clip, doll);
        RetargetParams rp;
        rp.plane = RetargetPlane::Full3D;
        const auto result = retargetMotion(clip, doll, *mapping, rp);
        QVERIFY(result);
        // The doll's legs: the limbs following the mocap legs.
        const auto chains = findMotionChains(clip);
        double legs = 0.0;
        int count = 0;
        for (const CharacterLimb& limb : findCharacterLimbs(doll)) {
            const MappedJoint* entry = mapping->find(doll.joints[size_t(limb.joints[0])].name);
            const ChainKind kind = followedKind(clip, *chains, *entry);
            if (kind == ChainKind::LeftLeg || kind == ChainKind::RightLeg) {
                legs += limb.length;
                ++count;
            }
        }
        QCOMPARE(count, 2);
        const double ratio = legs / count / chains->legLength;
        QVERIFY(std::abs(result->tally.rootScale - ratio) < 1e-12);
        // Four cycles of 90 cm forward, towards the viewer; the hips 8 cm lower than at rest on
        // average.
        const auto& keys = result->clip.rootTranslation.keys();
        QVERIFY(std::abs(keys.back().value.z() - 4 * 90.0 * ratio) < 1e-6);
        double height = 0.0;
        for (const auto& key : keys)
            height += key.value.y();
        QVERIFY(std::abs(height / keys.size() + 8.0 * ratio) < 0.5 * ratio);
        // Not moving the root keeps it where it is drawn.
        rp.moveRoot = false;
        const auto still = retargetMotion(clip, doll, *mapping, rp);
        for (const auto& key : still->clip.rootTranslation.keys())
            QCOMPARE(key.value, Vector3d::Zero());
    }

    // A foot that is down in the clip stays where it was put down (the measure of foot sliding
    // goes under 0.1 leg lengths a second), on samples whose legs have three joints (the doll),
    // one (the robot) and two below a body joint (the deer), in the sketch plane and in 3D, and
    // on bodies drawn from above (the crocodile, the lobster).
    void feetStayPlanted_data() {
        QTest::addColumn<QString>("sample");
        QTest::addColumn<RetargetPlane>("plane");
        QTest::newRow("doll") << "doll" << RetargetPlane::Sketch;
        QTest::newRow("doll, 3d") << "doll" << RetargetPlane::Full3D;
        QTest::newRow("robot") << "robot" << RetargetPlane::Sketch;
        QTest::newRow("deer") << "deer" << RetargetPlane::Sketch;
        // Drawn from above: one-joint legs reaching out sideways, which the body's stride would
        // stretch at a contact's ends; the foot is put down within their reach.
        QTest::newRow("crocodile") << "crocodile" << RetargetPlane::Sketch;
        QTest::newRow("lobster") << "lobster" << RetargetPlane::Sketch;
    }
    void feetStayPlanted() {
        QFETCH(QString, sample);
        QFETCH(RetargetPlane, plane);
        const test::Rigged rigged = test::rigFile(test::samplePath(sample));
        const rig::Skeleton& skeleton = rigged.rigs[0].skeleton;
        const MotionClip clip = makeProceduralMotion();
        const auto mapping = mapMotionToSkeleton(clip, skeleton);
        QVERIFY(mapping);
        RetargetParams rp;
        rp.plane = plane;
        rp.plantFeet = false;
        const auto sliding = retargetMotion(clip, skeleton, *mapping, rp);
        QVERIFY(sliding);
        const auto slid = measureRetargetQuality(clip, skeleton, *mapping, sliding->clip, rp);
        QVERIFY(slid);
        rp.plantFeet = true;
        const auto planted = retargetMotion(clip, skeleton, *mapping, rp);
        QVERIFY(planted);
        const auto held = measureRetargetQuality(clip, skeleton, *mapping, planted->clip, rp);
        QVERIFY(held);
        std::printf(
            "%s: feet slide %.3f leg lengths/s, planted %.4f (%zu footfalls, %zu "
            "leg-frames, %zu out of reach)\n",
            qPrintable(QTest::currentDataTag()), slid->footSlideLegsPerSecond,
            held->footSlideLegsPerSecond, planted->tally.footfalls, planted->tally.plantedSamples,
            planted->tally.unreachedSamples);
        QVERIFY(held->contactSamples > clip.frameCount() / 4);
        QVERIFY(slid->footSlideLegsPerSecond > 0.1);  // there was sliding to stop
        // In 3D too, though the knee bends about the drawing's knee axis, across the stride when
        // the legs swing towards the viewer: the foot is put down where the leg reaches it.
        QVERIFY2(held->footSlideLegsPerSecond < 0.1,
                 qPrintable(QString::number(held->footSlideLegsPerSecond)));
        QVERIFY(planted->tally.footfalls >= 4);
        QCOMPARE(sliding->tally.footfalls, size_t(0));
        // The limbs still point as the performer's do.
        QVERIFY(held->overall.within30 >= slid->overall.within30 - 0.02);
    }

    // The bundled samples' body plans: the desk lamp is an object on its base (its two ends
    // reaching apart along the ground, from a joint of its arm), the egg and the snail chains.
    void findsObjectsAndChains_data() {
        QTest::addColumn<QString>("sample");
        QTest::addColumn<BodyPlanKind>("kind");
        QTest::newRow("desk lamp") << "desk_lamp" << BodyPlanKind::Object;
        QTest::newRow("egg") << "egg" << BodyPlanKind::Chain;
        QTest::newRow("snail") << "snail" << BodyPlanKind::Chain;
        QTest::newRow("doll") << "doll" << BodyPlanKind::Biped;
        QTest::newRow("robot") << "robot" << BodyPlanKind::Biped;
    }
    void findsObjectsAndChains() {
        QFETCH(QString, sample);
        QFETCH(BodyPlanKind, kind);
        const test::Rigged rigged = test::rigFile(test::samplePath(sample));
        const rig::Skeleton& skeleton = rigged.rigs[0].skeleton;
        const BodyPlan body = findBodyPlan(skeleton);
        QVERIFY2(body.kind == kind, body.reason.c_str());
        if (kind != BodyPlanKind::Object) {
            QCOMPARE(body.baseJoint, -1);
            return;
        }
        // The base: two ends, one to each side of the joint they branch from, below it.
        QVERIFY(body.baseJoint > 0);
        QCOMPARE(body.legs.size(), size_t(2));
        const rig::Vec3& base = skeleton.joints[size_t(body.baseJoint)].position;
        QVERIFY(body.legs[0].foot.x() < base.x() && body.legs[1].foot.x() > base.x());
        for (const DrawnLeg& end : body.legs)
            QVERIFY(end.foot.y() < base.y());
    }

    // An object stays on its base: whatever the clip, the base's joint keeps its drawn place
    // and orientation in every frame (so its ends do not slide), while its stem sways with the
    // performer's stride and the top (the lamp's shade, at the root) moves.
    void objectStandsOnItsBase() {
        const test::Rigged rigged = test::rigFile(test::samplePath("desk_lamp"));
        const rig::Skeleton& skeleton = rigged.rigs[0].skeleton;
        const BodyPlan body = findBodyPlan(skeleton);
        QCOMPARE(body.kind, BodyPlanKind::Object);
        const MotionClip clip = makeProceduralMotion();
        const auto mapping = mapMotionToSkeleton(clip, skeleton);
        QVERIFY(mapping);
        const auto result = retargetMotion(clip, skeleton, *mapping);
        QVERIFY(result);
        QVERIFY(result->tally.heldBase);
        QVERIFY(result->tally.wavedJoints >= 2);
        QVERIFY(result->tally.notes.empty());
        const std::vector<Eigen::Isometry3d> rest = rig::restTransforms(skeleton);
        const Eigen::Isometry3d& base = rest[size_t(body.baseJoint)];
        const std::vector<bool> hinge = hingeJoints(skeleton);
        double lowest = 1e300, highest = -1e300, travel = 0.0;
        rig::Pose pose;
        for (size_t f = 0; f < clip.frameCount(); ++f) {
            samplePose(result->clip, hinge, double(f) / clip.framesPerSecond, pose);
            const std::vector<Eigen::Isometry3d> posed = rig::posedTransforms(skeleton, pose);
            const Eigen::Isometry3d& now = posed[size_t(body.baseJoint)];
            QVERIFY2((now.translation() - base.translation()).norm() < 1e-9,
                     qPrintable(QString::number(f)));
            QVERIFY(angleOf(Quaterniond(now.linear() * base.linear().transpose())) < 1e-9);
            // The top's turn in the drawing's plane, and how far it moves.
            const Eigen::Vector3d x =
                posed[0].linear() * rest[0].linear().transpose() * Eigen::Vector3d::UnitX();
            const double turn = std::atan2(x.y(), x.x());
            lowest = std::min(lowest, turn);
            highest = std::max(highest, turn);
            travel = std::max(travel, (posed[0].translation() - rest[0].translation()).norm());
        }
        const double swing = (highest - lowest) * 180.0 / std::numbers::pi;
        std::printf(
            "desk lamp on the procedural walk: the top turns %.1f° peak to peak, moves "
            "up to %.1f\n",
            swing, travel);
        QVERIFY2(swing > 10.0, qPrintable(QString::number(swing)));
        QVERIFY(travel > 0.02 * rest[size_t(body.baseJoint)].translation().norm());
        // The measure of foot sliding counts the base's ends in every frame pair.
        const auto quality = measureRetargetQuality(clip, skeleton, *mapping, result->clip);
        QVERIFY(quality);
        QCOMPARE(quality->contactSamples, 2 * (clip.frameCount() - 1));
        QVERIFY(quality->footSlideLegsPerSecond < 1e-9);
        // An upper-body clip has no stride: the lamp stands still, on its base.
        const MotionClip upper = withoutLegs(clip);
        const auto still = retargetMotion(upper, skeleton, *mapMotionToSkeleton(upper, skeleton));
        QVERIFY(still);
        QCOMPARE(still->tally.wavedJoints, size_t(0));
        QCOMPARE(still->tally.notes.size(), size_t(1));
        QVERIFY2(still->tally.notes.front().find("no stride") != std::string::npos,
                 still->tally.notes.front().c_str());
        for (const RotationTrack& track : still->clip.rotations)
            for (const RotationKey& key : track.keys())
                QVERIFY(angleOf(key.value) < 1e-9);
    }

    // plantFeet() itself: the foot's tip stays put through a contact, the knee keeps bending
    // the way it did, the correction fades out around the contact, and limits the user set
    // hold (the foot then stays short of its place, and says so).
    void plantFeetHoldsTheTipWithinLimits() {
        rig::Skeleton doll = dollSkeleton();
        const MotionClip clip = makeProceduralMotion();
        const auto mapping = mapMotionToSkeleton(clip, doll);
        RetargetParams rp;
        rp.plantFeet = false;
        rp.layerLimbs = false;
        const auto result = retargetMotion(clip, doll, *mapping, rp);
        QVERIFY(result);
        const size_t frames = result->clip.frameCount();
        const double fps = result->clip.framesPerSecond;
        std::vector<std::vector<RotationKey>> keys;
        for (const RotationTrack& track : result->clip.rotations)
            keys.push_back(track.keys());
        std::vector<Vector3d> root;
        for (const auto& key : result->clip.rootTranslation.keys())
            root.push_back(key.value);
        // The left leg (its three joints) down over frames 10 to 20.
        PlantedLeg leg;
        for (size_t j = 0; j < doll.joints.size(); ++j)
            if (doll.joints[j].name.rfind("limb_1_joint_", 0) == 0)
                leg.joints.push_back(int(j));
        QCOMPARE(leg.joints.size(), size_t(3));
        const std::vector<rig::Vec3> ends = rig::restBoneEnds(doll);
        const int last = leg.joints.back();
        leg.tipLocal =
            rig::normalizedOrIdentity(doll.joints[size_t(last)].orientation).conjugate() *
            (ends[size_t(last)] - doll.joints[size_t(last)].position);
        leg.down.assign(frames, false);
        for (size_t f = 10; f <= 20; ++f)
            leg.down[f] = true;
        const auto tipAt = [&](const std::vector<std::vector<RotationKey>>& k, size_t f) {
            rig::Pose pose = rig::Pose::rest(doll);
            for (size_t j = 0; j < doll.joints.size(); ++j)
                pose.rotations[j] = k[j][f].value;
            pose.rootTranslation = root[f];
            const auto posed = rig::posedTransforms(doll, pose);
            return Vector3d(posed[size_t(last)] * leg.tipLocal);
        };
        const auto kneeBend = [&](const std::vector<std::vector<RotationKey>>& k, size_t f) {
            rig::Pose pose = rig::Pose::rest(doll);
            for (size_t j = 0; j < doll.joints.size(); ++j)
                pose.rotations[j] = k[j][f].value;
            const auto posed = rig::posedTransforms(doll, pose);
            const Vector3d h = posed[size_t(leg.joints[0])].translation();
            const Vector3d knee = posed[size_t(leg.joints[1])].translation();
            const Vector3d e = posed[size_t(leg.joints[2])].translation();
            return (knee - h).cross(e - knee).z();
        };
        PlantParams params;
        params.blendSeconds = 4.0 / fps;
        auto held = keys;
        const PlantTally tally = plantFeet(doll, held, root, {leg}, fps, params);
        QCOMPARE(tally.contacts, size_t(1));
        QCOMPARE(tally.heldSamples, size_t(11));
        QCOMPARE(tally.shortSamples, size_t(0));
        Vector3d mean = Vector3d::Zero();
        for (size_t f = 10; f <= 20; ++f)
            mean += tipAt(keys, f) / 11.0;
        for (size_t f = 10; f <= 20; ++f) {
            QVERIFY2(
                (tipAt(held, f) - mean).norm() < 1e-6,
                qPrintable(QString("frame %1: %2 off").arg(f).arg((tipAt(held, f) - mean).norm())));
            QVERIFY(kneeBend(held, f) * kneeBend(keys, 0) >= 0.0);
        }
        // Faded out 4 frames each side; untouched beyond, and the other joints never.
        QVERIFY((tipAt(held, 7) - tipAt(keys, 7)).norm() > 1e-6);
        for (size_t f : {size_t(0), size_t(5), size_t(25), frames - 1})
            QVERIFY((tipAt(held, f) - tipAt(keys, f)).norm() < 1e-12);
        for (size_t j = 0; j < doll.joints.size(); ++j)
            if (std::find(leg.joints.begin(), leg.joints.end(), int(j)) == leg.joints.end())
                for (size_t f = 0; f < frames; ++f)
                    QCOMPARE(held[j][f].value.coeffs(), keys[j][f].value.coeffs());
        // A knee the user fixed straight stops the foot short of its place.
        rig::Joint& knee = doll.joints[size_t(leg.joints[1])];
        knee.type = rig::JointType::Hinge;
        knee.limits = {-0.01, 0.01, 0.0, 0.0};
        knee.limitsSetByUser = true;
        auto limited = keys;
        for (size_t f = 0; f < frames; ++f)
            limited[size_t(leg.joints[1])][f].value = Quaterniond::Identity();
        const PlantTally stopped = plantFeet(doll, limited, root, {leg}, fps, params);
        QVERIFY(stopped.shortSamples > 0);
        for (size_t f = 0; f < frames; ++f) {
            const Quaterniond& q = limited[size_t(leg.joints[1])][f].value;
            QVERIFY(std::abs(q.x()) < 1e-12 && std::abs(q.y()) < 1e-12);
            QVERIFY(std::abs(2.0 * std::atan2(q.z(), q.w())) <= 0.01 + 1e-12);
        }
        // Legs that do not fit are left alone.
        PlantedLeg wrong = leg;
        wrong.down.pop_back();
        auto untouched = keys;
        QCOMPARE(plantFeet(doll, untouched, root, {wrong}, fps, params).heldSamples, size_t(0));
        QCOMPARE(untouched[size_t(leg.joints[0])][15].value.coeffs(),
                 keys[size_t(leg.joints[0])][15].value.coeffs());
    }

    void badInputIsAnError() {
        const rig::Skeleton& doll = dollSkeleton();
        const MotionClip walk = makeProceduralMotion();
        const auto mapping = mapMotionToSkeleton(walk, doll);
        QVERIFY(mapping);
        {
            MotionClip none = walk;
            none.rotations.clear();
            none.translations.clear();
            const auto result = retargetMotion(none, doll, *mapping);
            QVERIFY(!result);
            QCOMPARE(result.error().code, ErrorCode::EmptyInput);
        }
        {
            MotionClip nan = walk;
            nan.rotations[40] = Quaterniond(std::nan(""), 0, 0, 0);
            const auto result = retargetMotion(nan, doll, *mapping);
            QVERIFY(!result);
            QCOMPARE(result.error().code, ErrorCode::InvalidParameter);
        }
        {
            MotionClip flat = scaled(walk, 0.0);
            const auto result = retargetMotion(flat, doll, *mapping);
            QVERIFY(!result);
            QCOMPARE(result.error().code, ErrorCode::InvalidParameter);
            QVERIFY(!mapMotionToSkeleton(flat, doll));
        }
        {
            RetargetParams rp;
            rp.flatThreshold = 0.0;
            const auto result = retargetMotion(walk, doll, *mapping, rp);
            QVERIFY(!result);
            QCOMPARE(result.error().code, ErrorCode::InvalidParameter);
        }
        {
            // Entries that cannot be used are skipped and noted; a zero-length segment too.
            MotionClip zero = walk;
            const auto chains = findMotionChains(zero);
            const int knee = chains->find(ChainKind::LeftLeg)->joints[1];
            zero.joints[size_t(knee)].offset.setZero();
            for (size_t f = 0; f < zero.frameCount(); ++f)
                zero.translations[f * zero.joints.size() + size_t(knee)].setZero();
            MotionMapping broken = *mapping;
            QVERIFY(broken.joints.size() >= 4);
            broken.joints[1].motionJoint = "LeftUpLeg";  // zero length
            broken.joints[1].motionEndJoint = "LeftLeg";
            broken.joints[3].motionEndJoint = "Hips";   // not below its start
            broken.joints.push_back(broken.joints[2]);  // twice
            broken.joints.push_back({"no_such_joint", "Hips", "Spine", false});
            const auto result = retargetMotion(zero, doll, broken);
            QVERIFY(result);
            QCOMPARE(result->tally.skippedEntries, size_t(4));
            // One note per skipped entry, and one for the limb whose first joint lost its entry.
            QCOMPARE(result->tally.notes.size(), size_t(5));
            QVERIFY(std::ranges::any_of(result->tally.notes, [](const std::string& note) {
                return note.find("stays at rest") != std::string::npos;
            }));
            QCOMPARE(QString::fromStdString(result->clip.validate(doll.joints.size())), QString());
        }
    }
};

QTEST_APPLESS_MAIN(TestRetarget)
#include "tst_retarget.moc"
