#include <functional>

#include <QSignalSpy>
#include <QTest>

#include "document_fingerprint.h"
#include "figure_strokes.h"
#include "inkrig/document/document.h"
#include "inkrig/document/project_file.h"
#include "inkrig/rig/make_demo_motion.h"
#include "synthetic_shapes.h"

using namespace inkrig;
using document::Change;
using document::Changes;
using document::Document;
using document::DocumentState;
using geometry::Vec2;

namespace {

// A document holding the figure, every stroke added by a command.
void drawFigure(Document& doc) {
    for (const auto& stroke : test::figureStrokes())
        if (auto added = doc.addStroke(stroke); !added)
            qFatal("figure stroke: %s", added.error().message.c_str());
}

bool sameParts(const DocumentState& a, const DocumentState& b) {
    return a.strokes == b.strokes && a.inflation == b.inflation && a.rigParams == b.rigParams &&
           a.jointEdits == b.jointEdits && a.pieceEdits == b.pieceEdits && a.model == b.model &&
           a.rigs == b.rigs && a.poses == b.poses && a.animation == b.animation &&
           a.stale == b.stale;
}

// A stroke's id dropped: the step checks only need to know whether it worked.
Result<void> done(const Result<document::StrokeId>& result) {
    if (!result)
        return std::unexpected(result.error());
    return {};
}

QString message(const Result<void>& result) {
    return result ? QString() : QString::fromStdString(result.error().message);
}

// Runs `edit`, which must push exactly one undo step named `text` and change the state; then
// undo must give back the state before it, and redo the state after it: the same parts (so
// nothing was recomputed) and the same fingerprint.
void checkStep(Document& doc, const std::function<Result<void>()>& edit, const QString& text) {
    const DocumentState before = doc.state();
    const QByteArray beforePrint = test::fingerprint(before);
    const int steps = doc.undoStack().count();
    const auto result = edit();
    QVERIFY2(result, qPrintable(message(result)));
    QCOMPARE(doc.undoStack().count(), steps + 1);
    QCOMPARE(doc.undoStack().undoText(), text);
    const DocumentState after = doc.state();
    const QByteArray afterPrint = test::fingerprint(after);
    QVERIFY(afterPrint != beforePrint);

    doc.undoStack().undo();
    QVERIFY(sameParts(doc.state(), before));
    QCOMPARE(test::fingerprint(doc.state()), beforePrint);
    doc.undoStack().redo();
    QVERIFY(sameParts(doc.state(), after));
    QCOMPARE(test::fingerprint(doc.state()), afterPrint);
}

#define CHECK_STEP(doc, edit, text)     \
    do {                                \
        checkStep(doc, edit, text);     \
        if (QTest::currentTestFailed()) \
            return;                     \
    } while (false)

// The first joint of shape 0 that is not the root, with at least `minChildren` children.
int limbJoint(const Document& doc) {
    const auto& joints = doc.rigs()[0].skeleton.joints;
    for (int j = 1; j < static_cast<int>(joints.size()); ++j)
        if (joints[j].parent == 0)
            return j;
    return -1;
}

Vec2 at(const Document& doc, int joint) {
    return doc.rigs()[0].skeleton.joints[joint].position.head<2>();
}

// A point on shape 0's axis half way between a joint and its parent, away from other joints.
Vec2 midBone(const Document& doc, int joint) {
    const auto& skeleton = doc.rigs()[0].skeleton;
    for (const auto& bone : skeleton.bones)
        if (bone.joint == joint && bone.nodes.size() > 6)
            return bone.frames[bone.frames.size() / 2].position.head<2>();
    return at(doc, joint);
}

}  // namespace

class DocumentCommandsTest : public QObject {
    Q_OBJECT

private slots:
    void addStroke() {
        Document doc;
        drawFigure(doc);
        CHECK_STEP(
            doc, [&] { return done(doc.addStroke(test::tailStroke())); }, "Add Stroke");
        QCOMPARE(doc.strokes().size(), size_t(7));
        QCOMPARE(doc.strokes().back().id, document::StrokeId(7));
    }

    void eraseStroke() {
        Document doc;
        drawFigure(doc);
        const auto id = doc.strokes()[2].id;
        CHECK_STEP(
            doc, [&] { return doc.eraseStroke(id); }, "Erase Stroke");
        QCOMPARE(doc.strokes().size(), size_t(5));
        QVERIFY(std::ranges::find(doc.strokes(), id, &document::Stroke::id) == doc.strokes().end());
    }

    void eraseTheLastStrokeLeavesAnEmptyDocument() {
        Document doc;
        QVERIFY(doc.addStroke(test::circle(50)));
        CHECK_STEP(
            doc, [&] { return doc.eraseStroke(doc.strokes()[0].id); }, "Erase Stroke");
        QVERIFY(doc.model().shapes.empty());
        QVERIFY(doc.rigs().empty());
    }

    void editStrokeMergesOneDrag() {
        Document doc;
        drawFigure(doc);
        const auto id = doc.strokes()[1].id;
        CHECK_STEP(
            doc, [&] { return doc.editStroke(id, test::circle(36, 80, Vec2(0, 108))); },
            "Edit Stroke");
        const int steps = doc.undoStack().count();
        const document::DragId drag = doc.beginDrag();
        for (int k = 1; k <= 5; ++k)
            QVERIFY(doc.editStroke(id, test::circle(36 + k, 80, Vec2(0, 108 + k)), drag));
        QCOMPARE(doc.undoStack().count(), steps + 1);
        doc.undoStack().undo();
        QCOMPARE(doc.strokes()[1].outline.points, test::circle(36, 80, Vec2(0, 108)).points);
    }

    void setInflationParams() {
        Document doc;
        drawFigure(doc);
        geometry::InflationParams params = doc.inflationParams();
        params.amount = 0.5;
        CHECK_STEP(
            doc, [&] { return doc.setInflationParams(params); }, "Change Inflation");
        QCOMPARE(doc.inflationParams().amount, 0.5);
        // The same values again change nothing and push nothing.
        const int steps = doc.undoStack().count();
        QVERIFY(doc.setInflationParams(params));
        QCOMPARE(doc.undoStack().count(), steps);
    }

    void rebuildSurfaceWithLiveUpdateOff() {
        Document doc;
        drawFigure(doc);
        doc.setLiveUpdate(false);
        const auto model = doc.state().model;
        QVERIFY(doc.addStroke(test::tailStroke()));
        QCOMPARE(doc.staleStage(), document::Stage::Surface);
        QCOMPARE(doc.state().model, model);  // the old surface stays on view
        // Joint edits wait for the rebuild.
        QCOMPARE(doc.addJoint(Vec2(0, 0)).error().code, ErrorCode::InvalidEdit);
        CHECK_STEP(
            doc, [&] { return doc.rebuildSurface(); }, "Rebuild Surface");
        QCOMPARE(doc.staleStage(), document::Stage::Current);
        // Nothing stale: nothing to do, nothing pushed.
        const int steps = doc.undoStack().count();
        QVERIFY(doc.rebuildSurface());
        QCOMPARE(doc.undoStack().count(), steps);

        // The result equals a live rebuild of the same strokes.
        Document live;
        drawFigure(live);
        QVERIFY(live.addStroke(test::tailStroke()));
        QCOMPARE(test::fingerprint(doc.state()), test::fingerprint(live.state()));
    }

    void computeSkeletonDiscardsJointEdits() {
        Document doc;
        drawFigure(doc);
        const int limb = limbJoint(doc);
        QVERIFY(limb > 0);
        QVERIFY(doc.removeJoint(0, limb));
        QCOMPARE(doc.jointEdits().size(), size_t(1));
        CHECK_STEP(
            doc, [&] { return doc.computeSkeleton(); }, "Compute Skeleton");
        QVERIFY(doc.jointEdits().empty());
    }

    void addJoint() {
        Document doc;
        drawFigure(doc);
        const int limb = limbJoint(doc);
        const Vec2 place = midBone(doc, limb);
        const size_t joints = doc.rigs()[0].skeleton.joints.size();
        CHECK_STEP(
            doc, [&] { return doc.addJoint(place); }, "Add Joint");
        const auto& skeleton = doc.rigs()[0].skeleton;
        QCOMPARE(skeleton.joints.size(), joints + 1);
        const int added = rig::jointNear(doc.model().shapes[0], skeleton, place);
        QVERIFY(added >= 0);
        QCOMPARE(skeleton.joints[added].origin, rig::JointOrigin::Manual);
    }

    void removeJoint() {
        Document doc;
        drawFigure(doc);
        const int limb = limbJoint(doc);
        const QString name = QString::fromStdString(doc.rigs()[0].skeleton.joints[limb].name);
        const size_t joints = doc.rigs()[0].skeleton.joints.size();
        CHECK_STEP(
            doc, [&] { return doc.removeJoint(0, limb); }, "Remove Joint " + name);
        QVERIFY(doc.rigs()[0].skeleton.joints.size() < joints);
    }

    void removeAnAddedJointTakesBackTheEdit() {
        Document doc;
        drawFigure(doc);
        const Vec2 place = midBone(doc, limbJoint(doc));
        const QByteArray automatic = test::fingerprint(doc.state());
        QVERIFY(doc.addJoint(place));
        const int added = rig::jointNear(doc.model().shapes[0], doc.rigs()[0].skeleton, place);
        QVERIFY(doc.removeJoint(0, added));
        QVERIFY(doc.jointEdits().empty());
        QCOMPARE(test::fingerprint(doc.state()), automatic);
    }

    void moveJointMergesOneDrag() {
        Document doc;
        drawFigure(doc);
        const int limb = limbJoint(doc);
        const QString name = QString::fromStdString(doc.rigs()[0].skeleton.joints[limb].name);
        const Vec2 target = midBone(doc, limb);
        CHECK_STEP(
            doc, [&] { return doc.moveJoint(0, limb, target); }, "Move Joint " + name);
        const int moved = rig::jointNear(doc.model().shapes[0], doc.rigs()[0].skeleton, target);
        QVERIFY(moved >= 0);
        QVERIFY((at(doc, moved) - target).norm() < 10.0);

        // A drag along the bone: one undo step, back to where it started.
        const QByteArray start = test::fingerprint(doc.state());
        const int steps = doc.undoStack().count();
        const document::DragId drag = doc.beginDrag();
        int joint = moved;
        const Vec2 from = at(doc, moved), to = at(doc, limb == moved ? 0 : limb);
        for (int k = 1; k <= 3; ++k) {
            const Vec2 step = from + (to - from) * (0.1 * k);
            if (!doc.moveJoint(0, joint, step, drag))
                break;
            joint = rig::jointNear(doc.model().shapes[0], doc.rigs()[0].skeleton, step);
            QVERIFY(joint > 0);
        }
        QCOMPARE(doc.undoStack().count(), steps + 1);
        doc.undoStack().undo();
        QCOMPARE(test::fingerprint(doc.state()), start);
    }

    void setJointType() {
        Document doc;
        drawFigure(doc);
        const int limb = limbJoint(doc);
        const auto& joint = doc.rigs()[0].skeleton.joints[limb];
        const rig::JointType other =
            joint.type == rig::JointType::Hinge ? rig::JointType::Ball : rig::JointType::Hinge;
        const rig::JointLimits limits{-0.5, 0.7, 0.9, 0.3};
        const QString text =
            QString(other == rig::JointType::Hinge ? "Make %1 a Hinge" : "Make %1 a Ball Joint")
                .arg(QString::fromStdString(joint.name));
        CHECK_STEP(
            doc, [&] { return doc.setJointType(0, limb, other, limits); }, text);
        QCOMPARE(doc.rigs()[0].skeleton.joints[limb].type, other);
        QCOMPARE(doc.rigs()[0].skeleton.joints[limb].limits.maxAngle, 0.7);
        // Limits that break the invariant are refused.
        const auto bad = doc.setJointType(0, limb, rig::JointType::Hinge, {0.2, 0.5, 0, 0});
        QVERIFY(!bad);
        QCOMPARE(bad.error().code, ErrorCode::InvalidParameter);
    }

    // A head drawn apart from the body hangs from it by default; the user sets it free or hangs
    // it elsewhere, one undo step each, saved with the project; the body hangs from nothing.
    void attachPiece() {
        Document doc;
        drawFigure(doc);
        QVERIFY(doc.addStroke(test::circle(18, 60, Vec2(0, 400))));  // apart, above the figure
        QCOMPARE(doc.rigs().size(), size_t(2));
        QVERIFY(doc.rigs()[1].attachedTo.attached());
        QCOMPARE(doc.rigs()[1].attachedTo.shape, 0);
        CHECK_STEP(
            doc, [&] { return doc.attachPiece(1, -1, -1); }, "Free Piece 2");
        QVERIFY(!doc.rigs()[1].attachedTo.attached());
        const int limb = limbJoint(doc);
        const QString text =
            QString("Attach Piece 2 to %1")
                .arg(QString::fromStdString(doc.rigs()[0].skeleton.joints[limb].name));
        CHECK_STEP(
            doc, [&] { return doc.attachPiece(1, 0, limb); }, text);
        QCOMPARE(doc.rigs()[1].attachedTo, (rig::PieceAttachment{0, limb}));
        // The same choice again changes nothing and pushes nothing.
        const int steps = doc.undoStack().count();
        QVERIFY(doc.attachPiece(1, 0, limb));
        QCOMPARE(doc.undoStack().count(), steps);
        // Saved and opened again, the piece hangs where the user put it.
        const auto file = document::readProject(document::writeProject(doc.project()));
        QVERIFY(file);
        Document again;
        QVERIFY(again.resetTo(file->project));
        QCOMPARE(again.rigs()[1].attachedTo, (rig::PieceAttachment{0, limb}));
        // Refused: the body, a piece hanging from itself or a smaller one, an unknown joint.
        for (const auto& [piece, target, joint] : {std::tuple{0, -1, -1}, std::tuple{1, 1, 0},
                                                   std::tuple{1, 0, 999}, std::tuple{5, 0, 0}}) {
            const auto refused = doc.attachPiece(piece, target, joint);
            QVERIFY(!refused);
            QCOMPARE(refused.error().code, ErrorCode::InvalidEdit);
        }
        QCOMPARE(doc.undoStack().count(), steps);
    }

    void setJointSensitivity() {
        Document doc;
        drawFigure(doc);
        CHECK_STEP(
            doc, [&] { return doc.setJointSensitivity(3.0); }, "Set Joint Sensitivity");
        QCOMPARE(doc.rigParams().joints.sensitivity, 3.0);
        rig::JointParams params = doc.rigParams().joints;
        params.chains = false;
        CHECK_STEP(
            doc, [&] { return doc.setJointParams(params); }, "Change Joint Parameters");
    }

    void bindSkin() {
        Document doc;
        drawFigure(doc);
        rig::WeightParams params;
        params.method = rig::WeightMethod::Paper;
        const auto skeletonRevision = doc.state().skeletonRevision;
        CHECK_STEP(
            doc, [&] { return doc.bindSkin(params); }, "Bind Skin (Paper Weights)");
        QCOMPARE(doc.state().skeletonRevision, skeletonRevision);  // the skeleton stayed
        QCOMPARE(doc.rigParams().weights.method, rig::WeightMethod::Paper);
    }

    void poseJointMergesOneDrag() {
        Document doc;
        drawFigure(doc);
        const int limb = limbJoint(doc);
        const QString name = QString::fromStdString(doc.rigs()[0].skeleton.joints[limb].name);
        const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
        CHECK_STEP(
            doc, [&] { return doc.poseJoint(0, limb, turn); }, "Pose Joint " + name);

        const int steps = doc.undoStack().count();
        const document::DragId drag = doc.beginDrag();
        for (int k = 1; k <= 20; ++k)
            QVERIFY(doc.poseJoint(
                0, limb,
                Eigen::Quaterniond(Eigen::AngleAxisd(0.3 + 0.02 * k, Eigen::Vector3d::UnitZ())),
                drag));
        QCOMPARE(doc.undoStack().count(), steps + 1);
        QVERIFY(doc.poses()[0].rotations[limb].angularDistance(turn) > 0.3);
        doc.undoStack().undo();
        QVERIFY(doc.poses()[0].rotations[limb].angularDistance(turn) < 1e-12);

        // A drag that comes back to where it started leaves no step.
        const document::DragId back = doc.beginDrag();
        QVERIFY(doc.poseJoint(
            0, limb, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())), back));
        QVERIFY(doc.poseJoint(0, limb, turn, back));
        QCOMPARE(doc.undoStack().count(), steps);
    }

    void poseIsClampedToLimits() {
        Document doc;
        drawFigure(doc);
        const int limb = limbJoint(doc);
        QVERIFY(doc.setJointType(0, limb, rig::JointType::Hinge, {-0.2, 0.2, 0, 0}));
        QVERIFY(doc.poseJoint(
            0, limb, Eigen::Quaterniond(Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitZ()))));
        QVERIFY(std::abs(
                    doc.poses()[0].rotations[limb].angularDistance(Eigen::Quaterniond::Identity()) -
                    0.2) < 1e-9);
    }

    void resetPose() {
        Document doc;
        drawFigure(doc);
        QVERIFY(
            doc.poseJoint(0, limbJoint(doc),
                          Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()))));
        CHECK_STEP(
            doc, [&] { return doc.resetPose(); }, "Reset Pose");
        const int steps = doc.undoStack().count();
        QVERIFY(doc.resetPose());  // already at rest: nothing pushed
        QCOMPARE(doc.undoStack().count(), steps);
    }

    void setAnimation() {
        Document doc;
        drawFigure(doc);
        const anim::Clip clip =
            anim::keyEveryFrame(rig::makeDemoMotion(doc.rigs()[0].skeleton, 1.0, 24.0));
        CHECK_STEP(
            doc, [&] { return doc.setAnimation(clip); }, "Set Animation");
        QCOMPARE(doc.animation().rotations.size(), clip.rotations.size());
        CHECK_STEP(
            doc, [&] { return doc.setAnimation({}); }, "Remove Animation");
        anim::Clip wrong = clip;
        wrong.rotations.pop_back();
        QCOMPARE(doc.setAnimation(wrong).error().code, ErrorCode::InvalidParameter);
    }

    void insertKeysFromThePose() {
        Document doc;
        drawFigure(doc);
        const int limb = limbJoint(doc);
        const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
        QVERIFY(doc.poseJoint(0, limb, turn));
        const int joints[] = {0, limb};
        CHECK_STEP(
            doc, [&] { return doc.insertKeys(joints, true, 0.5); }, "Insert Keyframe");
        QCOMPARE(doc.animation().rotations[limb].size(), size_t(1));
        QCOMPARE(doc.animation().rootTranslation.size(), size_t(1));
        QCOMPARE(doc.animation().length, 0.5);
        QVERIFY(doc.animationPose(0.5).rotations[limb].angularDistance(turn) < 1e-12);
        QVERIFY(doc.resetPose());
        CHECK_STEP(
            doc, [&] { return doc.insertKeys(joints, false, 1.5); }, "Insert Keyframe");
        QCOMPARE(doc.animation().length, 1.5);
        // Between the keys the pose moves from the turn back to rest.
        const double half = doc.animationPose(1.0).rotations[limb].angularDistance(turn);
        QVERIFY(half > 0.05 && half < 0.35);
    }

    void posingOnTheTimelineStartsFromTheAnimationAndAutoKeys() {
        Document doc;
        drawFigure(doc);
        const int limb = limbJoint(doc);
        const auto& joints = doc.rigs()[0].skeleton.joints;
        int other = -1;
        for (int j = 1; j < int(joints.size()) && other < 0; ++j)
            if (j != limb && joints[j].parent == 0)
                other = j;
        QVERIFY(other > 0);
        const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
        const int keyed[] = {other};
        QVERIFY(doc.poseJoint(0, other, turn));
        QVERIFY(doc.insertKeys(keyed, false, 0.0, anim::Interpolation::Linear));
        QVERIFY(doc.resetPose());
        // Auto-key at 1 s: one step that sets the pose and a key of the dragged joint.
        const Eigen::Quaterniond bend(Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitZ()));
        const document::PoseTime autoKey{1.0, true};
        CHECK_STEP(
            doc, [&] { return doc.poseJoint(0, limb, bend, 0, autoKey); },
            "Pose Joint " + QString::fromStdString(joints[limb].name));
        QCOMPARE(doc.animation().rotations[limb].size(), size_t(1));
        QCOMPARE(doc.animation().rotations[limb].keys()[0].time, 1.0);
        QCOMPARE(doc.animation().length, 1.0);
        QVERIFY(doc.animationPose(1.0).rotations[limb].angularDistance(bend) < 1e-9);
        // The other joints of the edited pose are the animation's, not the rest pose.
        QVERIFY(doc.poses()[0].rotations[other].angularDistance(turn) < 1e-9);
        // A drag re-keys in place, keeps the key's interpolation, and is one step.
        const document::KeyRef key[] = {{limb, 0}};
        QVERIFY(doc.setKeyInterpolation(key, anim::Interpolation::Constant));
        const int steps = doc.undoStack().count();
        const document::DragId drag = doc.beginDrag();
        for (int k = 1; k <= 3; ++k)
            QVERIFY(doc.poseJoint(
                0, limb, Eigen::Quaterniond(Eigen::AngleAxisd(-0.1 * k, Eigen::Vector3d::UnitZ())),
                drag, autoKey));
        QCOMPARE(doc.undoStack().count(), steps + 1);
        QCOMPARE(doc.animation().rotations[limb].size(), size_t(1));
        QCOMPARE(doc.animation().rotations[limb].keys()[0].interpolation,
                 anim::Interpolation::Constant);
        // Without auto-key the pose changes and the animation does not.
        const auto animation = doc.state().animation;
        QVERIFY(doc.poseJoint(0, limb, turn, 0, document::PoseTime{0.5, false}));
        QCOMPARE(doc.state().animation, animation);
        QVERIFY(doc.poses()[0].rotations[limb].angularDistance(turn) < 1e-9);
        QCOMPARE(doc.poseJoint(0, limb, turn, 0, document::PoseTime{-1.0, true}).error().code,
                 ErrorCode::InvalidParameter);
    }
    void moveRemoveInterpolateAndPasteKeys() {
        Document doc;
        drawFigure(doc);
        const int limb = limbJoint(doc);
        const int joints[] = {limb};
        for (int k = 0; k < 4; ++k) {
            QVERIFY(doc.poseJoint(
                0, limb, Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * k, Eigen::Vector3d::UnitZ()))));
            QVERIFY(doc.insertKeys(joints, false, 0.5 * k));
        }
        const document::KeyRef second{limb, 1};
        const document::KeyRef keys[] = {second};
        CHECK_STEP(
            doc, [&] { return doc.setKeyInterpolation(keys, anim::Interpolation::Constant); },
            "Interpolation: Constant");
        // A drag of one key: one step, and the key is found where it went.
        const int steps = doc.undoStack().count();
        const document::DragId drag = doc.beginDrag();
        std::vector<document::KeyRef> moving{second};
        for (int k = 0; k < 3; ++k) {
            auto moved = doc.moveKeys(moving, 0.05, drag);
            QVERIFY(moved);
            moving = *moved;
        }
        QCOMPARE(doc.undoStack().count(), steps + 1);
        QCOMPARE(doc.undoStack().undoText(), QString("Move Keys"));
        QVERIFY(std::abs(doc.animation().rotations[limb].keys()[moving[0].index].time - 0.65) <
                1e-9);
        CHECK_STEP(
            doc, [&] { return doc.removeKeys(moving); }, "Delete Key");
        QCOMPARE(doc.animation().rotations[limb].size(), size_t(3));
        const document::KeyClipboard copied = doc.copyKeys(0.0, 1.0, joints);
        CHECK_STEP(
            doc, [&] { return doc.pasteKeys(copied, 2.0); }, "Paste Keys");
        QCOMPARE(doc.animation().rotations[limb].size(), size_t(5));
        QCOMPARE(doc.animation().length, 3.0);
        CHECK_STEP(
            doc, [&] { return doc.setClipTiming(24.0, 3.5, true); }, "Change Clip Timing");
        QVERIFY(doc.animation().looping);
        // Keys past the end, a bad frame rate and keys that are not there are refused.
        QCOMPARE(doc.setClipTiming(24.0, 1.0, true).error().code, ErrorCode::InvalidParameter);
        QCOMPARE(doc.setClipTiming(0.0, 3.5, true).error().code, ErrorCode::InvalidParameter);
        const document::KeyRef missing[] = {{limb, 99}};
        QCOMPARE(doc.removeKeys(missing).error().code, ErrorCode::InvalidEdit);
    }

    void animationFollowsTheSkeleton() {
        Document doc;
        drawFigure(doc);
        const int limb = limbJoint(doc);
        const geometry::Vec2 place = at(doc, limb);
        const int joints[] = {limb};
        QVERIFY(doc.poseJoint(
            0, limb, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()))));
        QVERIFY(doc.insertKeys(joints, false, 0.0));
        QVERIFY(doc.addStroke(test::tailStroke()));
        const int same = rig::jointNear(doc.model().shapes[0], doc.rigs()[0].skeleton, place);
        QVERIFY(same > 0);
        QCOMPARE(doc.animation().rotations.size(), doc.rigs()[0].skeleton.joints.size());
        QCOMPARE(doc.animation().rotations[same].size(), size_t(1));
    }

    void failedEditsPushNothing_data() {
        QTest::addColumn<int>("edit");
        QTest::addColumn<int>("code");
        QTest::newRow("self-crossing stroke") << 0 << int(ErrorCode::SelfIntersection);
        QTest::newRow("stroke of two points") << 1 << int(ErrorCode::TooFewPoints);
        QTest::newRow("erase a stroke that is not there") << 2 << int(ErrorCode::InvalidEdit);
        QTest::newRow("inflation amount 0") << 3 << int(ErrorCode::InvalidParameter);
        QTest::newRow("sensitivity 0") << 4 << int(ErrorCode::InvalidParameter);
        QTest::newRow("remove the root") << 5 << int(ErrorCode::InvalidEdit);
        QTest::newRow("add a joint outside the drawing") << 6 << int(ErrorCode::InvalidEdit);
        QTest::newRow("add a joint on a joint") << 7 << int(ErrorCode::InvalidEdit);
        QTest::newRow("pose a joint that is not there") << 8 << int(ErrorCode::InvalidEdit);
        QTest::newRow("weight blend 9") << 9 << int(ErrorCode::InvalidParameter);
        QTest::newRow("move the root") << 10 << int(ErrorCode::InvalidEdit);
    }

    void failedEditsPushNothing() {
        QFETCH(int, edit);
        QFETCH(int, code);
        Document doc;
        drawFigure(doc);
        const QByteArray before = test::fingerprint(doc.state());
        const int steps = doc.undoStack().count();
        QSignalSpy changes(&doc, &Document::changed);
        Result<void> result;
        switch (edit) {
            case 0:
                result =
                    done(doc.addStroke(test::polygon({{0, 0}, {100, 100}, {100, 0}, {0, 100}})));
                break;
            case 1:
                result = done(doc.addStroke(test::polygon({{0, 0}, {100, 100}})));
                break;
            case 2:
                result = doc.eraseStroke(99);
                break;
            case 3: {
                geometry::InflationParams params;
                params.amount = 0;
                result = doc.setInflationParams(params);
                break;
            }
            case 4:
                result = doc.setJointSensitivity(0);
                break;
            case 5:
                result = doc.removeJoint(0, 0);
                break;
            case 6:
                result = doc.addJoint(Vec2(500, 500));
                break;
            case 7:
                result = doc.addJoint(at(doc, limbJoint(doc)));
                break;
            case 8:
                result = doc.poseJoint(0, 999, Eigen::Quaterniond::Identity());
                break;
            case 9:
                result = doc.bindSkin({rig::WeightMethod::Smooth, 9.0});
                break;
            case 10:
                result = doc.moveJoint(0, 0, Vec2(0, -20));
                break;
        }
        QVERIFY(!result);
        QCOMPARE(int(result.error().code), code);
        QVERIFY(!result.error().message.empty());
        QCOMPARE(doc.undoStack().count(), steps);
        QCOMPARE(changes.count(), 0);
        QCOMPARE(test::fingerprint(doc.state()), before);
    }

    void changeSignalsNameWhatChanged() {
        Document doc;
        drawFigure(doc);
        QSignalSpy spy(&doc, &Document::changed);
        auto last = [&] { return spy.takeLast().at(0).value<Changes>(); };

        QVERIFY(
            doc.poseJoint(0, limbJoint(doc),
                          Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()))));
        QCOMPARE(last(), Changes(Change::Pose));
        QVERIFY(doc.bindSkin({rig::WeightMethod::Paper, 1.0}));
        QCOMPARE(last(), Change::Parameters | Change::Weights);
        QVERIFY(doc.setJointSensitivity(2.0));
        const Changes joints = last();
        QVERIFY(joints.testFlag(Change::Skeleton) && joints.testFlag(Change::Weights));
        QVERIFY(!joints.testFlag(Change::Surface) && !joints.testFlag(Change::Strokes));
        QVERIFY(doc.addStroke(test::tailStroke()));
        const Changes stroke = last();
        QVERIFY(stroke.testFlag(Change::Strokes) && stroke.testFlag(Change::Surface) &&
                stroke.testFlag(Change::Skeleton));
        QVERIFY(!stroke.testFlag(Change::Parameters));
        doc.undoStack().undo();
        QCOMPARE(last(), stroke);
    }

    void manualEditsSurviveANewStroke() {
        Document doc;
        drawFigure(doc);
        const int limb = limbJoint(doc);
        const Vec2 removed = at(doc, limb);
        const Vec2 added = midBone(
            doc, limbJoint(doc) + 1 < int(doc.rigs()[0].skeleton.joints.size()) ? limbJoint(doc) + 1
                                                                                : limb);
        QVERIFY(doc.removeJoint(0, limb));
        QVERIFY(doc.addJoint(added));
        QSignalSpy dropped(&doc, &Document::editsDropped);
        QVERIFY(doc.addStroke(test::tailStroke()));  // every node moves a little
        QCOMPARE(dropped.count(), 0);
        QCOMPARE(doc.jointEdits().size(), size_t(2));
        const auto& shape = doc.model().shapes[0];
        const auto& skeleton = doc.rigs()[0].skeleton;
        const int near = rig::jointNear(shape, skeleton, removed);
        QVERIFY2(near < 0 || (skeleton.joints[near].position.head<2>() - removed).norm() >
                                 0.5 * shape.prunedAxis.radius[skeleton.joints[near].node],
                 "the removed joint came back");
        const int manual = rig::jointNear(shape, skeleton, added);
        QVERIFY(manual >= 0);
        QCOMPARE(skeleton.joints[manual].origin, rig::JointOrigin::Manual);
    }

    void editsThatNoLongerApplyAreDroppedAndReported() {
        Document doc;
        drawFigure(doc);
        QVERIFY(doc.addStroke(test::tailStroke()));
        const document::StrokeId tail = doc.strokes().back().id;
        const auto& skeleton = doc.rigs()[0].skeleton;
        // A joint added on the tail.
        Vec2 onTail = Vec2::Zero();
        for (const auto& bone : skeleton.bones)
            for (const auto& frame : bone.frames)
                if (frame.position.x() > 150 && frame.position.x() < 170)
                    onTail = frame.position.head<2>();
        QVERIFY(onTail.x() > 150);
        if (auto added = doc.addJoint(onTail); !added)
            QFAIL(added.error().message.c_str());
        QSignalSpy dropped(&doc, &Document::editsDropped);
        QVERIFY(doc.eraseStroke(tail));
        QCOMPARE(dropped.count(), 1);
        const QStringList reasons = dropped.at(0).at(0).toStringList();
        QCOMPARE(reasons.size(), 1);
        QVERIFY2(reasons[0].contains("no longer reaches"), qPrintable(reasons[0]));
        QVERIFY(doc.jointEdits().empty());
        // Undo brings the stroke and the edit back.
        doc.undoStack().undo();
        QCOMPARE(doc.jointEdits().size(), size_t(1));
    }

    void posesFollowTheSkeleton() {
        Document doc;
        drawFigure(doc);
        const int limb = limbJoint(doc);
        const Vec2 place = at(doc, limb);
        const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitZ()));
        QVERIFY(doc.poseJoint(0, limb, turn));
        QVERIFY(doc.addStroke(test::tailStroke()));
        const int same = rig::jointNear(doc.model().shapes[0], doc.rigs()[0].skeleton, place);
        QVERIFY(same > 0);
        QVERIFY(doc.poses()[0].rotations[same].angularDistance(turn) < 1e-12);
        QCOMPARE(doc.poses()[0].rotations.size(), doc.rigs()[0].skeleton.joints.size());
    }

    void sameStrokesGiveABitIdenticalDocument() {
        Document a, b;
        drawFigure(a);
        drawFigure(b);
        QCOMPARE(test::fingerprint(a.state()), test::fingerprint(b.state()));
        // And a document built in another order of edits, ending with the same data.
        Document c;
        drawFigure(c);
        QVERIFY(c.setJointSensitivity(2.0));
        QVERIFY(c.setJointSensitivity(1.0));
        QCOMPARE(test::fingerprint(c.state()), test::fingerprint(a.state()));
    }
};

QTEST_GUILESS_MAIN(DocumentCommandsTest)
#include "tst_document_commands.moc"
