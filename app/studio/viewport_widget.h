#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <QElapsedTimer>
#include <QImage>
#include <QPixmap>
#include <QTimer>
#include <QWidget>

#include "inkrig/document/document.h"
#include "inkrig/viewport/orbit_camera.h"
#include "posed_scene.h"

class QTabletEvent;

namespace inkrig::viewport {
class SceneRenderer;
}

namespace inkrig::studio {

class CommandRunner;

/// What the pointer does in the viewport.
enum class Tool {
    Sketch,      ///< draw outline strokes on the sketch plane
    Erase,       ///< remove the stroke under the pointer
    Pose,        ///< drag a joint to turn its part
    EditJoints,  ///< click to select, drag to move, click the spine to add, Delete to remove
};

/// A joint of the document, by shape and index.
struct JointRef {
    int shape = -1;
    int joint = -1;
    bool valid() const { return shape >= 0 && joint >= 0; }
    bool operator==(const JointRef&) const = default;
};

/// The 3D view of a document: the shaded mesh rendered by VTK (offscreen, painted as an
/// image), with the strokes, the skeleton and the stroke being drawn on top in 2D. It works
/// with a mouse and with a tablet (pressure, the pen's eraser end). Without a display there is
/// no 3D picture, and everything else (sketching, erasing, posing, editing joints) still works.
///
/// Navigation is Blender's: middle-drag orbits, Shift + middle-drag pans, the wheel zooms;
/// with a pen or a two-button mouse, Alt + drag orbits and Alt + Shift + drag pans.
class ViewportWidget : public QWidget {
    Q_OBJECT

public:
    ViewportWidget(document::Document& document, CommandRunner& runner, QWidget* parent = nullptr);
    ~ViewportWidget() override;

    Tool tool() const { return m_tool; }
    void setTool(Tool tool);
    viewport::OrbitCamera& camera() { return m_camera; }
    const viewport::OrbitCamera& camera() const { return m_camera; }
    void setView(viewport::ViewPreset preset);
    /// Frames every shape of the model and the motion preview beside it (or the sketch area
    /// when there is no model).
    void frameAll();
    /// Follow: the view moves with the character's root while the animation plays or is
    /// scrubbed (panning and framing still work, relative to it). Off keeps the camera fixed.
    bool following() const { return m_follow; }
    void setFollow(bool follow);
    bool skeletonVisible() const { return m_skeletonVisible; }
    void setSkeletonVisible(bool visible);
    /// Colours the skin by the selected joint's weights (blue 0 to red 1), as weight painting
    /// shows them; with no joint selected the skin stays clay.
    void setWeightsVisible(bool visible);
    bool weightsVisible() const { return m_weightsVisible; }
    /// True when the 3D picture can be drawn (there is a display and OpenGL).
    bool has3D() const;

    JointRef selectedJoint() const { return m_selected; }
    void selectJoint(JointRef joint);

    /// Where a point of the sketch plane, or a joint in its current pose, is on screen.
    QPointF toScreen(const geometry::Vec3& point) const;
    std::optional<QPointF> jointOnScreen(JointRef joint) const;
    /// The posed model-space positions of a shape's joints.
    std::vector<geometry::Vec3> posedJointPositions(int shape) const;

    /// Shows this pose of the first shape instead of the document's (the animation at the
    /// timeline's time); nothing goes back to the document's pose. Posing clears it.
    void setDisplayedPose(std::optional<rig::Pose> pose);
    /// Bones drawn as a stick figure over the picture (the motion clip's preview), model space.
    void setMotionPreview(std::vector<std::array<geometry::Vec3, 2>> bones);
    const std::vector<std::array<geometry::Vec3, 2>>& motionPreview() const {
        return m_motionPreview;
    }
    /// Where posing happens on the timeline (its time and auto-key), asked at every pose step;
    /// none (the default) poses the document's pose alone.
    void setPoseTimeSource(std::function<std::optional<document::PoseTime>()> source) {
        m_poseTime = std::move(source);
    }

    /// Renders the picture now (the 3D image, if any), as the next paint would show it.
    void renderNow();
    /// The number of 3D pictures rendered so far, and the time the last one took.
    int renderedFrames() const { return m_renderedFrames; }
    double lastRenderMilliseconds() const { return m_lastRenderMs; }
    /// While a drag moves the view or the model, the picture is rendered at this fraction of
    /// the full resolution; the full picture follows when the drag ends. 0 (the default) is
    /// automatic: full resolution while a full picture renders in under 5 ms, half otherwise.
    /// Scrubbing and playing the timeline count as moving.
    void setInteractiveScale(double scale) { m_interactiveScale = scale; }

signals:
    void jointSelected(inkrig::studio::JointRef joint);
    void statusMessage(const QString& text);

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void tabletEvent(QTabletEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    enum class Drag { None, Stroke, Orbit, Pan, PoseJoint, MoveJoint, Erase };

    // Pointer handling shared by mouse and tablet.
    void press(const QPointF& pos, double pressure, Qt::MouseButton button,
               Qt::KeyboardModifiers modifiers, bool eraser);
    void move(const QPointF& pos, double pressure, Qt::KeyboardModifiers modifiers);
    void release(const QPointF& pos);

    void documentChanged(document::Changes changes);
    void rebuildSkinning();
    void updatePosedMeshes();
    /// The pose a shape is shown in: the displayed (animation) pose or the document's.
    rig::Pose shownPose(int shape) const;
    /// Whether the picture is moving (a drag, scrubbing, playing): it renders faster then.
    bool interactive() const;
    void paintMotionPreview(QPainter& painter) const;
    const QPixmap& jointSprite(const QColor& fill, bool root, bool selected) const;
    void scheduleRender();

    std::optional<geometry::Vec2> toSketch(const QPointF& pos) const;
    JointRef jointAt(const QPointF& pos) const;
    std::optional<document::StrokeId> strokeAt(const QPointF& pos) const;
    void finishStroke();
    void eraseAt(const QPointF& pos);
    void poseTo(const QPointF& pos);

    void paintStrokes(QPainter& painter) const;
    void paintSkeleton(QPainter& painter) const;
    void paintHints(QPainter& painter) const;

    document::Document& m_document;
    CommandRunner& m_runner;
    std::unique_ptr<viewport::SceneRenderer> m_renderer;
    viewport::OrbitCamera m_camera;
    Tool m_tool = Tool::Sketch;
    bool m_skeletonVisible = true;
    bool m_weightsVisible = false;
    void showWeights();
    // Follow: the camera target is m_followAnchor plus how far the root has moved from rest.
    bool m_follow = false;
    geometry::Vec3 m_followAnchor = geometry::Vec3::Zero();
    geometry::Vec3 rootOffset() const;
    void followRoot();

    // The scene, as the renderer and the overlay need it.
    std::optional<rig::Pose> m_displayedPose;
    std::function<std::optional<document::PoseTime>()> m_poseTime;
    std::vector<std::array<geometry::Vec3, 2>> m_motionPreview;
    PosedScene m_scene;
    QImage m_picture;
    bool m_pictureStale = true;
    QTimer m_settleTimer;  // ends the fast pictures of scrubbing and playback
    bool m_animating = false;
    mutable std::map<quint64, QPixmap> m_jointSprites;
    mutable qreal m_spriteRatio = 0.0;
    double m_lastRenderMs = 0.0;
    int m_renderedFrames = 0;
    double m_interactiveScale = 0.0;
    double m_lastFullRenderMs = 0.0;

    // The drag in progress.
    Drag m_drag = Drag::None;
    QPointF m_lastPos, m_pressPos;
    std::vector<geometry::Vec2> m_strokePoints;
    std::vector<double> m_strokePressure;
    std::vector<QPointF> m_strokeScreen;
    bool m_strokeLeftStart = false;
    bool m_usesPressure = false;  // a pen: the stroke keeps its pressures
    document::DragId m_dragId = 0;
    JointRef m_dragJoint;
    Eigen::Quaterniond m_dragStartRotation = Eigen::Quaterniond::Identity();
    JointRef m_selected, m_hovered;
    std::optional<document::StrokeId> m_hoveredStroke;

    // A refused stroke stays on view a moment with the reason.
    std::vector<QPointF> m_refusedStroke;
    QString m_refusedReason;
    QTimer m_refusedTimer;
};

}  // namespace inkrig::studio
