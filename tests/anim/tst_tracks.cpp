#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <QTest>

#include "inkrig/anim/clip.h"

using namespace inkrig;
using namespace inkrig::anim;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr double kPi = std::numbers::pi;

Quaterniond aboutZ(double angle) {
    return Quaterniond(Eigen::AngleAxisd(angle, Vector3d::UnitZ()));
}

Quaterniond about(const Vector3d& axis, double angle) {
    return Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

// In (−π, π], whichever of ±q it is given.
double angleAboutZ(const Quaterniond& q) {
    return std::remainder(2.0 * std::atan2(q.z(), q.w()), 2.0 * kPi);
}

// The angular velocity (rad/s, as a vector) of a track at `time`, from a central difference.
Vector3d angularVelocity(const RotationTrack& track, double time, double h, bool hinge = false) {
    const Quaterniond a = track.sample(time - h, hinge), b = track.sample(time + h, hinge);
    const Eigen::AngleAxisd delta(b * a.conjugate());
    return delta.axis() * (delta.angle() / (2 * h));
}

}  // namespace

class TracksTest : public QObject {
    Q_OBJECT

private slots:
    // Clips, tracks and keys compare to the bit: the document tells an edit that changes
    // nothing by them.
    void equalityIsToTheBit() {
        Clip a = Clip::forJoints(2, 30.0, 1.0);
        const Quaterniond q(Eigen::AngleAxisd(0.3, Vector3d::UnitZ()));
        a.rotations[1].setKey(0.5, q);
        a.rootTranslation.setKey(0.25, Vector3d(1, 2, 3));
        Clip b = a;
        QVERIFY(a == b);
        b.rotations[1].setKey(0.5, q, Interpolation::Linear);
        QVERIFY(!(a == b));
        b = a;
        b.rootTranslation.setKey(0.25, Vector3d(1, 2, std::nextafter(3.0, 4.0)));
        QVERIFY(!(a == b));
        b = a;
        b.looping = true;
        QVERIFY(!(a == b));
        RotationKey k{0.5, q, Interpolation::Smooth};
        RotationKey opposite{0.5, Quaterniond(-q.coeffs()), Interpolation::Smooth};
        QVERIFY(k == k);
        QVERIFY(!(k == opposite));  // the same rotation, other coefficients
    }

    // ---- Interpolation maths

    void slerpTakesTheShorterArc() {
        // 170° about z, given as the negative quaternion (the same rotation, the long way round).
        const Quaterniond far(-aboutZ(170.0 * kPi / 180.0).coeffs());
        const Quaterniond middle = slerpShorter(Quaterniond::Identity(), far, 0.5);
        QVERIFY(middle.angularDistance(aboutZ(85.0 * kPi / 180.0)) < 1e-9);
        QVERIFY(slerpShorter(Quaterniond::Identity(), far, 0.0).isApprox(Quaterniond::Identity()));
        QVERIFY(slerpShorter(Quaterniond::Identity(), far, 1.0).angularDistance(far) < 1e-9);
    }

    void keysAreKeptOnTheShorterArc() {
        RotationTrack track;
        track.setKey(0.0, Quaterniond(-Quaterniond::Identity().coeffs()), Interpolation::Linear);
        track.setKey(1.0, Quaterniond(-aboutZ(3.0).coeffs()), Interpolation::Linear);
        QCOMPARE(QString::fromStdString(track.validate()), QString());
        QVERIFY(track.keys()[0].value.w() >= 0.0);
        QVERIFY(track.keys()[1].value.dot(track.keys()[0].value) >= 0.0);
        QVERIFY(track.sample(0.5).angularDistance(aboutZ(1.5)) < 1e-9);
    }

    void linearSegmentsTurnAtAConstantRate() {
        RotationTrack track;
        const Vector3d axis(1, 2, 0.5);
        track.setKey(1.0, Quaterniond::Identity(), Interpolation::Linear);
        track.setKey(3.0, about(axis, 1.2), Interpolation::Linear);
        for (double u : {0.1, 0.25, 0.5, 0.9})
            QVERIFY(track.sample(1.0 + 2.0 * u).angularDistance(about(axis, 1.2 * u)) < 1e-9);
    }

    void constantKeysStep() {
        RotationTrack track;
        track.setKey(0.0, aboutZ(0.2), Interpolation::Constant);
        track.setKey(1.0, aboutZ(0.9), Interpolation::Constant);
        QVERIFY(track.sample(0.999).isApprox(aboutZ(0.2)));
        QVERIFY(track.sample(1.0).isApprox(aboutZ(0.9)));
        TranslationTrack translation;
        translation.setKey(0.0, Vector3d(1, 2, 3), Interpolation::Constant);
        translation.setKey(2.0, Vector3d(5, 5, 5), Interpolation::Constant);
        QCOMPARE(translation.sample(1.5), Vector3d(1, 2, 3));
    }

    void valuesAreHeldOutsideTheKeys() {
        RotationTrack track;
        track.setKey(1.0, aboutZ(0.3));
        track.setKey(2.0, aboutZ(0.6));
        QVERIFY(track.sample(0.0).isApprox(aboutZ(0.3)));
        QVERIFY(track.sample(5.0).isApprox(aboutZ(0.6)));
        QVERIFY(RotationTrack().sample(1.0).isApprox(Quaterniond::Identity()));
    }

    void smoothRotationsPassThroughTheKeysWithContinuousTurning() {
        RotationTrack track;
        const std::vector<Quaterniond> values{Quaterniond::Identity(), about({1, 0, 0}, 0.8),
                                              about({0, 1, 1}, 1.1), about({1, 1, 0}, -0.4),
                                              about({0, 0, 1}, 0.7)};
        for (size_t i = 0; i < values.size(); ++i)
            track.setKey(0.5 * i, values[i], Interpolation::Smooth);
        for (size_t i = 0; i < values.size(); ++i)
            QVERIFY(track.sample(0.5 * i).angularDistance(values[i]) < 1e-9);
        // The cubic is C1: the turning rate on both sides of an interior key agrees.
        for (size_t i = 1; i + 1 < values.size(); ++i) {
            const double t = 0.5 * i;
            const Vector3d before = angularVelocity(track, t - 2e-4, 1e-4);
            const Vector3d after = angularVelocity(track, t + 2e-4, 1e-4);
            QVERIFY2((before - after).norm() < 0.02 * std::max(1.0, before.norm()),
                     qPrintable(
                         QString("key %1: %2 vs %3").arg(i).arg(before.norm()).arg(after.norm())));
        }
    }

    void smoothHingesNeverOvershootTheirKeys() {
        // Keys at a hinge's limit (±100°) and a hold: a Catmull-Rom spline would swing past them.
        const double limit = 100.0 * kPi / 180.0;
        const std::vector<double> angles{0.0, limit, limit, -limit, 0.3, limit};
        RotationTrack track;
        for (size_t i = 0; i < angles.size(); ++i)
            track.setKey(0.4 * i, aboutZ(angles[i]), Interpolation::Smooth);
        for (size_t k = 0; k + 1 < angles.size(); ++k) {
            const double low = std::min(angles[k], angles[k + 1]) - 1e-9;
            const double high = std::max(angles[k], angles[k + 1]) + 1e-9;
            for (int s = 0; s <= 100; ++s) {
                const double angle = angleAboutZ(track.sample(0.4 * (k + s / 100.0), true));
                QVERIFY2(angle >= low && angle <= high,
                         qPrintable(QString("segment %1: %2 outside [%3, %4]")
                                        .arg(k)
                                        .arg(angle)
                                        .arg(low)
                                        .arg(high)));
            }
        }
        // And it is smooth: the rate is continuous at the interior key where it turns back.
        const double a = angularVelocity(track, 0.4 * 3 - 1e-5, 1e-6, true).z();
        const double b = angularVelocity(track, 0.4 * 3 + 1e-5, 1e-6, true).z();
        QVERIFY(std::abs(a - b) < 0.1);
    }

    void translationsPassThroughTheirKeys() {
        TranslationTrack track;
        const std::vector<Vector3d> points{{0, 0, 0}, {1, 2, 0}, {3, 1, 1}, {4, 4, 2}};
        for (size_t i = 0; i < points.size(); ++i)
            track.setKey(i * 0.25, points[i]);
        for (size_t i = 0; i < points.size(); ++i)
            QVERIFY((track.sample(i * 0.25) - points[i]).norm() < 1e-12);
        QVERIFY((track.sample(0.125) - Vector3d(0.5, 1, 0)).norm() < 1.0);
    }

    // ---- Editing keeps the invariants

    void setKeyReplacesAKeyAtTheSameTime() {
        RotationTrack track;
        track.setKey(1.0, aboutZ(0.1));
        track.setKey(1.0 + 1e-12, aboutZ(0.5));
        QCOMPARE(track.size(), size_t(1));
        QVERIFY(track.keys()[0].value.isApprox(aboutZ(0.5)));
    }

    void movedKeysReplaceTheKeysTheyLandOn() {
        TranslationTrack track;
        for (int i = 0; i < 4; ++i)
            track.setKey(i, Vector3d(i, 0, 0));
        const size_t moving[] = {1};
        track.moveKeys(moving, 1.0);  // lands on the key at 2
        QCOMPARE(track.size(), size_t(3));
        QCOMPARE(track.keys()[1].time, 2.0);
        QCOMPARE(track.keys()[1].value.x(), 1.0);
        // Never before 0: the whole selection stops there.
        const size_t first[] = {0, 1};
        track.moveKeys(first, -10.0);
        QCOMPARE(track.keys()[0].time, 0.0);
        QCOMPARE(QString::fromStdString(track.validate()), QString());
    }

    void scaleCopyAndPaste() {
        RotationTrack track;
        for (int i = 0; i <= 4; ++i)
            track.setKey(i * 0.5, aboutZ(0.1 * i));
        track.scaleTime(0.0, 2.0);
        QCOMPARE(track.keys().back().time, 4.0);
        const auto copied = track.copyRange(1.0, 2.0);  // the keys at 1 and 2
        QCOMPARE(copied.size(), size_t(2));
        QCOMPARE(copied.front().time, 0.0);
        track.paste(copied, 6.0);
        QCOMPARE(track.size(), size_t(7));
        QVERIFY(track.sample(7.0).isApprox(aboutZ(0.2)));
        QCOMPARE(QString::fromStdString(track.validate()), QString());
    }

    void randomEditsKeepEveryInvariant() {
        std::mt19937 random(7);
        auto uniform = [&](double a, double b) {
            return std::uniform_real_distribution<double>(a, b)(random);
        };
        RotationTrack track;
        for (int step = 0; step < 3000; ++step) {
            const int what = std::uniform_int_distribution<int>(0, 6)(random);
            std::vector<size_t> some;
            for (size_t i = 0; i < track.size(); ++i)
                if (uniform(0, 1) < 0.3)
                    some.push_back(i);
            switch (what) {
                case 0:
                case 1:
                    track.setKey(
                        uniform(0, 10),
                        about({uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)}, uniform(-4, 4)),
                        static_cast<Interpolation>(
                            std::uniform_int_distribution<int>(0, 2)(random)));
                    break;
                case 2:
                    track.removeKeys(some);
                    break;
                case 3:
                    track.moveKeys(some, uniform(-2, 2));
                    break;
                case 4:
                    track.scaleTime(uniform(0, 5), uniform(0.5, 2));
                    break;
                case 5:
                    track.paste(track.copyRange(uniform(0, 5), uniform(5, 10)), uniform(0, 8));
                    break;
                case 6:
                    if (!track.empty())
                        track.setInterpolation(random() % track.size(), Interpolation::Linear);
                    break;
            }
            const std::string problem = track.validate();
            QVERIFY2(problem.empty(), problem.c_str());
            const Quaterniond q = track.sample(uniform(-1, 12), uniform(0, 1) < 0.5);
            QVERIFY(q.coeffs().allFinite() && std::abs(q.norm() - 1.0) < 1e-9);
        }
    }

    void aLinearTrackMadeSmoothSamplesAsOneKeyedSmooth() {
        // A track of Linear keys keeps no cubic data; making a key Smooth must build it.
        const std::vector<double> angles{0.0, 0.9, 1.4, -0.3, 0.5};
        RotationTrack linear, keyed;
        std::vector<RotationKey> keys;
        for (size_t i = 0; i < angles.size(); ++i)
            keys.push_back({0.25 * i, aboutZ(angles[i]), Interpolation::Linear});
        linear.assign(keys);
        keys[2].interpolation = Interpolation::Smooth;
        keyed.assign(keys);
        linear.setInterpolation(2, Interpolation::Smooth);
        QCOMPARE(QString::fromStdString(linear.validate()), QString());
        for (int s = 0; s <= 40; ++s)
            for (bool hinge : {false, true}) {
                const double t = 0.025 * s;
                QVERIFY(linear.sample(t, hinge).coeffs() == keyed.sample(t, hinge).coeffs());
            }
        TranslationTrack line;
        std::vector<TranslationKey> points;
        for (int i = 0; i < 4; ++i)
            points.push_back({0.5 * i, Vector3d(i, i * i, 0), Interpolation::Linear});
        line.assign(points);
        points[1].interpolation = Interpolation::Smooth;
        TranslationTrack curve;
        curve.assign(points);
        line.setInterpolation(1, Interpolation::Smooth);
        QCOMPARE(QString::fromStdString(line.validate()), QString());
        QCOMPARE(line.sample(0.75), curve.sample(0.75));
        QVERIFY((line.sample(0.75) - Vector3d(1.5, 2.25, 0)).norm() < 1e-12);
    }

    // ---- Clips

    void clipsLoopOrClamp() {
        Clip clip = Clip::forJoints(2, 24.0, 2.0);
        QCOMPARE(clip.playTime(2.5), 2.0);
        QCOMPARE(clip.playTime(-1.0), 0.0);
        clip.looping = true;
        QVERIFY(std::abs(clip.playTime(2.5) - 0.5) < 1e-12);
        QVERIFY(std::abs(clip.playTime(-0.5) - 1.5) < 1e-12);
    }

    void clipValidation() {
        Clip clip = Clip::forJoints(3, 30.0, 1.0);
        QCOMPARE(QString::fromStdString(clip.validate(3)), QString());
        QVERIFY(!clip.validate(4).empty());
        clip.rotations[1].setKey(1.5, aboutZ(0.3));
        QVERIFY(QString::fromStdString(clip.validate(3)).contains("after the end"));
        clip.length = 2.0;
        clip.framesPerSecond = 0.0;
        QVERIFY(!clip.validate(3).empty());
        // The bounds a loaded clip keeps: 1–1000 frames a second, at most 10^6 frames, so that
        // bake() never converts an out-of-range double or allocates without end.
        for (const double fps : {1e-300, 0.5, 1001.0, std::numeric_limits<double>::quiet_NaN()}) {
            clip.framesPerSecond = fps;
            QVERIFY2(QString::fromStdString(clip.validate(3)).contains("frame rate"),
                     qPrintable(QString::number(fps)));
        }
        clip.framesPerSecond = 1000.0;
        clip.length = 500.0;
        QCOMPARE(QString::fromStdString(clip.validate(3)), QString());
        QCOMPARE(clip.frameCount(), size_t(500'001));
        clip.length = 500.002;
        QVERIFY(QString::fromStdString(clip.validate(3)).contains("500 000 frames"));
        clip.length = 1e300;
        QVERIFY(QString::fromStdString(clip.validate(3)).contains("500 000 frames"));
    }

    // A saved clip is read back through assign(): the keys it made must come back to the bit,
    // whatever the scale of the quaternions it was given (the project fuzzer found keys that
    // normalised to another last bit on every load).
    void assigningTheKeysOfATrackAgainChangesNothing() {
        std::mt19937_64 random(11);
        std::uniform_real_distribution<double> component(-1.0, 1.0);
        std::uniform_int_distribution<int> exponent(-40, 40);
        std::vector<RotationKey> keys;
        // Keys of every scale, a zero one and ones from the fuzzer's kind (whole numbers).
        keys.push_back({0.0, Quaterniond(0, 0, 0, 0), Interpolation::Linear});
        keys.push_back({0.5,
                        Quaterniond(6.8107683401697976, -12.316147976653301, -11.952293416444832,
                                    8.2067300149556353),
                        Interpolation::Smooth});
        keys.push_back({1.0, Quaterniond(3, 0, 0, 7), Interpolation::Smooth});
        for (int k = 0; k < 20000; ++k) {
            const double scale = std::ldexp(1.0, exponent(random));
            keys.push_back({2.0 + k * 0.01,
                            Quaterniond(component(random) * scale, component(random) * scale,
                                        component(random) * scale, component(random) * scale),
                            Interpolation::Smooth});
        }
        RotationTrack track;
        track.assign(keys);
        RotationTrack again;
        again.assign(track.keys());
        QCOMPARE(again.keys().size(), track.keys().size());
        int changed = 0;
        for (size_t k = 0; k < track.keys().size(); ++k)
            changed +=
                !(again.keys()[k].value.coeffs().array() == track.keys()[k].value.coeffs().array())
                     .all();
        QCOMPARE(changed, 0);
        for (size_t k = 1; k < track.keys().size(); ++k)
            QVERIFY(std::abs(track.keys()[k].value.norm() - 1.0) < 1e-15);
    }

    void bakeAndKeyEveryFrameRoundTrip() {
        rig::Skeleton skeleton;
        skeleton.joints.resize(3);
        skeleton.joints[1].type = rig::JointType::Hinge;
        Clip clip = Clip::forJoints(3, 10.0, 1.0);
        clip.rotations[0].setKey(0.0, Quaterniond::Identity());
        clip.rotations[0].setKey(1.0, about({0, 1, 0}, 0.5));
        clip.rotations[1].setKey(0.0, aboutZ(-0.4));
        clip.rotations[1].setKey(0.5, aboutZ(0.9));
        clip.rootTranslation.setKey(0.0, Vector3d::Zero());
        clip.rootTranslation.setKey(1.0, Vector3d(10, 0, 0));
        const rig::SampledClip sampled = bake(clip, skeleton);
        QCOMPARE(sampled.frames.size(), size_t(11));
        QVERIFY(sampled.frames[5].rotations[1].isApprox(aboutZ(0.9)));
        QVERIFY((sampled.frames[10].rootTranslation - Vector3d(10, 0, 0)).norm() < 1e-12);
        const Clip keyed = keyEveryFrame(sampled);
        QCOMPARE(QString::fromStdString(keyed.validate(3)), QString());
        const rig::SampledClip again = bake(keyed, skeleton);
        for (size_t f = 0; f < sampled.frames.size(); ++f)
            for (size_t j = 0; j < 3; ++j)
                QVERIFY(again.frames[f].rotations[j].angularDistance(
                            sampled.frames[f].rotations[j]) < 1e-9);
    }
};

QTEST_GUILESS_MAIN(TracksTest)
#include "tst_tracks.moc"
