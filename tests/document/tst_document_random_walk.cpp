#include <functional>
#include <map>
#include <random>

#include <QTest>

#include "document_fingerprint.h"
#include "figure_strokes.h"
#include "inkrig/document/document.h"
#include "test_scale.h"

using namespace inkrig;
using document::Document;
using geometry::Vec2;

namespace {

// One edit with its arguments fixed, so that it can be made again on another document. Drags
// are named by a number of the walk's own; `drags` maps it to the document's drag id.
using Edit = std::function<Result<void>(Document&, std::map<int, document::DragId>& drags)>;

document::DragId dragOf(Document& doc, std::map<int, document::DragId>& drags, int drag) {
    if (drag == 0)
        return 0;
    auto [it, inserted] = drags.try_emplace(drag, 0);
    if (inserted)
        it->second = doc.beginDrag();
    return it->second;
}

Result<void> done(const Result<document::StrokeId>& result) {
    if (!result)
        return std::unexpected(result.error());
    return {};
}

// A seeded random walk over the document's commands.
class Walk {
public:
    explicit Walk(unsigned seed) : m_random(seed) {}

    // A random edit for the document as it is now, or nothing when none fits.
    Edit next(const Document& doc) {
        const int kind = pick(0, 13);
        const auto& strokes = doc.strokes();
        const auto& rigs = doc.rigs();
        switch (kind) {
            case 0:
            case 1: {  // a stroke near an existing one, or on its own; at most 10 strokes
                if (strokes.size() >= 10)
                    return {};
                geometry::Outline outline =
                    pick(0, 1)
                        ? test::circle(uniform(12, 30), 48, point(doc))
                        : test::placed(test::capsule(uniform(40, 90), uniform(8, 14), 10, 20),
                                       point(doc), uniform(0, 360));
                return [outline](Document& d, auto&) { return done(d.addStroke(outline)); };
            }
            case 2: {
                if (strokes.empty())
                    return {};
                const auto id = strokes[pick(0, int(strokes.size()) - 1)].id;
                return [id](Document& d, auto&) { return d.eraseStroke(id); };
            }
            case 3: {  // drag a stroke by a few units, often as part of the previous drag
                if (strokes.empty())
                    return {};
                const auto& stroke = strokes[pick(0, int(strokes.size()) - 1)];
                geometry::Outline moved = stroke.outline;
                const Vec2 offset(uniform(-4, 4), uniform(-4, 4));
                for (Vec2& p : moved.points)
                    p += offset;
                const int drag = continuedDrag();
                return [id = stroke.id, moved, drag](Document& d, auto& drags) {
                    return d.editStroke(id, moved, dragOf(d, drags, drag));
                };
            }
            case 4: {
                geometry::InflationParams params = doc.inflationParams();
                params.amount = std::array{0.6, 0.8, 1.0}[pick(0, 2)];
                if (pick(0, 4) == 0)
                    params.mode = params.mode == geometry::InflationMode::Smooth
                                      ? geometry::InflationMode::Teddy
                                      : geometry::InflationMode::Smooth;
                return [params](Document& d, auto&) { return d.setInflationParams(params); };
            }
            case 5: {
                const double sensitivity = std::array{0.6, 1.0, 1.5, 2.5}[pick(0, 3)];
                return [sensitivity](Document& d, auto&) {
                    return d.setJointSensitivity(sensitivity);
                };
            }
            case 6: {
                rig::WeightParams params = doc.rigParams().weights;
                params.method = params.method == rig::WeightMethod::Smooth
                                    ? rig::WeightMethod::Paper
                                    : rig::WeightMethod::Smooth;
                return [params](Document& d, auto&) { return d.bindSkin(params); };
            }
            case 7: {
                if (rigs.empty())
                    return {};
                const Vec2 at = axisPoint(doc);
                return [at](Document& d, auto&) { return d.addJoint(at); };
            }
            case 8: {
                const auto [shape, joint] = anyJoint(doc);
                if (joint <= 0)
                    return {};
                return [shape, joint](Document& d, auto&) { return d.removeJoint(shape, joint); };
            }
            case 9: {
                const auto [shape, joint] = anyJoint(doc);
                if (joint <= 0)
                    return {};
                const Vec2 to = axisPoint(doc);
                return [shape, joint, to](Document& d, auto&) {
                    return d.moveJoint(shape, joint, to);
                };
            }
            case 10: {
                const auto [shape, joint] = anyJoint(doc);
                if (joint < 0)
                    return {};
                const bool hinge = pick(0, 1);
                const rig::JointLimits limits =
                    hinge ? rig::JointLimits{-uniform(0.1, 2), uniform(0.1, 2), 0, 0}
                          : rig::JointLimits{0, 0, uniform(0.1, 2), uniform(0.1, 1)};
                return [shape, joint, hinge, limits](Document& d, auto&) {
                    return d.setJointType(
                        shape, joint, hinge ? rig::JointType::Hinge : rig::JointType::Ball, limits);
                };
            }
            case 11:
            case 12: {
                const auto [shape, joint] = anyJoint(doc);
                if (joint < 0)
                    return {};
                const Eigen::Quaterniond rotation(Eigen::AngleAxisd(
                    uniform(-1, 1),
                    Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), 1).normalized()));
                const int drag = continuedDrag();
                return [shape, joint, rotation, drag](Document& d, auto& drags) {
                    return d.poseJoint(shape, joint, rotation, dragOf(d, drags, drag));
                };
            }
            default:
                return [](Document& d, auto&) { return d.resetPose(); };
        }
    }

    int pick(int low, int high) { return std::uniform_int_distribution<int>(low, high)(m_random); }
    double uniform(double low, double high) {
        return std::uniform_real_distribution<double>(low, high)(m_random);
    }

private:
    // Half the drags go on from the last one (they merge when they hit the same command).
    int continuedDrag() {
        if (pick(0, 1) == 0)
            ++m_drag;
        return m_drag;
    }

    // A point on or near the drawing (or somewhere else, sometimes).
    Vec2 point(const Document& doc) {
        const auto& shapes = doc.model().shapes;
        if (shapes.empty() || pick(0, 5) == 0)
            return Vec2(uniform(-300, 300), uniform(-300, 300));
        const auto& loop = shapes[pick(0, int(shapes.size()) - 1)].shape.loops[0];
        return loop[pick(0, int(loop.size()) - 1)];
    }

    Vec2 axisPoint(const Document& doc) {
        const auto& shapes = doc.model().shapes;
        const auto& nodes = shapes[pick(0, int(shapes.size()) - 1)].prunedAxis.nodes;
        return nodes[pick(0, int(nodes.size()) - 1)].position;
    }

    std::pair<int, int> anyJoint(const Document& doc) {
        const auto& rigs = doc.rigs();
        if (rigs.empty())
            return {0, -1};
        const int shape = pick(0, int(rigs.size()) - 1);
        return {shape, pick(0, int(rigs[shape].skeleton.joints.size()) - 1)};
    }

    std::mt19937 m_random;
    int m_drag = 0;
};

}  // namespace

class DocumentRandomWalkTest : public QObject {
    Q_OBJECT

private slots:
    void tenThousandStepsEqualAReplayOfTheSurvivingCommands() {
        // INKRIG_TEST_SCALE shortens the walk to its first steps: the sanitizer build
        // (scripts/sanitize, scale 0.2) walks 2000, the whole walk taking it half an hour.
        const int steps = test::scaledCount(10000, 500);
        Document doc;
        doc.undoStack().setUndoLimit(0);
        // Coarse sampling keeps the walk quick; it is the first command on the stack.
        std::vector<std::vector<Edit>> stack;  // the edits of each undo step, as on the stack
        // After a successful edit: a new step, a step merged into the top one, a merged step that
        // became obsolete (it was removed), or nothing at all (the edit changed nothing).
        auto record = [&](int indexBefore, const document::DocumentState& before,
                          const Edit& edit) {
            const int index = doc.undoStack().index();
            const auto& after = doc.state();
            const bool changed =
                before.strokes != after.strokes || before.inflation != after.inflation ||
                before.rigParams != after.rigParams || before.jointEdits != after.jointEdits ||
                before.poses != after.poses || before.animation != after.animation;
            if (index == indexBefore + 1) {
                stack.resize(indexBefore);
                stack.push_back({edit});
            } else if (index == indexBefore && changed) {
                stack.resize(index);
                stack[index - 1].push_back(edit);
            } else if (index == indexBefore - 1) {
                stack.resize(index);
            }
        };
        std::map<int, document::DragId> drags;
        const Edit coarse = [](Document& d, auto&) {
            geometry::InflationParams params;
            params.relativeSpacing = 0.03;
            return d.setInflationParams(params);
        };
        const document::DocumentState empty = doc.state();
        QVERIFY(coarse(doc, drags));
        record(0, empty, coarse);
        for (const auto& outline : test::figureStrokes()) {
            const Edit add = [outline](Document& d, auto&) { return done(d.addStroke(outline)); };
            const int index = doc.undoStack().index();
            const document::DocumentState before = doc.state();
            QVERIFY(add(doc, drags));
            record(index, before, add);
        }

        Walk walk(20261213);
        int pushes = 0, failures = 0, undos = 0, redos = 0;
        for (int step = 0; step < steps; ++step) {
            const int choice = walk.pick(0, 9);
            if (choice < 2) {
                if (doc.undoStack().canUndo()) {
                    doc.undoStack().undo();
                    ++undos;
                }
                continue;
            }
            if (choice < 4) {
                if (doc.undoStack().canRedo()) {
                    doc.undoStack().redo();
                    ++redos;
                }
                continue;
            }
            const Edit edit = walk.next(doc);
            if (!edit)
                continue;
            const int index = doc.undoStack().index();
            const int count = doc.undoStack().count();
            const document::DocumentState before = doc.state();
            const auto result = edit(doc, drags);
            if (!result) {
                ++failures;
                // A failed edit pushes nothing.
                QCOMPARE(doc.undoStack().index(), index);
                QCOMPARE(doc.undoStack().count(), count);
                continue;
            }
            ++pushes;
            record(index, before, edit);
            if (doc.undoStack().count() == doc.undoStack().index())
                QCOMPARE(static_cast<int>(stack.size()), doc.undoStack().index());
        }
        qInfo("%d steps: %d edits (%d refused), %d undos, %d redos; %d steps survive", steps,
              pushes, failures, undos, redos, doc.undoStack().index());
        QVERIFY(pushes > steps * 3 / 10 && undos > steps / 10 && redos > steps * 3 / 100);

        // Replaying the surviving edits on a new document gives the same state, to the bit. The
        // steps above the stack's index were undone (a walk may end on undos): they do not survive.
        QVERIFY(stack.size() >= size_t(doc.undoStack().index()));
        Document replay;
        std::map<int, document::DragId> replayDrags;
        for (size_t step = 0; step < size_t(doc.undoStack().index()); ++step)
            for (const Edit& edit : stack[step]) {
                const auto result = edit(replay, replayDrags);
                QVERIFY2(result, result ? "" : result.error().message.c_str());
            }
        QCOMPARE(test::fingerprint(replay.state()), test::fingerprint(doc.state()));
        QCOMPARE(replay.undoStack().index(), doc.undoStack().index());
    }
};

QTEST_GUILESS_MAIN(DocumentRandomWalkTest)
#include "tst_document_random_walk.moc"
