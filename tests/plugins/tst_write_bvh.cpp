#include <cmath>
#include <random>

#include <QDir>
#include <QTemporaryDir>
#include <QTest>

#include "file_size_limit.h"
#include "inkrig/bvh/read_bvh.h"
#include "inkrig/bvh/write_bvh.h"

using namespace inkrig;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

QString bvhDir() {
    return QStringLiteral(INKRIG_SHARED_DATA_DIR "/bvh");
}

double rotationDistance(const Quaterniond& a, const Quaterniond& b) {
    return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

// Largest rotation and translation differences between two clips with the same skeleton.
struct Difference {
    double rotation = 0.0;
    double translation = 0.0;
};

Difference compare(const anim::MotionClip& a, const anim::MotionClip& b) {
    Difference d;
    for (size_t i = 0; i < a.rotations.size(); ++i) {
        d.rotation = std::max(d.rotation, rotationDistance(a.rotations[i], b.rotations[i]));
        d.translation = std::max(d.translation, (a.translations[i] - b.translations[i]).norm());
    }
    return d;
}

// A clip with random rotations (no gimbal-locked frames are likely) on a 3-joint chain.
anim::MotionClip randomClip(unsigned seed) {
    anim::MotionClip clip;
    clip.framesPerSecond = 24.0;
    clip.joints = {{"Root", -1, Vector3d(1, 2, 3), false},
                   {"mixamorig:Arm", 0, Vector3d(0, 10, 0), false},
                   {"mixamorig:Arm_End", 1, Vector3d(0, 5, 0), true}};
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int f = 0; f < 50; ++f) {
        for (size_t j = 0; j < clip.joints.size(); ++j) {
            const bool end = clip.joints[j].endSite;
            clip.rotations.push_back(
                end ? Quaterniond::Identity()
                    : Quaterniond(unit(random), unit(random), unit(random), unit(random))
                          .normalized());
            clip.translations.push_back(
                j == 0 ? Vector3d(unit(random), unit(random), unit(random)) * 100
                       : clip.joints[j].offset);
        }
    }
    return clip;
}

}  // namespace

class WriteBvhTest : public QObject {
    Q_OBJECT

private slots:
    void corpusRoundTrip_data();
    void corpusRoundTrip();
    void everyOrderRoundTrip_data();
    void everyOrderRoundTrip();
    void positionsOnEveryJoint();
    void listedOrderIsWritten();
    void fileRoundTrip();
    void invalidInput();
};

void WriteBvhTest::corpusRoundTrip_data() {
    QTest::addColumn<QString>("path");
    for (const QString& file : QDir(bvhDir()).entryList({"*.bvh"}, QDir::Files, QDir::Name))
        QTest::newRow(qPrintable(file)) << QDir(bvhDir()).filePath(file);
}

void WriteBvhTest::corpusRoundTrip() {
    QFETCH(QString, path);
    const auto original = bvh::readBvhFile(path.toStdString());
    QVERIFY(original);
    bvh::WriteBvhOptions options;
    options.decimals = 10;
    options.positionsOnEveryJoint = true;  // bandai files move every joint
    const auto text = bvh::writeBvh(original->clip, options);
    QVERIFY(text);
    const auto again = bvh::readBvh(*text);
    QVERIFY2(again, again ? "" : again.error().message.c_str());
    QVERIFY(again->warnings.empty());
    const anim::MotionClip& a = original->clip;
    const anim::MotionClip& b = again->clip;
    QCOMPARE(b.joints.size(), a.joints.size());
    for (size_t j = 0; j < a.joints.size(); ++j) {
        QCOMPARE(b.joints[j].name, a.joints[j].name);
        QCOMPARE(b.joints[j].parent, a.joints[j].parent);
        QCOMPARE(b.joints[j].endSite, a.joints[j].endSite);
        QVERIFY((b.joints[j].offset - a.joints[j].offset).norm() < 1e-9);
    }
    QCOMPARE(b.frameCount(), a.frameCount());
    QVERIFY(std::abs(b.framesPerSecond - a.framesPerSecond) < 1e-9 * a.framesPerSecond);
    const Difference d = compare(a, b);
    QVERIFY2(d.rotation < 1e-9 && d.translation < 1e-9,
             qPrintable(QString("rotation %1, translation %2").arg(d.rotation).arg(d.translation)));
}

void WriteBvhTest::everyOrderRoundTrip_data() {
    QTest::addColumn<QString>("order");
    for (const char* order : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"})
        QTest::newRow(order) << QString(order);
}

void WriteBvhTest::everyOrderRoundTrip() {
    QFETCH(QString, order);
    const anim::MotionClip clip = randomClip(7);
    bvh::WriteBvhOptions options;
    options.rotationOrder = order.toStdString();
    options.decimals = 10;
    const auto text = bvh::writeBvh(clip, options);
    QVERIFY(text);
    QVERIFY(QString::fromStdString(*text).contains(
        QString("CHANNELS 3 %1rotation %2rotation %3rotation")
            .arg(order[0])
            .arg(order[1])
            .arg(order[2])));
    const auto again = bvh::readBvh(*text);
    QVERIFY(again);
    const Difference d = compare(clip, again->clip);
    QVERIFY2(d.rotation < 1e-9 && d.translation < 1e-9,
             qPrintable(QString("rotation %1, translation %2").arg(d.rotation).arg(d.translation)));
    // Default precision (6 decimals) is still close.
    options.decimals = 6;
    const Difference coarse = compare(clip, bvh::readBvh(*bvh::writeBvh(clip, options))->clip);
    QVERIFY(coarse.rotation < 1e-7 && coarse.rotation > 0.0);
}

void WriteBvhTest::positionsOnEveryJoint() {
    anim::MotionClip clip = randomClip(3);
    clip.translations[1] = Vector3d(4, 5, 6);  // frame 0, the arm moves off its offset
    const auto rootOnly = bvh::readBvh(*bvh::writeBvh(clip));
    QCOMPARE(rootOnly->clip.translation(0, 1), clip.joints[1].offset);
    bvh::WriteBvhOptions options;
    options.positionsOnEveryJoint = true;
    const auto everyJoint = bvh::readBvh(*bvh::writeBvh(clip, options));
    QVERIFY((everyJoint->clip.translation(0, 1) - Vector3d(4, 5, 6)).norm() < 1e-6);
}

void WriteBvhTest::listedOrderIsWritten() {
    // A rotation of 30° about X then the root's ZXY order: the written angles are (0, 30, 0).
    anim::MotionClip clip = randomClip(1);
    clip.rotations[0] = Quaterniond(Eigen::AngleAxisd(30.0 * M_PI / 180.0, Vector3d::UnitX()));
    clip.translations[0] = Vector3d(1, 2, 3);
    bvh::WriteBvhOptions options;
    options.rotationOrder = "ZXY";
    options.decimals = 3;
    const std::string text = *bvh::writeBvh(clip, options);
    const size_t row = text.find("Frame Time: ");
    const std::string firstRow = text.substr(text.find('\n', row) + 1, 40);
    QVERIFY2(firstRow.starts_with("1.000 2.000 3.000 0.000 30.000 0.000 ") ||
                 firstRow.starts_with("1.000 2.000 3.000 -0.000 30.000 -0.000 ") ||
                 firstRow.starts_with("1.000 2.000 3.000 0.000 30.000 -0.000 ") ||
                 firstRow.starts_with("1.000 2.000 3.000 -0.000 30.000 0.000 "),
             firstRow.c_str());
}

void WriteBvhTest::fileRoundTrip() {
    QTemporaryDir dir;
    const std::filesystem::path path = (dir.path() + "/clip.bvh").toStdString();
    const anim::MotionClip clip = randomClip(5);
    QVERIFY(bvh::writeBvhFile(clip, path));
    const auto again = bvh::readBvhFile(path);
    QVERIFY(again);
    QCOMPARE(again->clip.frameCount(), clip.frameCount());
    QCOMPARE(again->clip.framesPerSecond, 24.0);
    const auto failed = bvh::writeBvhFile(clip, "/nonexistent/folder/clip.bvh");
    QVERIFY(!failed);
    QCOMPARE(failed.error().code, ErrorCode::WriteFailed);
    // A full disk: the old file stays whole and no temporary file is left.
    {
        const test::FileSizeLimit limit(1000);
        const auto full = bvh::writeBvhFile(randomClip(200), path);
        QVERIFY(!full);
        QCOMPARE(full.error().code, ErrorCode::WriteFailed);
    }
    QCOMPARE(bvh::readBvhFile(path)->clip.frameCount(), clip.frameCount());
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"clip.bvh"});
}

void WriteBvhTest::invalidInput() {
    anim::MotionClip broken = randomClip(2);
    broken.framesPerSecond = 0.0;
    QCOMPARE(bvh::writeBvh(broken).error().code, ErrorCode::InvalidParameter);
    bvh::WriteBvhOptions options;
    options.rotationOrder = "XXY";
    QCOMPARE(bvh::writeBvh(randomClip(2), options).error().code, ErrorCode::InvalidParameter);
    options.rotationOrder = "XY";
    QCOMPARE(bvh::writeBvh(randomClip(2), options).error().code, ErrorCode::InvalidParameter);
}

QTEST_APPLESS_MAIN(WriteBvhTest)
#include "tst_write_bvh.moc"
