#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include <QObject>
#include <QString>
#include <QStringList>
#include <QUndoStack>

#include "inkrig/base/error.h"
#include "inkrig/document/document_state.h"

namespace inkrig::document {

/// A key of the animation: its joint of the first shape (−1: the root translation) and its
/// index in that track.
struct KeyRef {
    int joint = -1;
    size_t index = 0;
    bool operator==(const KeyRef&) const = default;
    auto operator<=>(const KeyRef&) const = default;
};

/// Keys copied for pasting, per joint of the first shape and for the root, with times
/// relative to the start of the copied range.
struct KeyClipboard {
    std::vector<std::vector<anim::RotationKey>> rotations;
    std::vector<anim::TranslationKey> root;
    bool empty() const;
};

namespace detail {
class DocumentCommand;
struct UndoEntry;
}  // namespace detail

/// Where on the timeline a pose edit happens. With an animation, the edited pose starts from
/// the animation's pose at `time` (the one the viewport shows), so the other joints stay where
/// they are seen; with `autoKey`, the new rotation is also keyed there, in the same undo step.
struct PoseTime {
    double time = 0.0;
    bool autoKey = false;
};

/// Identifies one drag (of a joint, a stroke point, a posing handle): the steps of one drag
/// merge into one undo step. 0 means "not part of a drag": never merged.
using DragId = std::uint64_t;

/// The document: the strokes, the parameters of every stage, every stage's result, the rig
/// with the user's joint edits, the pose and the animation, with their undo history.
///
/// Every edit is a command: its function computes the new state first, with the pure pipeline
/// (recompute()), and pushes a command only when that succeeded, so a failed edit changes
/// nothing and returns why. An edit re-runs only the stages downstream of what it changed;
/// undo and redo swap the stored states and never recompute. After each change `changed()`
/// says which parts were touched.
///
/// With live update off, edits of strokes and parameters only mark the stages downstream as
/// stale (their old results stay visible), and rebuildSurface() brings them up to date.
class Document : public QObject {
    Q_OBJECT

public:
    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    const DocumentState& state() const { return m_state; }
    const std::vector<Stroke>& strokes() const { return *m_state.strokes; }
    const geometry::InflationParams& inflationParams() const { return *m_state.inflation; }
    const rig::RigParams& rigParams() const { return *m_state.rigParams; }
    const std::vector<rig::JointEdit>& jointEdits() const { return *m_state.jointEdits; }
    const geometry::Model& model() const { return *m_state.model; }
    const std::vector<rig::ShapeRig>& rigs() const { return *m_state.rigs; }
    const std::vector<rig::Pose>& poses() const { return *m_state.poses; }
    const anim::Clip& animation() const { return *m_state.animation; }
    Stage staleStage() const { return m_state.stale; }
    Project project() const { return projectOf(m_state); }

    QUndoStack& undoStack() { return m_undoStack; }
    const QUndoStack& undoStack() const { return m_undoStack; }

    bool liveUpdate() const { return m_liveUpdate; }
    void setLiveUpdate(bool live) { m_liveUpdate = live; }

    /// A new id for a drag.
    DragId beginDrag() { return ++m_lastDrag; }

    // Strokes
    /// Adds a stroke and rebuilds the model; returns the new stroke's id.
    Result<StrokeId> addStroke(geometry::Outline outline);
    Result<void> eraseStroke(StrokeId id);
    /// Replaces a stroke's points (and pressures); steps of one drag merge.
    Result<void> editStroke(StrokeId id, geometry::Outline outline, DragId drag = 0);

    // Surface
    Result<void> setInflationParams(const geometry::InflationParams& params);
    /// Brings every stale stage up to date (live update off). Pushes nothing when none is.
    Result<void> rebuildSurface();

    // Skeleton
    /// Recomputes the automatic skeleton from the surface, discarding every joint edit.
    /// Pushes nothing when there is no edit and nothing is stale.
    Result<void> computeSkeleton();
    Result<void> setJointParams(const rig::JointParams& params);
    Result<void> setJointSensitivity(double sensitivity);
    /// Adds a joint at the axis node nearest `at`, which must lie within the drawing.
    Result<void> addJoint(const geometry::Vec2& at);
    /// Removes joint `joint` of shape `shape` (not the root).
    Result<void> removeJoint(int shape, int joint);
    /// Moves a joint to the axis node nearest `to`; steps of one drag merge.
    Result<void> moveJoint(int shape, int joint, const geometry::Vec2& to, DragId drag = 0);
    Result<void> setJointType(int shape, int joint, rig::JointType type,
                              const rig::JointLimits& limits);
    /// Hangs piece `piece` (a shape after the first) from joint `joint` of shape `target`, a
    /// larger one (before it), or sets it free (`target` −1): it then keeps its drawn place.
    /// Fails with InvalidEdit for the body, a target that is not larger, or an unknown joint.
    Result<void> attachPiece(int piece, int target, int joint);

    // Skin
    /// Binds the skin again with these weight parameters (the method, the blend width).
    Result<void> bindSkin(const rig::WeightParams& params);

    // Pose and animation
    /// Sets a joint's rotation (clamped to its limits); steps of one drag merge. `at` places
    /// the edit on the timeline (see PoseTime); it applies to the first shape, the animated one.
    Result<void> poseJoint(int shape, int joint, const Eigen::Quaterniond& rotation,
                           DragId drag = 0, std::optional<PoseTime> at = std::nullopt);
    Result<void> setRootTranslation(int shape, const geometry::Vec3& translation, DragId drag = 0);
    Result<void> resetPose();
    /// Replaces the animation of the first shape (a clip with no tracks removes it).
    Result<void> setAnimation(anim::Clip clip);
    /// Keys the current pose of these joints of the first shape (and the root's translation
    /// when `root`) at `time` (Blender's I). The first key makes a clip (30 frames/s); the clip
    /// grows to reach `time`.
    Result<void> insertKeys(std::span<const int> joints, bool root, double time,
                            anim::Interpolation interpolation = anim::Interpolation::Smooth);
    Result<void> removeKeys(std::span<const KeyRef> keys);
    /// Moves keys in time (a moved key replaces one it lands on; none goes before 0); steps of
    /// one drag merge. Returns where the keys are now.
    Result<std::vector<KeyRef>> moveKeys(std::span<const KeyRef> keys, double offset,
                                         DragId drag = 0);
    Result<void> setKeyInterpolation(std::span<const KeyRef> keys,
                                     anim::Interpolation interpolation);
    /// The clip's frame rate, length (keys after it are refused) and looping.
    Result<void> setClipTiming(double framesPerSecond, double length, bool looping);
    /// The keys in [from, to] of these joints (−1: the root translation).
    KeyClipboard copyKeys(double from, double to, std::span<const int> joints) const;
    /// Sets the clipboard's keys at `time` + their own times.
    Result<void> pasteKeys(const KeyClipboard& keys, double time);
    /// Retargets a motion-capture clip onto the first shape's skeleton (anim::retargetMotion()
    /// with the source's mapping and parameters): the animation becomes the result, a linear
    /// key at every mocap frame, editable like any other, and `source` is kept with the project.
    /// One undo step, "Retarget <file name>". Returns the tally (what was mapped, clamped or
    /// skipped). Fails when there is no skeleton, it is out of date, or the clip is unusable.
    Result<anim::RetargetTally> retargetMotion(const anim::MotionClip& clip, MotionSource source);
    const MotionSource& motionSource() const { return *m_state.motion; }
    /// The pose of the first shape at `time` in the animation (the current pose when there is
    /// none).
    rig::Pose animationPose(double time) const;

    // Whole document
    /// Replaces the document with a project: clears the history and marks it clean. On failure
    /// the document is untouched. Warnings (dropped edits, unknown joints) are returned.
    Result<std::vector<std::string>> resetTo(const Project& project);
    /// The same with a state already built by stateOfProject() (on a worker thread: building
    /// a big drawing takes a while, and the window must not freeze meanwhile).
    void resetToState(DocumentState state);
    /// The project file the document was opened from or last saved to (empty: never saved).
    QString filePath() const { return m_filePath; }
    void setFilePath(const QString& path);

    /// Saves the project to `path` (saveProjectFile(): atomic, the previous version kept as
    /// a backup), then marks the document clean and remembers the path.
    Result<void> save(const QString& path);
    /// Opens a project file (loadProject()), replacing the document and clearing its history.
    /// A file that cannot be read or loaded leaves the document untouched. Returns the
    /// warnings of the loading and of the model.
    Result<std::vector<std::string>> open(const QString& path);
    /// Opens an autosaved recovery file: the document gets its content, the path of the
    /// project it recovers and is marked modified (it holds changes that were never saved).
    Result<std::vector<std::string>> restoreRecovery(const QString& path);

signals:
    /// After every change: which parts were touched.
    void changed(inkrig::document::Changes what);
    /// When an edit made joint edits inapplicable and they were dropped: why, one per edit.
    void editsDropped(const QStringList& reasons);
    void filePathChanged(const QString& path);

private:
    friend class detail::DocumentCommand;
    /// Installs a state, with no undo step: what the commands' undo and redo do.
    void applyState(const DocumentState& state, Changes changes);
    /// Pushes the step to `after` (nothing when it changes nothing), merging it with the last
    /// one of the same drag.
    Result<void> push(const detail::UndoEntry& entry, Result<DocumentState> after, DragId drag = 0,
                      const std::vector<rig::DroppedJointEdit>& dropped = {});
    Result<DocumentState> withStrokes(std::vector<Stroke> strokes, Stage from,
                                      std::vector<rig::DroppedJointEdit>& dropped) const;
    Result<DocumentState> withSkeletonInputs(DocumentState state,
                                             std::vector<rig::DroppedJointEdit>& dropped) const;
    /// The state with these joint edits, the skeleton rebuilt; fails when one does not apply.
    Result<DocumentState> withJointEdits(std::vector<rig::JointEdit> edits) const;
    Result<void> checkJoint(int shape, int joint) const;
    Result<void> checkSkeletonCurrent() const;
    Result<void> checkEditableJoint(int shape, int joint) const;
    Result<void> checkKeys(std::span<const KeyRef> keys) const;
    QString jointName(int shape, int joint) const;

    DocumentState m_state;
    QUndoStack m_undoStack;
    QString m_filePath;
    bool m_liveUpdate = true;
    DragId m_lastDrag = 0;
};

}  // namespace inkrig::document
