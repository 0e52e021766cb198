#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <random>
#include <string>

#include <QDir>
#include <QTest>

#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "inkrig/bvh/read_bvh.h"
#include "inkrig/bvh/write_bvh.h"

using namespace inkrig;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

QString bvhDir() {
    return QStringLiteral(INKRIG_SHARED_DATA_DIR "/bvh");
}

// A small valid file; lines numbered in the comments.
const std::string kSimple =
    "HIERARCHY\n"                                                                 // 1
    "ROOT Hips\n"                                                                 // 2
    "{\n"                                                                         // 3
    "  OFFSET 0 0 0\n"                                                            // 4
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"  // 5
    "  JOINT Spine\n"                                                             // 6
    "  {\n"                                                                       // 7
    "    OFFSET 0 10 0\n"                                                         // 8
    "    CHANNELS 3 Zrotation Xrotation Yrotation\n"                              // 9
    "    End Site\n"                                                              // 10
    "    {\n"                                                                     // 11
    "      OFFSET 0 5 0\n"                                                        // 12
    "    }\n"                                                                     // 13
    "  }\n"                                                                       // 14
    "}\n"                                                                         // 15
    "MOTION\n"                                                                    // 16
    "Frames: 2\n"                                                                 // 17
    "Frame Time: 0.04\n"                                                          // 18
    "1 2 3 10 20 30 40 50 60\n"                                                   // 19
    "4 5 6 -10 -20 -30 -40 -50 -60\n";                                            // 20

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    Q_ASSERT(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

Quaterniond about(char axis, double degrees) {
    const double radians = degrees * std::numbers::pi / 180.0;
    const Vector3d unit = axis == 'X'   ? Vector3d::UnitX()
                          : axis == 'Y' ? Vector3d::UnitY()
                                        : Vector3d::UnitZ();
    return Quaterniond(Eigen::AngleAxisd(radians, unit));
}

// Distance between two rotations as quaternions, whichever sign each has.
double rotationDistance(const Quaterniond& a, const Quaterniond& b) {
    return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

// Checks that `text` fails with a parse error whose message starts with "line <line>:" and
// contains `needle`.
void expectParseError(const std::string& text, int line, const QString& needle) {
    const auto result = bvh::readBvh(text);
    QVERIFY2(!result, "the input was accepted");
    QCOMPARE(result.error().code, ErrorCode::ParseError);
    const QString message = QString::fromStdString(result.error().message);
    if (line > 0)
        QVERIFY2(message.startsWith(QStringLiteral("line %1: ").arg(line)), qPrintable(message));
    QVERIFY2(message.contains(needle), qPrintable(message));
}

// World positions at `frame` from Assimp's scene: nodes with an animation channel take that
// frame's position and rotation keys (Assimp keeps a single position key, the offset, for joints
// without position channels), the others their node transform (the offset).
std::map<std::string, Vector3d> assimpPositions(const aiScene* scene, unsigned frame) {
    std::map<std::string, const aiNodeAnim*> channels;
    if (scene->mNumAnimations > 0) {
        const aiAnimation* animation = scene->mAnimations[0];
        for (unsigned c = 0; c < animation->mNumChannels; ++c)
            channels[animation->mChannels[c]->mNodeName.C_Str()] = animation->mChannels[c];
    }
    std::map<std::string, Vector3d> positions;
    std::vector<std::pair<const aiNode*, Eigen::Isometry3d>> stack{
        {scene->mRootNode, Eigen::Isometry3d::Identity()}};
    while (!stack.empty()) {
        auto [node, parentWorld] = stack.back();
        stack.pop_back();
        Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
        const auto found = channels.find(node->mName.C_Str());
        if (found != channels.end()) {
            const aiNodeAnim* channel = found->second;
            const aiVector3D& t =
                channel->mPositionKeys[std::min(frame, channel->mNumPositionKeys - 1)].mValue;
            const aiQuaternion& q =
                channel->mRotationKeys[std::min(frame, channel->mNumRotationKeys - 1)].mValue;
            local.translation() = Vector3d(t.x, t.y, t.z);
            local.linear() = Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
        } else {
            const aiMatrix4x4& m = node->mTransformation;
            local.translation() = Vector3d(m.a4, m.b4, m.c4);
        }
        const Eigen::Isometry3d world = parentWorld * local;
        positions[node->mName.C_Str()] = world.translation();
        for (unsigned c = 0; c < node->mNumChildren; ++c)
            stack.push_back({node->mChildren[c], world});
    }
    return positions;
}

// A 31-joint clip (a chain of 30 with an End Site) of `frames` frames of varied motion, as
// writeBvh() text: 93 values a row, about 950 bytes, so 3000 frames are 2.8 MB, past the
// default threshold for reading on several threads.
std::string bigBvhText(int frames) {
    anim::MotionClip clip;
    clip.framesPerSecond = 120.0;
    std::mt19937 random(31);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    clip.joints.push_back({"Hips", -1, Vector3d(0.0, 94.0, 0.0), false});
    for (int j = 1; j < 30; ++j)
        clip.joints.push_back({"Joint" + std::to_string(j), j - 1,
                               Vector3d(unit(random), 4.0 + unit(random), unit(random)), false});
    clip.joints.push_back({"Joint29_End", 29, Vector3d(0.0, 3.0, 0.0), true});
    for (int f = 0; f < frames; ++f)
        for (const anim::MotionJoint& joint : clip.joints) {
            clip.rotations.push_back(
                joint.endSite
                    ? Quaterniond::Identity()
                    : Quaterniond(Eigen::AngleAxisd(
                          3.0 * unit(random),
                          Vector3d(unit(random), unit(random), unit(random)).normalized())));
            clip.translations.push_back(joint.parent < 0
                                            ? Vector3d(100.0 * unit(random), 94.0, unit(random))
                                            : joint.offset);
        }
    auto text = bvh::writeBvh(clip);
    Q_ASSERT(text);
    return *text;
}

// Reads `text` on one thread and on four (whatever the size, in pieces of at least 16 KiB), and
// checks that both give the same: the same clip bit for bit and the same warnings, or the same
// error. Returns the one-thread result.
Result<plugins::MotionImport> readBothWays(const std::string& text) {
    auto one = bvh::readBvh(text, {.threads = 1});
    const auto four = bvh::readBvh(text, {.threadThresholdBytes = 0, .threads = 4});
    [&] {
        QCOMPARE(bool(four), bool(one));
        if (!one) {
            QCOMPARE(four.error().code, one.error().code);
            QCOMPARE(QString::fromStdString(four.error().message),
                     QString::fromStdString(one.error().message));
            return;
        }
        QCOMPARE(four->warnings, one->warnings);
        const anim::MotionClip &a = one->clip, &b = four->clip;
        QCOMPARE(b.joints.size(), a.joints.size());
        QCOMPARE(b.framesPerSecond, a.framesPerSecond);
        QCOMPARE(b.rotations.size(), a.rotations.size());
        QCOMPARE(b.translations.size(), a.translations.size());
        QVERIFY(std::memcmp(b.rotations.data(), a.rotations.data(),
                            a.rotations.size() * sizeof(Quaterniond)) == 0);
        QVERIFY(std::memcmp(b.translations.data(), a.translations.data(),
                            a.translations.size() * sizeof(Vector3d)) == 0);
    }();
    return one;
}

// The line `at` is on (1-based), counting LF, CRLF and lone CR as one line break each.
int lineAt(const std::string& text, size_t at) {
    int line = 1;
    for (size_t i = 0; i < at; ++i)
        if (text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')))
            ++line;
    return line;
}

// The start of the row of frame `frame` (0-based) in writeBvh() text (one row a line).
size_t rowStart(const std::string& text, int frame) {
    size_t at = text.find("Frame Time:");
    at = text.find('\n', at) + 1;
    for (int f = 0; f < frame; ++f)
        at = text.find('\n', at) + 1;
    return at;
}

}  // namespace

class ReadBvhTest : public QObject {
    Q_OBJECT

private slots:
    void corpusImports_data();
    void corpusImports();
    void corpusMatchesAssimp_data() { corpusImports_data(); }
    void corpusMatchesAssimp();
    void corpusFacts();

    void simpleFile();
    void channelOrders_data();
    void channelOrders();
    void interleavedPositions();
    void sixChannelsOnChild();
    void partialPositions();
    void namesWithColonsAndSpaces();
    void endSiteNames();
    void crlfTabsAndBlankLines();
    void scientificNotation();
    void numberForms();
    void numbersAsFromChars();
    void anglesAsLibraryTrig();
    void probe();

    void emptyFile();
    void noHierarchy();
    void noJoints();
    void missingJointName();
    void missingOpeningBrace();
    void missingClosingBrace();
    void unknownKeyword();
    void unknownChannel();
    void channelCountMismatch();
    void repeatedChannel();
    void repeatedJointName();
    void missingMotion();
    void missingFrames();
    void missingFrameTime();
    void zeroFrameTime();
    void negativeFrameTime();
    void frameTimeOutOfRange();
    void valuesBeyondRange();
    void tooManyFrames();
    void tooFewValuesOnRow();
    void tooManyValuesOnRow();
    void nonNumericValue();
    void nonFiniteValue();
    void fewerRowsThanDeclared();
    void moreRowsThanDeclared();
    void fileCutOffMidRow();
    void truncatedAnywhere();
    void missingFile();

    void threadedMatchesOneThread();
    void threadedLineBreaksAndBlankLines();
    void threadedErrorNamesItsLine();
    void threadedEarliestErrorWins();
    void threadedWarnings();
};

void ReadBvhTest::corpusImports_data() {
    QTest::addColumn<QString>("path");
    const QStringList files = QDir(bvhDir()).entryList({"*.bvh"}, QDir::Files, QDir::Name);
    QVERIFY2(files.size() >= 13, qPrintable("expected the 13 real BVH files in " + bvhDir()));
    for (const QString& file : files)
        QTest::newRow(qPrintable(file)) << QDir(bvhDir()).filePath(file);
}

void ReadBvhTest::corpusImports() {
    QFETCH(QString, path);
    const auto result = bvh::readBvhFile(path.toStdString());
    QVERIFY2(result, result ? "" : result.error().message.c_str());
    const anim::MotionClip& clip = result->clip;
    QCOMPARE(QString::fromStdString(clip.validate()), QString());
    QVERIFY(clip.frameCount() >= 2);
    QVERIFY(clip.joints.size() >= 3);
    QVERIFY(clip.framesPerSecond > 10.0 && clip.framesPerSecond < 200.0);
}

void ReadBvhTest::corpusMatchesAssimp() {
    QFETCH(QString, path);
    const auto result = bvh::readBvhFile(path.toStdString());
    QVERIFY(result);
    const anim::MotionClip& clip = result->clip;

    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path.toStdString(), 0);
    QVERIFY2(scene, importer.GetErrorString());
    // Frame 0, and a frame in the middle (Assimp reads only the declared number of frames).
    const unsigned middle = scene->mAnimations[0]->mChannels[0]->mNumRotationKeys / 2;
    QVERIFY(middle > 0);
    for (const unsigned frame : {0u, middle}) {
        const std::map<std::string, Vector3d> expected = assimpPositions(scene, frame);
        const std::vector<Vector3d> positions = anim::motionJointPositions(clip, frame);
        double worst = 0.0;
        std::string worstJoint;
        for (size_t j = 0; j < clip.joints.size(); ++j) {
            const anim::MotionJoint& joint = clip.joints[j];
            // Assimp names End Sites "EndSite_<parent>"; we name them "<parent>_End".
            const std::string assimpName =
                joint.endSite ? "EndSite_" + clip.joints[size_t(joint.parent)].name : joint.name;
            const auto found = expected.find(assimpName);
            QVERIFY2(found != expected.end(), assimpName.c_str());
            const double distance = (positions[j] - found->second).norm();
            if (distance > worst) {
                worst = distance;
                worstJoint = joint.name;
            }
        }
        QCOMPARE(expected.size(), clip.joints.size());
        // Absolute, in file units. Assimp computes in single precision: the largest difference
        // seen is 2.9e-5 (bandai, 450-unit rest offsets composed over 10 joints).
        qInfo("%s frame %u: largest distance %.3g at %s", qPrintable(QFileInfo(path).fileName()),
              frame, worst, worstJoint.c_str());
        QVERIFY2(worst < 1e-4, qPrintable(QString("frame %1: %2 is %3 from Assimp's position")
                                              .arg(frame)
                                              .arg(QString::fromStdString(worstJoint))
                                              .arg(worst)));
    }
}

void ReadBvhTest::corpusFacts() {
    auto read = [](const char* name) {
        auto result = bvh::readBvhFile((bvhDir() + "/" + name).toStdString());
        if (!result)
            qFatal("%s", result.error().message.c_str());
        return *std::move(result);
    };
    // Declares 3069 frames, has 3070 rows: all rows are used, with a warning.
    const plugins::MotionImport boxing = read("assimp_Boxing_Toes.bvh");
    QCOMPARE(boxing.clip.frameCount(), size_t(3070));
    QCOMPARE(boxing.warnings.size(), size_t(1));
    QVERIFY(
        QString::fromStdString(boxing.warnings[0]).contains("declares 3069 frames but has 3070"));
    QCOMPARE(boxing.clip.framesPerSecond, 100.0);

    // CRLF throughout.
    const plugins::MotionImport louise = read("matlab_louise.bvh");
    QCOMPARE(louise.clip.frameCount(), size_t(2998));
    QVERIFY(louise.warnings.empty());
    QCOMPARE(louise.clip.joints.size(), size_t(18 + 5));

    // CMU: 31 joints and 7 End Sites, 120 fps from ".0083333".
    const plugins::MotionImport cmu = read("assimp_01_01.bvh");
    QCOMPARE(cmu.clip.joints.size(), size_t(31 + 7));
    QCOMPARE(cmu.clip.frameCount(), size_t(2752));
    QVERIFY(std::abs(cmu.clip.framesPerSecond - 1.0 / 0.0083333) < 1e-9);
    int endSites = 0;
    for (const anim::MotionJoint& joint : cmu.clip.joints)
        endSites += joint.endSite;
    QCOMPARE(endSites, 7);

    // Z-up: the spine's offset is along +Z and is kept so.
    const plugins::MotionImport dab = read("ad_fair1_dab.bvh");
    QCOMPARE(dab.clip.joints[1].name, std::string("Spine"));
    QVERIFY((dab.clip.joints[1].offset - Vector3d(0.0, 1.15266, 1.729)).norm() < 1e-12);

    // 6 channels on every joint: the Hips' translation in frame 0 comes from its channels.
    const plugins::MotionImport kick = read("bandai1_kick_normal_001.bvh");
    QCOMPARE(kick.clip.joints[1].name, std::string("Hips"));
    QCOMPARE(kick.clip.joints.size(), size_t(22 + 5));
}

void ReadBvhTest::simpleFile() {
    const auto result = bvh::readBvh(kSimple);
    QVERIFY(result);
    const anim::MotionClip& clip = result->clip;
    QVERIFY(result->warnings.empty());
    QCOMPARE(clip.joints.size(), size_t(3));
    QCOMPARE(clip.joints[0].name, std::string("Hips"));
    QCOMPARE(clip.joints[1].name, std::string("Spine"));
    QCOMPARE(clip.joints[2].name, std::string("Spine_End"));
    QCOMPARE(clip.joints[0].parent, -1);
    QCOMPARE(clip.joints[1].parent, 0);
    QCOMPARE(clip.joints[2].parent, 1);
    QVERIFY(clip.joints[2].endSite && !clip.joints[1].endSite && !clip.joints[0].endSite);
    QCOMPARE(clip.joints[2].offset, Vector3d(0, 5, 0));
    QCOMPARE(clip.frameCount(), size_t(2));
    QCOMPARE(clip.framesPerSecond, 25.0);
    QCOMPARE(clip.translation(0, 0), Vector3d(1, 2, 3));
    QCOMPARE(clip.translation(1, 0), Vector3d(4, 5, 6));
    QCOMPARE(clip.translation(1, 1), Vector3d(0, 10, 0));
    QCOMPARE(clip.translation(1, 2), Vector3d(0, 5, 0));
    QVERIFY(rotationDistance(clip.rotation(0, 0),
                             about('Z', 10) * about('X', 20) * about('Y', 30)) < 1e-14);
    QVERIFY(rotationDistance(clip.rotation(1, 1),
                             about('Z', -40) * about('X', -50) * about('Y', -60)) < 1e-14);
    QVERIFY(rotationDistance(clip.rotation(1, 2), Quaterniond::Identity()) < 1e-15);

    // The End Site's world position, composed by hand.
    const Eigen::Matrix3d r0 =
        (about('Z', 10) * about('X', 20) * about('Y', 30)).toRotationMatrix();
    const Eigen::Matrix3d r1 =
        (about('Z', 40) * about('X', 50) * about('Y', 60)).toRotationMatrix();
    const Vector3d end = Vector3d(1, 2, 3) + r0 * (Vector3d(0, 10, 0) + r1 * Vector3d(0, 5, 0));
    QVERIFY((anim::motionJointPositions(clip, 0)[2] - end).norm() < 1e-12);
}

void ReadBvhTest::channelOrders_data() {
    QTest::addColumn<QString>("order");
    for (const char* order : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"})
        QTest::newRow(order) << QString(order);
}

void ReadBvhTest::channelOrders() {
    QFETCH(QString, order);
    const std::string o = order.toStdString();
    std::string channels;
    for (char axis : o)
        channels += std::string(" ") + axis + "rotation";
    std::string text =
        replaced(kSimple, "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3" + channels);
    text = replaced(text, "Zposition Zrotation Xrotation Yrotation", "Zposition" + channels);
    const auto result = bvh::readBvh(text);
    QVERIFY(result);
    const double first[3] = {10, 20, 30}, second[3] = {-40, -50, -60};
    const Quaterniond expectedRoot =
        about(o[0], first[0]) * about(o[1], first[1]) * about(o[2], first[2]);
    const Quaterniond expectedSpine =
        about(o[0], second[0]) * about(o[1], second[1]) * about(o[2], second[2]);
    QVERIFY(rotationDistance(result->clip.rotation(0, 0), expectedRoot) < 1e-14);
    QVERIFY(rotationDistance(result->clip.rotation(1, 1), expectedSpine) < 1e-14);
    // The orders give different rotations: the test would notice a wrong composition.
    QVERIFY(rotationDistance(expectedRoot, about(o[2], first[2]) * about(o[1], first[1]) *
                                               about(o[0], first[0])) > 0.01);
}

void ReadBvhTest::interleavedPositions() {
    const std::string text =
        replaced(kSimple, "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
                 "CHANNELS 6 Yrotation Zposition Xrotation Xposition Zrotation Yposition");
    const auto result = bvh::readBvh(text);
    QVERIFY(result);
    // Row "1 2 3 10 20 30": Yrot 1, Zpos 2, Xrot 3, Xpos 10, Zrot 20, Ypos 30.
    QCOMPARE(result->clip.translation(0, 0), Vector3d(10, 30, 2));
    QVERIFY(rotationDistance(result->clip.rotation(0, 0),
                             about('Y', 1) * about('X', 3) * about('Z', 20)) < 1e-14);
}

void ReadBvhTest::sixChannelsOnChild() {
    std::string text =
        replaced(kSimple, "CHANNELS 3 Zrotation Xrotation Yrotation",
                 "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation");
    text = replaced(text, "1 2 3 10 20 30 40 50 60\n", "1 2 3 10 20 30 7 8 9 40 50 60\n");
    text =
        replaced(text, "4 5 6 -10 -20 -30 -40 -50 -60\n", "4 5 6 -10 -20 -30 0 10 0 -40 -50 -60\n");
    const auto result = bvh::readBvh(text);
    QVERIFY2(result, result ? "" : result.error().message.c_str());
    const anim::MotionClip& clip = result->clip;
    // The position channels replace the offset (0 10 0) as the local translation.
    QCOMPARE(clip.translation(0, 1), Vector3d(7, 8, 9));
    QCOMPARE(clip.translation(1, 1), Vector3d(0, 10, 0));
    QCOMPARE(clip.joints[1].offset, Vector3d(0, 10, 0));
    QVERIFY(rotationDistance(clip.rotation(0, 1),
                             about('Z', 40) * about('X', 50) * about('Y', 60)) < 1e-14);
}

void ReadBvhTest::partialPositions() {
    std::string text = replaced(kSimple, "CHANNELS 3 Zrotation Xrotation Yrotation",
                                "CHANNELS 4 Yposition Zrotation Xrotation Yrotation");
    text = replaced(text, "1 2 3 10 20 30 40 50 60\n", "1 2 3 10 20 30 77 40 50 60\n");
    text = replaced(text, "4 5 6 -10 -20 -30 -40 -50 -60\n", "4 5 6 -10 -20 -30 0 -40 -50 -60\n");
    const auto result = bvh::readBvh(text);
    QVERIFY(result);
    QCOMPARE(result->clip.translation(0, 1), Vector3d(0, 77, 0));
    QCOMPARE(result->warnings.size(), size_t(1));
    QVERIFY(QString::fromStdString(result->warnings[0]).startsWith("line 6: joint \"Spine\""));
}

void ReadBvhTest::namesWithColonsAndSpaces() {
    std::string text = replaced(kSimple, "ROOT Hips", "ROOT mixamorig:Hips");
    text = replaced(text, "JOINT Spine", "JOINT\tLeft Upper Arm  ");
    const auto result = bvh::readBvh(text);
    QVERIFY(result);
    QCOMPARE(result->clip.joints[0].name, std::string("mixamorig:Hips"));
    QCOMPARE(result->clip.joints[1].name, std::string("Left Upper Arm"));
    QCOMPARE(result->clip.joints[2].name, std::string("Left Upper Arm_End"));
    // A brace on the name's line is not part of the name.
    const auto braced = bvh::readBvh(replaced(kSimple, "JOINT Spine\n  {", "JOINT Spine {"));
    QVERIFY(braced);
    QCOMPARE(braced->clip.joints[1].name, std::string("Spine"));
}

void ReadBvhTest::endSiteNames() {
    // Two End Sites under one joint, and a joint already named like an End Site.
    std::string text =
        replaced(kSimple, "      OFFSET 0 5 0\n    }\n",
                 "      OFFSET 0 5 0\n    }\n    End Site\n    {\n      OFFSET 1 0 0\n    }\n");
    const auto result = bvh::readBvh(text);
    QVERIFY(result);
    QCOMPARE(result->clip.joints.size(), size_t(4));
    QCOMPARE(result->clip.joints[2].name, std::string("Spine_End"));
    QCOMPARE(result->clip.joints[3].name, std::string("Spine_End2"));
    QCOMPARE(QString::fromStdString(result->clip.validate()), QString());
}

void ReadBvhTest::crlfTabsAndBlankLines() {
    std::string text;
    int line = 0;
    for (char c : kSimple) {
        if (c == ' ')
            text += "\t ";
        else if (c == '\n')
            text += (++line % 3 == 0) ? "\r\n\r\n" : (line % 3 == 1 ? "\r\n" : "\n  \t\n");
        else
            text += c;
    }
    const auto crlf = bvh::readBvh(text);
    QVERIFY2(crlf, crlf ? "" : crlf.error().message.c_str());
    const auto plain = bvh::readBvh(kSimple);
    QCOMPARE(crlf->clip.joints.size(), plain->clip.joints.size());
    QCOMPARE(crlf->clip.frameCount(), plain->clip.frameCount());
    for (size_t i = 0; i < plain->clip.rotations.size(); ++i) {
        QCOMPARE(crlf->clip.rotations[i].coeffs(), plain->clip.rotations[i].coeffs());
        QCOMPARE(crlf->clip.translations[i], plain->clip.translations[i]);
    }
    QVERIFY(crlf->warnings.empty());
    // A byte order mark is not part of the first keyword.
    const auto bom = bvh::readBvh("\xEF\xBB\xBF" + kSimple);
    QVERIFY2(bom, bom ? "" : bom.error().message.c_str());
    QCOMPARE(bom->clip.joints.size(), size_t(3));
    // Old Mac line ends (CR only) count lines too: an error names the right line.
    std::string cr = replaced(kSimple, "Yrotation\n  JOINT", "Wrotation\n  JOINT");
    std::replace(cr.begin(), cr.end(), '\n', '\r');
    expectParseError(cr, 5, "unknown channel \"Wrotation\"");
    // ... in the motion rows too, with blank lines between them.
    std::string crRows = replaced(kSimple, "-10 -20", "-10 x20");
    crRows = replaced(crRows, "Frame Time: 0.04\n", "Frame Time: 0.04\n\n \n");
    std::replace(crRows.begin(), crRows.end(), '\n', '\r');
    expectParseError(crRows, 22, "expected a number, found \"x20\"");
    std::string mixed = replaced(kSimple, "-10 -20", "-10 x20");
    mixed = replaced(mixed, "Frame Time: 0.04\n", "Frame Time: 0.04\r\n\r\r\n\t\n");
    mixed = replaced(mixed, "40 50 60\n", "40 50 60\r");
    expectParseError(mixed, 23, "expected a number, found \"x20\"");
}

void ReadBvhTest::scientificNotation() {
    const std::string text = replaced(kSimple, "1 2 3 10 20 30 40 50 60",
                                      "1e0 2.5E+1 -3e-2 1.87007e-05 20 30 4E1 50 6e1");
    const auto result = bvh::readBvh(text);
    QVERIFY(result);
    QCOMPARE(result->clip.translation(0, 0), Vector3d(1.0, 25.0, -0.03));
    QVERIFY(rotationDistance(result->clip.rotation(0, 0),
                             about('Z', 1.87007e-05) * about('X', 20) * about('Y', 30)) < 1e-15);
    QVERIFY(rotationDistance(result->clip.rotation(0, 1),
                             about('Z', 40) * about('X', 50) * about('Y', 60)) < 1e-14);
}

void ReadBvhTest::numberForms() {
    const std::string text =
        replaced(kSimple, "1 2 3 10 20 30 40 50 60", ".5 -.25 +3 -0 0.000 30 40 50 60");
    const auto result = bvh::readBvh(replaced(text, "Frame Time: 0.04", "Frame Time:\t.04"));
    QVERIFY2(result, result ? "" : result.error().message.c_str());
    QCOMPARE(result->clip.translation(0, 0), Vector3d(0.5, -0.25, 3.0));
    QCOMPARE(result->clip.framesPerSecond, 25.0);
}

void ReadBvhTest::numbersAsFromChars() {
    // The reader's decimal shortcut must give exactly the double std::from_chars gives.
    std::mt19937_64 random(11);
    std::string text =
        "HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition "
        "Zposition\n}\nMOTION\nFrames: 3000\nFrame Time: 0.01\n";
    std::vector<std::string> numbers;
    for (int i = 0; i < 9000; ++i) {
        const int kind = int(random() % 4);
        const int decimals = int(random() % 25);
        std::string digits = std::to_string(random() >> (random() % 64));
        if (kind == 0)
            digits = digits.substr(0, size_t(1 + random() % 8));  // short, like mocap values
        if (decimals > 0 && size_t(decimals) < digits.size())
            digits.insert(digits.size() - size_t(decimals), ".");
        else if (kind == 1)
            digits.insert(0, "0." + std::string(size_t(decimals), '0'));
        if (kind == 3 && i % 7 == 0)
            digits += "e-" + std::to_string(random() % 30);
        // Within the reader's bound of ±10^7: the digits after a leading "0." instead.
        double magnitude = 0.0;
        std::from_chars(digits.data(), digits.data() + digits.size(), magnitude);
        if (magnitude > 1e7) {
            digits.erase(std::remove(digits.begin(), digits.end(), '.'), digits.end());
            digits.insert(0, "0.");
        }
        if (kind == 2)
            digits.insert(0, 1, '-');
        numbers.push_back(digits);
        text += digits + ((i % 3 == 2) ? "\n" : " ");
    }
    const auto result = bvh::readBvh(text);
    QVERIFY2(result, result ? "" : result.error().message.c_str());
    QCOMPARE(result->clip.frameCount(), size_t(3000));
    for (size_t i = 0; i < numbers.size(); ++i) {
        double expected = 0.0;
        std::from_chars(numbers[i].data(), numbers[i].data() + numbers[i].size(), expected);
        const double actual = result->clip.translation(i / 3, 0)[int(i % 3)];
        QVERIFY2(std::bit_cast<uint64_t>(actual) == std::bit_cast<uint64_t>(expected),
                 qPrintable(QString::fromStdString(numbers[i])));
    }
}

void ReadBvhTest::anglesAsLibraryTrig() {
    // One Zrotation channel: the quaternion is (cos h, 0, 0, sin h) for half the angle h.
    std::mt19937_64 random(12);
    std::uniform_real_distribution<double> degrees(-400.0, 400.0);
    std::string text =
        "HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n}\nMOTION\n"
        "Frames: 4000\nFrame Time: 0.01\n";
    std::vector<double> angles;
    for (int i = 0; i < 4000; ++i) {
        // Mostly within ±180° (the polynomial), many near ±90° and ±180° (the ends of its
        // ranges), some beyond (the library).
        const double near =
            (i % 4 == 0 ? 90.0 : 180.0) * (i % 8 < 4 ? 1 : -1) + degrees(random) / 400.0;
        angles.push_back(i < 2000 ? degrees(random) / 2.2 : i < 3000 ? near : degrees(random));
        char buffer[64];
        text.append(buffer, std::to_chars(buffer, buffer + 64, angles.back()).ptr);
        text += '\n';
    }
    const auto result = bvh::readBvh(text);
    QVERIFY(result);
    double worst = 0.0;
    for (size_t f = 0; f < angles.size(); ++f) {
        const double half = angles[f] * std::numbers::pi / 360.0;
        const Quaterniond& q = result->clip.rotation(f, 0);
        worst =
            std::max({worst, std::abs(q.w() - std::cos(half)), std::abs(q.z() - std::sin(half))});
        QCOMPARE(q.x(), 0.0);
    }
    qInfo("largest difference from std::cos / std::sin: %.3g", worst);
    QVERIFY2(worst < 5e-16, qPrintable(QString::number(worst)));
}

void ReadBvhTest::probe() {
    QVERIFY(bvh::looksLikeBvh(kSimple));
    QVERIFY(bvh::looksLikeBvh("\xEF\xBB\xBF\r\n  HIERARCHY\r\nROOT"));
    QVERIFY(!bvh::looksLikeBvh(""));
    QVERIFY(!bvh::looksLikeBvh("glTF"));
    QVERIFY(!bvh::looksLikeBvh("ROOT Hips"));
}

void ReadBvhTest::emptyFile() {
    for (const char* text : {"", " \n\t\r\n"}) {
        const auto result = bvh::readBvh(text);
        QVERIFY(!result);
        QCOMPARE(result.error().code, ErrorCode::ParseError);
        QVERIFY(QString::fromStdString(result.error().message).contains("empty"));
    }
}

void ReadBvhTest::noHierarchy() {
    expectParseError(kSimple.substr(kSimple.find("ROOT")), 1, "expected HIERARCHY");
    expectParseError("\n\nskeleton\n", 3, "expected HIERARCHY");
}

void ReadBvhTest::noJoints() {
    expectParseError("HIERARCHY\nMOTION\nFrames: 0\nFrame Time: 0.1\n", 2,
                     "expected ROOT after HIERARCHY, found \"MOTION\"");
    expectParseError("HIERARCHY\n", 1, "expected ROOT after HIERARCHY, found the end of the file");
}

void ReadBvhTest::missingJointName() {
    expectParseError(replaced(kSimple, "JOINT Spine", "JOINT"), 6,
                     "expected a joint name after JOINT");
}

void ReadBvhTest::missingOpeningBrace() {
    expectParseError(replaced(kSimple, "ROOT Hips\n{\n", "ROOT Hips\n"), 3,
                     "expected '{' after joint name \"Hips\"");
    expectParseError(replaced(kSimple, "    End Site\n    {\n", "    End Site\n"), 11,
                     "expected '{' after End Site");
}

void ReadBvhTest::missingClosingBrace() {
    // Without the root's '}', MOTION is read as a keyword inside the root.
    expectParseError(
        replaced(kSimple, "  }\n}\nMOTION", "  }\nMOTION"), 15,
        "expected OFFSET, CHANNELS, JOINT, End Site or '}' in \"Hips\", found \"MOTION\"");
    expectParseError(
        kSimple.substr(0, kSimple.find("  }\n}\n")), 13,
        "the file ends inside the hierarchy: expected '}' closing \"Spine\" (opened on line 6)");
}

void ReadBvhTest::unknownKeyword() {
    expectParseError(replaced(kSimple, "    OFFSET 0 10 0", "    OFFSETS 0 10 0"), 8,
                     "found \"OFFSETS\"");
    expectParseError(replaced(kSimple, "    OFFSET 0 10 0", "    OFFSET 0 ten 0"), 8,
                     "expected 3 numbers after OFFSET, found \"ten\"");
}

void ReadBvhTest::unknownChannel() {
    expectParseError(
        replaced(kSimple, "3 Zrotation Xrotation Yrotation", "3 Zrotation Xrotation Wrotation"), 9,
        "unknown channel \"Wrotation\"");
}

void ReadBvhTest::channelCountMismatch() {
    expectParseError(replaced(kSimple, "CHANNELS 3 Zrotation", "CHANNELS 4 Zrotation"), 9,
                     "CHANNELS declares 4 channels but lists 3");
    expectParseError(replaced(kSimple, "CHANNELS 3 Zrotation", "CHANNELS 2 Zrotation"), 9,
                     "CHANNELS declares 2 channels but lists more");
    expectParseError(replaced(kSimple, "CHANNELS 3 Zrotation", "CHANNELS three Zrotation"), 9,
                     "expected a channel count");
}

void ReadBvhTest::repeatedChannel() {
    expectParseError(
        replaced(kSimple, "3 Zrotation Xrotation Yrotation", "3 Zrotation Xrotation Zrotation"), 9,
        "channel \"Zrotation\" is listed twice");
}

void ReadBvhTest::repeatedJointName() {
    expectParseError(replaced(kSimple, "JOINT Spine", "JOINT Hips"), 6,
                     "joint name \"Hips\" is used twice");
}

void ReadBvhTest::missingMotion() {
    expectParseError(kSimple.substr(0, kSimple.find("MOTION")), 15, "missing MOTION");
    expectParseError(replaced(kSimple, "MOTION", "MOVEMENT"), 16,
                     "expected MOTION after the hierarchy, found \"MOVEMENT\"");
}

void ReadBvhTest::missingFrames() {
    expectParseError(replaced(kSimple, "Frames: 2", "Frame: 2"), 17, "expected \"Frames:\"");
    expectParseError(replaced(kSimple, "Frames: 2", "Frames: many"), 17, "expected a frame count");
    expectParseError(replaced(kSimple, "Frames: 2", "Frames: -2"), 17, "expected a frame count");
}

void ReadBvhTest::missingFrameTime() {
    expectParseError(replaced(kSimple, "Frame Time: 0.04\n", ""), 18, "expected \"Frame Time:\"");
    expectParseError(replaced(kSimple, "Frame Time: 0.04", "Frame Time: fast"), 18,
                     "expected a number of seconds");
}

void ReadBvhTest::zeroFrameTime() {
    expectParseError(replaced(kSimple, "Frame Time: 0.04", "Frame Time: 0"), 18,
                     "Frame Time must be from 0.001 to 1 second");
    expectParseError(replaced(kSimple, "Frame Time: 0.04", "Frame Time: 0.0000"), 18,
                     "Frame Time must be from 0.001 to 1 second");
}

void ReadBvhTest::negativeFrameTime() {
    expectParseError(replaced(kSimple, "Frame Time: 0.04", "Frame Time: -0.04"), 18,
                     "Frame Time must be from 0.001 to 1 second");
}

// A finite but absurd frame time gave an infinite length and NaN keys; a tiny one more frames
// a second than a clip plays.
void ReadBvhTest::frameTimeOutOfRange() {
    for (const char* time : {"1e308", "1e300", "2", "0.0005", "1e-300"})
        expectParseError(replaced(kSimple, "Frame Time: 0.04", std::string("Frame Time: ") + time),
                         18, "Frame Time must be from 0.001 to 1 second");
    for (const char* time : {"1", "0.001"})
        QVERIFY(bvh::readBvh(
            replaced(kSimple, "Frame Time: 0.04", std::string("Frame Time: ") + time)));
}

// A finite but absurd offset (1e200) overflowed a norm to inf, and the chain finder's costs to
// NaN: retargeting crashed. Offsets and motion values are held within ±10^7.
void ReadBvhTest::valuesBeyondRange() {
    const std::string offset = replaced(kSimple, "OFFSET 0 10 0", "OFFSET 0 1e200 0");
    QVERIFY(offset != kSimple);
    expectParseError(offset, 8, "is beyond ±10^7 file units");
    expectParseError(replaced(kSimple, "OFFSET 0 10 0", "OFFSET 0 -10000001 0"), 8,
                     "is beyond ±10^7 file units");
    QVERIFY(bvh::readBvh(replaced(kSimple, "OFFSET 0 10 0", "OFFSET 0 -10000000 0")));
    expectParseError(replaced(kSimple, "4 5 6 -10 -20", "4 5 6 -10 1e308"), 20,
                     "value 5 is beyond ±10^7");
    expectParseError(replaced(kSimple, "4 5 6 -10 -20", "1e300 5 6 -10 -20"), 20,
                     "value 1 is beyond ±10^7");
}

// More rows than a clip has frames are refused before they are read, on one thread or several,
// with the same message.
void ReadBvhTest::tooManyFrames() {
    std::string text =
        "HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n}\nMOTION\n"
        "Frames: 500001\nFrame Time: 0.01\n";
    text.reserve(text.size() + 1'000'002);
    for (int i = 0; i < 500'001; ++i)
        text += "0\n";
    const auto refused = readBothWays(text);
    QVERIFY(!refused);
    QCOMPARE(refused.error().code, ErrorCode::ParseError);
    QVERIFY2(QString::fromStdString(refused.error().message)
                 .contains("line 8: the motion has 500001 rows: a clip has at most 500 000"),
             refused.error().message.c_str());
    text.resize(text.size() - 2);  // 500 000 rows: read
    const auto read = bvh::readBvh(text);
    QVERIFY2(read, read ? "" : read.error().message.c_str());
    QCOMPARE(read->clip.frameCount(), size_t(500'000));
}

void ReadBvhTest::tooFewValuesOnRow() {
    expectParseError(replaced(kSimple, "1 2 3 10 20 30 40 50 60", "1 2 3 10 20 30 40 50"), 19,
                     "expected 9 values, found 8");
    // A short last row that ends with a line break is an error too (only a cut-off file is let
    // through).
    expectParseError(replaced(kSimple, "-40 -50 -60\n", "-40 -50\n"), 20,
                     "expected 9 values, found 8");
}

void ReadBvhTest::tooManyValuesOnRow() {
    expectParseError(replaced(kSimple, "1 2 3 10 20 30 40 50 60", "1 2 3 10 20 30 40 50 60 70"), 19,
                     "expected 9 values, found 10");
}

void ReadBvhTest::nonNumericValue() {
    expectParseError(replaced(kSimple, "4 5 6 -10 -20", "4 5 6 -10 abc"), 20,
                     "expected a number, found \"abc\" (value 5 of 9)");
    expectParseError(replaced(kSimple, "4 5 6 -10 -20", "4 5 6 -10 -20x"), 20,
                     "expected a number, found \"-20x\"");
    expectParseError(replaced(kSimple, "4 5 6 -10 -20", "4 5 6 -10 1,5"), 20,
                     "expected a number, found \"1,5\"");
}

void ReadBvhTest::nonFiniteValue() {
    expectParseError(replaced(kSimple, "4 5 6 -10 -20", "4 5 6 -10 nan"), 20,
                     "value 5 is not a finite number");
    expectParseError(replaced(kSimple, "4 5 6 -10 -20", "4 5 6 -10 1e999"), 20,
                     "expected a number, found \"1e999\"");
}

void ReadBvhTest::fewerRowsThanDeclared() {
    const auto result = bvh::readBvh(replaced(kSimple, "Frames: 2", "Frames: 5"));
    QVERIFY(result);
    QCOMPARE(result->clip.frameCount(), size_t(2));
    QCOMPARE(result->warnings.size(), size_t(1));
    QCOMPARE(QString::fromStdString(result->warnings[0]),
             QString("line 17: the file declares 5 frames but has 2; the 2 present are used"));
}

void ReadBvhTest::moreRowsThanDeclared() {
    const auto result = bvh::readBvh(replaced(kSimple, "Frames: 2", "Frames: 1"));
    QVERIFY(result);
    QCOMPARE(result->clip.frameCount(), size_t(2));
    QCOMPARE(result->warnings.size(), size_t(1));
    QVERIFY(QString::fromStdString(result->warnings[0]).contains("declares 1 frames but has 2"));
}

void ReadBvhTest::fileCutOffMidRow() {
    // Cut inside the last row, no line break after it: the partial frame is dropped.
    const std::string cut = kSimple.substr(0, kSimple.find("-30 -40"));
    const auto result = bvh::readBvh(cut);
    QVERIFY(result);
    QCOMPARE(result->clip.frameCount(), size_t(1));
    QCOMPARE(result->warnings.size(), size_t(2));
    QCOMPARE(QString::fromStdString(result->warnings[0]),
             QString("line 20: the file ends in the middle of frame 2 (5 of 9 values); that frame "
                     "was dropped"));
    QVERIFY(QString::fromStdString(result->warnings[1]).contains("declares 2 frames but has 1"));
    QCOMPARE(QString::fromStdString(result->clip.validate()), QString());
}

void ReadBvhTest::truncatedAnywhere() {
    // Every prefix of a real file either loads (a valid clip) or fails with a parse error.
    QFile file(bvhDir() + "/bvhanim_test_mocapbank.bvh");
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.read(6000);
    int accepted = 0, rejected = 0;
    for (qsizetype length = 0; length < bytes.size(); ++length) {
        const auto result = bvh::readBvh(std::string_view(bytes.constData(), size_t(length)));
        if (result) {
            ++accepted;
            QCOMPARE(QString::fromStdString(result->clip.validate()), QString());
            QVERIFY(!result->warnings.empty());  // fewer frames than declared, at least
        } else {
            ++rejected;
            QCOMPARE(result.error().code, ErrorCode::ParseError);
            QVERIFY(!result.error().message.empty());
        }
    }
    QVERIFY(accepted > 0 && rejected > 0);
}

void ReadBvhTest::missingFile() {
    const auto result = bvh::readBvhFile("/nonexistent/walk.bvh");
    QVERIFY(!result);
    QCOMPARE(result.error().code, ErrorCode::FileNotFound);
    QVERIFY(QString::fromStdString(result.error().message).startsWith("walk.bvh: "));
}

void ReadBvhTest::threadedMatchesOneThread() {
    const std::string text = bigBvhText(3000);
    QVERIFY(text.size() > (size_t(1) << 20));
    const auto one = readBothWays(text);
    QVERIFY(one);
    QCOMPARE(one->clip.frameCount(), size_t(3000));
    QVERIFY(one->warnings.empty());
    // The defaults (several threads on a machine that has them) give the same clip too.
    const auto defaults = bvh::readBvh(text);
    QVERIFY(defaults);
    QVERIFY(std::memcmp(defaults->clip.rotations.data(), one->clip.rotations.data(),
                        one->clip.rotations.size() * sizeof(Quaterniond)) == 0);
    // Each piece is at least 16 KiB: a file much smaller than that is read on one thread, the
    // same way.
    QVERIFY(readBothWays(kSimple));
}

void ReadBvhTest::threadedLineBreaksAndBlankLines() {
    // CRLF, lone CR, and blank lines (also of blanks only) between rows, wherever the pieces
    // are cut; an error afterwards still names its line.
    const std::string text = bigBvhText(1500);
    const size_t motion = rowStart(text, 0);
    for (const std::string lineBreak : {"\r\n", "\r"}) {
        std::string converted = text.substr(0, motion);
        int row = 0;
        for (size_t at = motion; at < text.size();) {
            const size_t next = text.find('\n', at);
            QVERIFY(next != std::string::npos);  // writeBvh() ends every row with a line break
            converted.append(text, at, next - at).append(lineBreak);
            if (++row % 97 == 0)
                converted.append(" \t").append(lineBreak).append(lineBreak);
            at = next + 1;
        }
        const auto one = readBothWays(converted);
        QVERIFY(one);
        QCOMPARE(one->clip.frameCount(), size_t(1500));
        const size_t bad =
            converted.rfind(lineBreak + "-", converted.size() - 5000) + lineBreak.size();
        std::string broken = converted;
        broken.insert(bad, "x");
        const auto failed = readBothWays(broken);
        QVERIFY(!failed);
        QVERIFY2(QString::fromStdString(failed.error().message)
                     .startsWith(QStringLiteral("line %1: expected a number, found \"x-")
                                     .arg(lineAt(broken, bad))),
                 qPrintable(QString::fromStdString(failed.error().message)));
    }
}

void ReadBvhTest::threadedErrorNamesItsLine() {
    // A row with a value missing near the end: in the last pieces of the threaded reader.
    std::string text = bigBvhText(3000);
    const size_t row = rowStart(text, 2950);
    const size_t space = text.find(' ', row);
    text.erase(row, space + 1 - row);  // drops the row's first value
    const int line = lineAt(text, row);
    QVERIFY(line > 2950);
    const auto result = readBothWays(text);
    QVERIFY(!result);
    QCOMPARE(QString::fromStdString(result.error().message),
             QStringLiteral("line %1: expected 93 values, found 92").arg(line));
}

void ReadBvhTest::threadedEarliestErrorWins() {
    // Errors in an early, a middle and a late piece: the earliest is the one reported.
    std::string text = bigBvhText(3000);
    text.insert(rowStart(text, 2900), "nan ");  // a value too many, late
    text.insert(rowStart(text, 1700), "abc ");  // not a number, in the middle
    const size_t early = rowStart(text, 200);
    text.insert(early, "inf ");  // not finite, early
    const auto result = readBothWays(text);
    QVERIFY(!result);
    QCOMPARE(QString::fromStdString(result.error().message),
             QStringLiteral("line %1: value 1 is not a finite number").arg(lineAt(text, early)));
}

void ReadBvhTest::threadedWarnings() {
    const std::string text = bigBvhText(3000);
    const size_t framesAt = text.find("Frames: 3000");
    QVERIFY(framesAt != std::string::npos);
    const int framesLine = lineAt(text, framesAt);
    // A declared count that differs from the rows present.
    {
        const auto result = readBothWays(replaced(text, "Frames: 3000", "Frames: 3100"));
        QVERIFY(result);
        QCOMPARE(result->clip.frameCount(), size_t(3000));
        QCOMPARE(result->warnings.size(), size_t(1));
        QCOMPARE(QString::fromStdString(result->warnings[0]),
                 QStringLiteral("line %1: the file declares 3100 frames but has 3000; the 3000 "
                                "present are used")
                     .arg(framesLine));
    }
    // A file cut off in its last row: that frame is dropped, then the count differs.
    {
        const size_t last = rowStart(text, 2999);
        const std::string cut = text.substr(0, last + 40);
        const auto result = readBothWays(cut);
        QVERIFY(result);
        QCOMPARE(result->clip.frameCount(), size_t(2999));
        QCOMPARE(result->warnings.size(), size_t(2));
        QVERIFY2(QString::fromStdString(result->warnings[0])
                     .startsWith(QStringLiteral("line %1: the file ends in the middle of frame "
                                                "3000 (")
                                     .arg(lineAt(cut, last))),
                 qPrintable(QString::fromStdString(result->warnings[0])));
        QVERIFY(QString::fromStdString(result->warnings[1])
                    .contains("declares 3000 frames but has 2999"));
    }
    // The last row complete but without a line break: read.
    {
        const std::string unterminated = text.substr(0, text.size() - 1);
        const auto result = readBothWays(unterminated);
        QVERIFY(result);
        QCOMPARE(result->clip.frameCount(), size_t(3000));
        QVERIFY(result->warnings.empty());
    }
}

QTEST_APPLESS_MAIN(ReadBvhTest)
#include "tst_read_bvh.moc"
