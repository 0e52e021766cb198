#include "viewport_widget.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QTabletEvent>
#include <QWheelEvent>

#include "command_runner.h"
#include "inkrig/rig/joint_edits.h"
#include "inkrig/rig/pose.h"
#include "inkrig/viewport/scene_renderer.h"

namespace inkrig::studio {
namespace {

constexpr double kJointPickPixels = 12.0;
constexpr double kStrokePickPixels = 8.0;
constexpr double kCloseStrokePixels = 12.0;  // the end this near the start closes the stroke
constexpr double kLeaveStartPixels = 30.0;   // ... once the stroke has been this far from it
constexpr double kTrackballPixels = 120.0;
// A full picture that takes longer than this is rendered at half resolution while things move.
constexpr double kFullRenderBudgetMs = 5.0;

const QColor kBackgroundTop(58, 63, 74), kBackgroundBottom(28, 30, 36);
const QColor kStrokeColour(230, 200, 120), kStrokeDrawing(255, 214, 102);
const QColor kRefused(235, 80, 70), kEraseHover(235, 80, 70);
const QColor kHinge(255, 153, 51), kBall(70, 170, 255), kRoot(245, 245, 245);
const QColor kBone(255, 255, 255, 200), kSelected(255, 230, 0);
const QColor kMotionPreview(120, 230, 140, 220);

geometry::Vec3 lift(const geometry::Vec2& p) {
    return geometry::Vec3(p.x(), p.y(), 0.0);
}

double screenDistance(const QPointF& a, const QPointF& b) {
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

// A polyline on screen with points at least `spacing` pixels apart (and its last point): the
// raster engine's antialiased lines cost per segment, and finer segments show nothing more.
template <class Points, class Project>
QPolygonF screenPolyline(const Points& points, Project project, double spacing) {
    QPolygonF line;
    line.reserve(static_cast<qsizetype>(points.size()));
    for (const auto& p : points) {
        const QPointF at = project(p);
        if (line.isEmpty() || screenDistance(at, line.back()) >= spacing)
            line << at;
    }
    if (!points.empty()) {
        const QPointF last = project(points.back());
        if (line.back() != last)
            line << last;
    }
    return line;
}

// Distance from p to the segment ab.
double segmentDistance(const geometry::Vec2& a, const geometry::Vec2& b, const geometry::Vec2& p) {
    const geometry::Vec2 ab = b - a;
    const double t =
        ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

}  // namespace

ViewportWidget::ViewportWidget(document::Document& document, CommandRunner& runner, QWidget* parent)
    : QWidget(parent), m_document(document), m_runner(runner) {
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMinimumSize(320, 240);
    setCursor(Qt::CrossCursor);
    if (viewport::SceneRenderer::displayAvailable()) {
        m_renderer = std::make_unique<viewport::SceneRenderer>();
        if (!m_renderer->available())
            m_renderer.reset();
        else
            m_renderer->setSkeletonVisible(false);  // the skeleton is drawn on top, in 2D
    }
    m_settleTimer.setSingleShot(true);
    connect(&m_settleTimer, &QTimer::timeout, this, [this] {
        m_animating = false;
        scheduleRender();
    });
    m_refusedTimer.setSingleShot(true);
    connect(&m_refusedTimer, &QTimer::timeout, this, [this] {
        m_refusedStroke.clear();
        m_refusedReason.clear();
        update();
    });
    connect(&m_document, &document::Document::changed, this, &ViewportWidget::documentChanged);
    m_camera.distance = 800.0;
    rebuildSkinning();
}

ViewportWidget::~ViewportWidget() = default;

bool ViewportWidget::has3D() const {
    return m_renderer != nullptr;
}

void ViewportWidget::setTool(Tool tool) {
    m_tool = tool;
    m_drag = Drag::None;
    m_hoveredStroke.reset();
    setCursor(tool == Tool::Sketch ? Qt::CrossCursor : Qt::ArrowCursor);
    update();
}

void ViewportWidget::setView(viewport::ViewPreset preset) {
    m_camera.setPreset(preset);
    scheduleRender();
}

void ViewportWidget::frameAll() {
    Eigen::AlignedBox3d box;
    for (const auto& shape : m_document.model().shapes)
        for (const auto& p : shape.surface.positions)
            box.extend(p);
    if (box.isEmpty())
        for (const auto& stroke : m_document.strokes())
            for (const auto& p : stroke.outline.points)
                box.extend(lift(p));
    // The motion clip's figure beside the character, when it is shown.
    if (!box.isEmpty())
        for (const auto& [from, to] : m_motionPreview) {
            box.extend(from);
            box.extend(to);
        }
    if (box.isEmpty())
        box = Eigen::AlignedBox3d(geometry::Vec3(-200, -200, 0), geometry::Vec3(200, 200, 0));
    m_camera.frame(box, {double(width()), double(height())});
    m_followAnchor = m_camera.target - rootOffset();
    followRoot();
    scheduleRender();
}

void ViewportWidget::setFollow(bool follow) {
    m_follow = follow;
    m_followAnchor = m_camera.target - rootOffset();
    if (!follow)
        return;
    followRoot();
    scheduleRender();
}

geometry::Vec3 ViewportWidget::rootOffset() const {
    if (m_scene.joints(0).empty() || m_document.rigs().empty())
        return geometry::Vec3::Zero();
    return m_scene.joints(0).front() - m_document.rigs().front().skeleton.joints[0].position;
}

void ViewportWidget::followRoot() {
    if (m_follow)
        m_camera.target = m_followAnchor + rootOffset();
}

void ViewportWidget::setSkeletonVisible(bool visible) {
    m_skeletonVisible = visible;
    update();
}

void ViewportWidget::selectJoint(JointRef joint) {
    if (joint == m_selected)
        return;
    m_selected = joint;
    emit jointSelected(joint);
    update();
}

// ---- Scene

void ViewportWidget::documentChanged(document::Changes changes) {
    using document::Change;
    if (changes & (Change::Surface | Change::Skeleton | Change::Weights)) {
        if (m_selected.valid() &&
            (m_selected.shape >= static_cast<int>(m_document.rigs().size()) ||
             m_selected.joint >=
                 static_cast<int>(m_document.rigs()[m_selected.shape].skeleton.joints.size())))
            selectJoint({});
        rebuildSkinning();
    } else if (changes & Change::Pose) {
        m_displayedPose.reset();
        updatePosedMeshes();
    }
    scheduleRender();
}

void ViewportWidget::rebuildSkinning() {
    const auto meshes = m_scene.bind(m_document.model(), m_document.rigs());
    if (m_renderer)
        m_renderer->setMeshes(meshes);
    updatePosedMeshes();
}

void ViewportWidget::setDisplayedPose(std::optional<rig::Pose> pose) {
    m_displayedPose = std::move(pose);
    updatePosedMeshes();
    followRoot();
    // Scrubbing or playing: pictures follow fast, so they render as during a drag; the full
    // picture follows once the time stays put.
    if (m_displayedPose) {
        m_animating = true;
        m_settleTimer.start(150);
    }
    scheduleRender();
}

rig::Pose ViewportWidget::shownPose(int shape) const {
    const rig::Pose& pose = m_document.poses()[shape];
    if (shape == 0 && m_displayedPose && m_displayedPose->rotations.size() == pose.rotations.size())
        return *m_displayedPose;
    return pose;
}

void ViewportWidget::updatePosedMeshes() {
    std::vector<rig::Pose> poses = m_document.poses();
    if (m_displayedPose && !poses.empty() &&
        m_displayedPose->rotations.size() == poses.front().rotations.size())
        poses.front() = *m_displayedPose;
    m_scene.pose(m_document.rigs(), poses);
    if (m_renderer)
        for (size_t s = 0; s < m_scene.shapeCount() && s < m_document.rigs().size(); ++s)
            if (!m_scene.positions(s).empty())
                m_renderer->updateMesh(static_cast<int>(s), m_scene.positions(s).data(),
                                       m_scene.normals(s).data());
}

void ViewportWidget::scheduleRender() {
    m_pictureStale = true;
    update();
}

void ViewportWidget::renderNow() {
    if (!m_renderer || !m_pictureStale)
        return;
    QElapsedTimer timer;
    timer.start();
    m_renderer->setCamera(m_camera);
    // Dragging: fewer pixels, so that the picture keeps up with the pointer.
    const double automatic = m_lastFullRenderMs < kFullRenderBudgetMs ? 1.0 : 0.5;
    const double scale =
        interactive() ? (m_interactiveScale > 0 ? m_interactiveScale : automatic) : 1.0;
    const qreal ratio = devicePixelRatioF() * scale;
    m_picture = m_renderer->render(QSize(int(width() * ratio), int(height() * ratio)));
    m_picture.setDevicePixelRatio(ratio);
    m_pictureStale = false;
    ++m_renderedFrames;
    m_lastRenderMs = timer.nsecsElapsed() / 1e6;
    if (scale == 1.0)
        m_lastFullRenderMs = m_lastRenderMs;
}

bool ViewportWidget::interactive() const {
    return m_animating || m_drag == Drag::PoseJoint || m_drag == Drag::Orbit ||
           m_drag == Drag::Pan || m_drag == Drag::MoveJoint;
}

std::vector<geometry::Vec3> ViewportWidget::posedJointPositions(int shape) const {
    return shape >= 0 ? m_scene.joints(size_t(shape)) : std::vector<geometry::Vec3>{};
}

QPointF ViewportWidget::toScreen(const geometry::Vec3& point) const {
    const auto p = m_camera.project(point, {double(width()), double(height())});
    return p ? QPointF(p->x(), p->y()) : QPointF(-1e6, -1e6);
}

std::optional<QPointF> ViewportWidget::jointOnScreen(JointRef joint) const {
    if (joint.shape < 0 || joint.joint < 0 ||
        size_t(joint.joint) >= m_scene.joints(size_t(joint.shape)).size())
        return std::nullopt;
    return toScreen(m_scene.joints(size_t(joint.shape))[joint.joint]);
}

std::optional<geometry::Vec2> ViewportWidget::toSketch(const QPointF& pos) const {
    return m_camera.toSketchPlane({pos.x(), pos.y()}, {double(width()), double(height())});
}

JointRef ViewportWidget::jointAt(const QPointF& pos) const {
    JointRef best;
    double bestDistance = kJointPickPixels;
    for (int s = 0; s < static_cast<int>(m_scene.rigCount()); ++s)
        for (int j = 0; j < static_cast<int>(m_scene.joints(size_t(s)).size()); ++j) {
            const double d = screenDistance(toScreen(m_scene.joints(size_t(s))[j]), pos);
            if (d <= bestDistance) {
                bestDistance = d;
                best = {s, j};
            }
        }
    return best;
}

std::optional<document::StrokeId> ViewportWidget::strokeAt(const QPointF& pos) const {
    const auto at = toSketch(pos);
    if (!at)
        return std::nullopt;
    const double tolerance =
        kStrokePickPixels * m_camera.unitsPerPixel({double(width()), double(height())});
    const auto& strokes = m_document.strokes();
    // The last drawn is on top.
    for (auto it = strokes.rbegin(); it != strokes.rend(); ++it) {
        const auto& points = it->outline.points;
        if (geometry::polygonContains(points, *at))
            return it->id;
        for (size_t i = 0; i < points.size(); ++i)
            if (segmentDistance(points[i], points[(i + 1) % points.size()], *at) <= tolerance)
                return it->id;
    }
    return std::nullopt;
}

// ---- Pointer

void ViewportWidget::mousePressEvent(QMouseEvent* event) {
    press(event->position(), 1.0, event->button(), event->modifiers(), false);
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event) {
    move(event->position(), 1.0, event->modifiers());
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
    release(event->position());
}

void ViewportWidget::mouseDoubleClickEvent(QMouseEvent* event) {
    // A second click of a double click is a press like any other.
    mousePressEvent(event);
}

void ViewportWidget::tabletEvent(QTabletEvent* event) {
    const bool eraser = event->pointerType() == QPointingDevice::PointerType::Eraser;
    switch (event->type()) {
        case QEvent::TabletPress:
            press(event->position(), event->pressure(),
                  event->button() == Qt::NoButton ? Qt::LeftButton : event->button(),
                  event->modifiers(), eraser);
            break;
        case QEvent::TabletMove:
            move(event->position(), event->pressure(), event->modifiers());
            break;
        case QEvent::TabletRelease:
            release(event->position());
            break;
        default:
            break;
    }
    event->accept();  // no mouse events synthesized from it
}

void ViewportWidget::press(const QPointF& pos, double pressure, Qt::MouseButton button,
                           Qt::KeyboardModifiers modifiers, bool eraser) {
    m_lastPos = m_pressPos = pos;
    const bool alt = modifiers & Qt::AltModifier;
    if (button == Qt::MiddleButton || (button == Qt::LeftButton && alt)) {
        m_drag = (modifiers & Qt::ShiftModifier) ? Drag::Pan : Drag::Orbit;
        return;
    }
    if (button != Qt::LeftButton)
        return;
    if (eraser || m_tool == Tool::Erase) {
        m_drag = Drag::Erase;
        eraseAt(pos);
        return;
    }
    switch (m_tool) {
        case Tool::Sketch: {
            const auto at = toSketch(pos);
            if (!at)
                return;
            m_drag = Drag::Stroke;
            m_strokePoints = {*at};
            m_strokePressure = {pressure};
            m_strokeScreen = {pos};
            m_strokeLeftStart = false;
            m_usesPressure = pressure != 1.0;
            update();
            break;
        }
        case Tool::Pose: {
            const JointRef joint = jointAt(pos);
            selectJoint(joint);
            if (!joint.valid())
                return;
            m_drag = Drag::PoseJoint;
            m_dragJoint = joint;
            m_dragId = m_document.beginDrag();
            m_dragStartRotation = shownPose(joint.shape).rotations[joint.joint];
            break;
        }
        case Tool::EditJoints: {
            const JointRef joint = jointAt(pos);
            selectJoint(joint);
            if (joint.valid() && joint.joint > 0) {
                m_drag = Drag::MoveJoint;
                m_dragJoint = joint;
                m_dragId = m_document.beginDrag();
            }
            break;
        }
        case Tool::Erase:
            break;
    }
}

void ViewportWidget::move(const QPointF& pos, double pressure, Qt::KeyboardModifiers) {
    const QPointF delta = pos - m_lastPos;
    const viewport::Vec2 size(width(), height());
    switch (m_drag) {
        case Drag::None: {
            const JointRef hovered = m_skeletonVisible ? jointAt(pos) : JointRef{};
            const auto stroke = m_tool == Tool::Erase ? strokeAt(pos) : std::nullopt;
            if (!(hovered == m_hovered) || stroke != m_hoveredStroke) {
                m_hovered = hovered;
                m_hoveredStroke = stroke;
                update();
            }
            break;
        }
        case Drag::Orbit:
            m_camera.orbit(delta.x(), delta.y());
            scheduleRender();
            break;
        case Drag::Pan:
            m_camera.pan(delta.x(), delta.y(), size);
            m_followAnchor = m_camera.target - rootOffset();
            scheduleRender();
            break;
        case Drag::Stroke: {
            if (screenDistance(pos, m_strokeScreen.back()) < 2.0)
                break;
            const auto at = toSketch(pos);
            if (!at)
                break;
            m_strokePoints.push_back(*at);
            m_strokePressure.push_back(pressure);
            m_strokeScreen.push_back(pos);
            const double fromStart = screenDistance(pos, m_strokeScreen.front());
            m_strokeLeftStart = m_strokeLeftStart || fromStart > kLeaveStartPixels;
            update();
            if (m_strokeLeftStart && fromStart < kCloseStrokePixels && m_strokePoints.size() >= 8)
                finishStroke();  // closed: the rest of this drag draws nothing
            break;
        }
        case Drag::Erase:
            eraseAt(pos);
            break;
        case Drag::PoseJoint:
            poseTo(pos);
            break;
        case Drag::MoveJoint: {
            const auto at = toSketch(pos);
            if (!at)
                break;
            const bool moved = m_runner.run(tr("Move Joint"), [&] {
                return m_document.moveJoint(m_dragJoint.shape, m_dragJoint.joint, *at, m_dragId);
            });
            if (moved) {
                // Joints are numbered anew: find the moved one at its new place.
                const int joint =
                    rig::jointNear(m_document.model().shapes[m_dragJoint.shape],
                                   m_document.rigs()[m_dragJoint.shape].skeleton, *at);
                if (joint > 0) {
                    m_dragJoint.joint = joint;
                    m_selected = m_dragJoint;
                    emit jointSelected(m_selected);
                }
            }
            break;
        }
    }
    m_lastPos = pos;
}

void ViewportWidget::release(const QPointF& pos) {
    const Drag drag = m_drag;
    m_drag = Drag::None;
    if (drag == Drag::PoseJoint || drag == Drag::Orbit || drag == Drag::Pan ||
        drag == Drag::MoveJoint)
        scheduleRender();  // the full-resolution picture
    if (drag == Drag::Stroke) {
        finishStroke();
    } else if (m_tool == Tool::EditJoints && drag == Drag::None &&
               screenDistance(pos, m_pressPos) < 3.0 && !jointAt(pos).valid()) {
        // A click on a part's spine adds a joint there.
        if (const auto at = toSketch(pos))
            m_runner.run(tr("Add Joint"), [&] { return m_document.addJoint(*at); });
    }
}

void ViewportWidget::finishStroke() {
    if (m_drag == Drag::Stroke)
        m_drag = Drag::None;
    if (m_strokePoints.empty())
        return;
    geometry::Outline outline;
    outline.points = std::move(m_strokePoints);
    if (m_usesPressure)
        outline.pressure = m_strokePressure;
    const std::vector<QPointF> screen = std::move(m_strokeScreen);
    m_strokePoints.clear();
    m_strokePressure.clear();
    m_strokeScreen.clear();
    const bool added = m_runner.run(tr("Add Stroke"), [&] {
        auto id = m_document.addStroke(std::move(outline));
        return id ? Result<void>{} : Result<void>{std::unexpected(id.error())};
    });
    if (!added) {
        // Shown in red with the reason, not dropped silently.
        m_refusedStroke = screen;
        m_refusedReason = tr("Stroke not used: %1").arg(m_runner.lastError());
        m_refusedTimer.start(4000);
    }
    update();
}

void ViewportWidget::eraseAt(const QPointF& pos) {
    if (const auto id = strokeAt(pos)) {
        m_hoveredStroke.reset();
        m_runner.run(tr("Erase Stroke"), [&] { return m_document.eraseStroke(*id); });
    }
}

void ViewportWidget::poseTo(const QPointF& pos) {
    const auto& rigs = m_document.rigs();
    const rig::Skeleton& skeleton = rigs[m_dragJoint.shape].skeleton;
    const rig::Joint& joint = skeleton.joints[m_dragJoint.joint];
    // The joint's world rotation at the start of the drag: J = P · L · r.
    rig::Pose start = shownPose(m_dragJoint.shape);
    start.rotations[m_dragJoint.joint] = m_dragStartRotation;
    const Eigen::Isometry3d motion = m_scene.pieceMotion(size_t(m_dragJoint.shape));
    const Eigen::Quaterniond world(
        motion.rotation() * rig::posedTransforms(skeleton, start)[m_dragJoint.joint].rotation());
    const QPointF centre = toScreen(m_scene.joints(size_t(m_dragJoint.shape))[m_dragJoint.joint]);
    Eigen::Quaterniond rotation;
    if (joint.type == rig::JointType::Hinge) {
        // The turn of the pointer about the joint on screen, about the hinge's axis.
        const double before = std::atan2(m_pressPos.y() - centre.y(), m_pressPos.x() - centre.x());
        const double now = std::atan2(pos.y() - centre.y(), pos.x() - centre.x());
        const double screenTurn = std::remainder(now - before, 2 * std::numbers::pi);
        const geometry::Vec3 axis = world * geometry::Vec3::UnitZ();
        const double sign = axis.dot(m_camera.forward()) < 0 ? -1.0 : 1.0;
        rotation = m_dragStartRotation * Eigen::Quaterniond(Eigen::AngleAxisd(
                                             sign * screenTurn, geometry::Vec3::UnitZ()));
    } else {
        // A trackball around the joint: the pointer on a sphere facing the viewer.
        auto onBall = [&](const QPointF& p) {
            const double x = (p.x() - centre.x()) / kTrackballPixels;
            const double y = -(p.y() - centre.y()) / kTrackballPixels;
            const double z = std::sqrt(std::max(0.0, 1.0 - x * x - y * y));
            return geometry::Vec3(x * m_camera.right() + y * m_camera.up() - z * m_camera.forward())
                .normalized();
        };
        const Eigen::Quaterniond turn =
            Eigen::Quaterniond::FromTwoVectors(onBall(m_pressPos), onBall(pos));
        rotation = m_dragStartRotation * world.conjugate() * turn * world;
    }
    m_runner.run(tr("Pose Joint"), [&] {
        return m_document.poseJoint(m_dragJoint.shape, m_dragJoint.joint, rotation.normalized(),
                                    m_dragId, m_poseTime ? m_poseTime() : std::nullopt);
    });
}

void ViewportWidget::wheelEvent(QWheelEvent* event) {
    m_camera.zoom(event->angleDelta().y() / 120.0);
    scheduleRender();
    event->accept();
}

void ViewportWidget::keyPressEvent(QKeyEvent* event) {
    switch (event->key()) {
        case Qt::Key_1:
            setView(viewport::ViewPreset::Front);
            break;
        case Qt::Key_3:
            setView(viewport::ViewPreset::Side);
            break;
        case Qt::Key_7:
            setView(viewport::ViewPreset::Top);
            break;
        case Qt::Key_Home:
            frameAll();
            break;
        case Qt::Key_Delete:
        case Qt::Key_Backspace:
            if (m_tool == Tool::EditJoints && m_selected.valid()) {
                const JointRef joint = m_selected;
                if (m_runner.run(tr("Remove Joint"),
                                 [&] { return m_document.removeJoint(joint.shape, joint.joint); }))
                    selectJoint({});
            }
            break;
        default:
            QWidget::keyPressEvent(event);
            return;
    }
    event->accept();
}

void ViewportWidget::leaveEvent(QEvent*) {
    m_hovered = {};
    m_hoveredStroke.reset();
    update();
}

void ViewportWidget::resizeEvent(QResizeEvent*) {
    scheduleRender();
}

// ---- Painting

void ViewportWidget::paintEvent(QPaintEvent*) {
    renderNow();
    QPainter painter(this);
    if (m_renderer && !m_picture.isNull()) {
        painter.drawImage(rect(), m_picture);
    } else {
        QLinearGradient gradient(0, 0, 0, height());
        gradient.setColorAt(0, kBackgroundTop);
        gradient.setColorAt(1, kBackgroundBottom);
        painter.fillRect(rect(), gradient);
    }
    painter.setRenderHint(QPainter::Antialiasing);
    paintStrokes(painter);
    if (m_skeletonVisible)
        paintSkeleton(painter);
    paintMotionPreview(painter);
    paintHints(painter);
}

void ViewportWidget::paintStrokes(QPainter& painter) const {
    const bool drawing = m_tool == Tool::Sketch || m_tool == Tool::Erase;
    // Posing or editing joints over the 3D picture, the outlines would only clutter it.
    const bool showOutlines = drawing || !m_renderer || m_picture.isNull();
    for (const auto& stroke : m_document.strokes()) {
        if (!showOutlines)
            break;
        const QPolygonF polygon = screenPolyline(
            stroke.outline.points, [this](const geometry::Vec2& p) { return toScreen(lift(p)); },
            2.0);
        const bool hovered = m_hoveredStroke && *m_hoveredStroke == stroke.id;
        QColor colour = hovered ? kEraseHover : kStrokeColour;
        colour.setAlpha(hovered ? 255 : drawing ? 170 : 60);
        painter.setPen(QPen(colour, hovered ? 3.0 : 1.5));
        painter.setBrush(Qt::NoBrush);
        painter.drawPolygon(polygon);
    }
    // The stroke being drawn, as wide as the pen is pressed.
    for (size_t i = 1; i < m_strokeScreen.size(); ++i) {
        const double pressure = m_usesPressure ? m_strokePressure[i] : 0.5;
        painter.setPen(QPen(kStrokeDrawing, 1.0 + 5.0 * pressure, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(m_strokeScreen[i - 1], m_strokeScreen[i]);
    }
    if (!m_refusedStroke.empty()) {
        painter.setPen(QPen(kRefused, 2.0, Qt::DashLine));
        painter.drawPolyline(m_refusedStroke.data(), static_cast<int>(m_refusedStroke.size()));
        painter.setPen(kRefused);
        painter.drawText(m_refusedStroke.front() + QPointF(8, -8), m_refusedReason);
    }
}

void ViewportWidget::paintSkeleton(QPainter& painter) const {
    const auto& rigs = m_document.rigs();
    // Antialiased lines wider than a pixel go through Qt's general stroker, about five times
    // slower than its one-pixel path: while the picture moves, bones are drawn a pixel wide.
    QPen bonePen(kBone, interactive() ? 1.0 : 1.5);
    bonePen.setCosmetic(true);
    for (size_t s = 0; s < m_scene.rigCount() && s < rigs.size(); ++s) {
        painter.setPen(bonePen);
        for (const auto& bone : m_scene.bones(s))
            painter.drawPolyline(screenPolyline(
                bone, [this](const geometry::Vec3& p) { return toScreen(p); }, 6.0));
        const auto& joints = rigs[s].skeleton.joints;
        for (size_t j = 0; j < m_scene.joints(size_t(s)).size(); ++j) {
            const QPointF at = toScreen(m_scene.joints(size_t(s))[j]);
            const bool root = joints[j].parent < 0;
            const QColor fill = root                                      ? kRoot
                                : joints[j].type == rig::JointType::Hinge ? kHinge
                                                                          : kBall;
            const bool selected = m_selected == JointRef{int(s), int(j)};
            const QPixmap& sprite = jointSprite(fill, root, selected);
            const QSizeF size = sprite.deviceIndependentSize();
            painter.drawPixmap(at - QPointF(size.width() / 2, size.height() / 2), sprite);
        }
    }
    if (m_hovered.valid() && m_hovered.shape < static_cast<int>(rigs.size())) {
        const auto& joint = rigs[m_hovered.shape].skeleton.joints[m_hovered.joint];
        const QString label =
            QString::fromStdString(joint.name) +
            (joint.type == rig::JointType::Hinge ? tr("  (hinge)") : tr("  (ball)"));
        const QPointF at =
            toScreen(m_scene.joints(size_t(m_hovered.shape))[m_hovered.joint]) + QPointF(10, -10);
        const QRectF box =
            QRectF(painter.fontMetrics().boundingRect(label)).adjusted(-4, -2, 4, 2).translated(at);
        painter.setPen(Qt::NoPen);
        painter.setBrush(QColor(0, 0, 0, 180));
        painter.drawRoundedRect(box, 3, 3);
        painter.setPen(Qt::white);
        painter.drawText(box, Qt::AlignCenter, label);
    }
}

const QPixmap& ViewportWidget::jointSprite(const QColor& fill, bool root, bool selected) const {
    // Drawn once per look: an antialiased disc costs tens of microseconds, a pixmap a few.
    const qreal ratio = devicePixelRatioF();
    if (ratio != m_spriteRatio) {
        m_jointSprites.clear();
        m_spriteRatio = ratio;
    }
    const quint64 key = (quint64(fill.rgba()) << 2) | (root ? 2 : 0) | (selected ? 1 : 0);
    auto it = m_jointSprites.find(key);
    if (it != m_jointSprites.end())
        return it->second;
    const double radius = root ? 7.0 : 5.0;
    const double extent = radius + (root ? 4.5 : 2.0);
    QPixmap sprite(QSize(int(std::ceil(2 * extent * ratio)), int(std::ceil(2 * extent * ratio))));
    sprite.setDevicePixelRatio(ratio);
    sprite.fill(Qt::transparent);
    QPainter painter(&sprite);
    painter.setRenderHint(QPainter::Antialiasing);
    const QPointF centre = QRectF(QPointF(0, 0), sprite.deviceIndependentSize()).center();
    painter.setPen(QPen(selected ? kSelected : QColor(20, 20, 20), selected ? 2.5 : 1.2));
    painter.setBrush(fill);
    painter.drawEllipse(centre, radius, radius);
    if (root) {
        painter.setBrush(Qt::NoBrush);
        painter.drawEllipse(centre, radius + 3, radius + 3);
    }
    return m_jointSprites.emplace(key, std::move(sprite)).first->second;
}

void ViewportWidget::setMotionPreview(std::vector<std::array<geometry::Vec3, 2>> bones) {
    if (bones.empty() && m_motionPreview.empty())
        return;
    m_motionPreview = std::move(bones);
    update();
}

void ViewportWidget::paintMotionPreview(QPainter& painter) const {
    if (m_motionPreview.empty())
        return;
    QPen pen(kMotionPreview, 2.0, Qt::SolidLine, Qt::RoundCap);
    pen.setCosmetic(true);
    painter.setPen(pen);
    for (const auto& [from, to] : m_motionPreview)
        painter.drawLine(toScreen(from), toScreen(to));
}

void ViewportWidget::paintHints(QPainter& painter) const {
    painter.setPen(QColor(255, 255, 255, 150));
    QStringList lines;
    if (m_document.strokes().empty() && m_strokeScreen.empty())
        lines << tr(
            "Draw a closed outline with the Sketch tool: the model inflates when you let go.");
    if (!m_renderer)
        lines << tr(
            "No display: the 3D picture is off. Sketching, posing and joint editing still work.");
    if (m_document.staleStage() != document::Stage::Current)
        lines << tr("Live update is off: Edit ▸ Rebuild Surface brings the model up to date.");
    painter.drawText(rect().adjusted(12, 8, -12, -8), Qt::AlignBottom | Qt::AlignLeft,
                     lines.join('\n'));
}

}  // namespace inkrig::studio
