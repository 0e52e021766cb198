// The viewport's pointer: picking joints and strokes, and what a press, drag and release do
// with each tool (sketching, erasing, posing, editing joints, moving the view), with a mouse, a
// pen or the keyboard.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QTabletEvent>
#include <QWheelEvent>

#include "command_runner.h"
#include "inkrig/rig/joint_edits.h"
#include "inkrig/rig/pose.h"
#include "viewport_widget.h"

namespace inkrig::studio {
namespace {

constexpr double kJointPickPixels = 12.0;
constexpr double kStrokePickPixels = 8.0;
constexpr double kCloseStrokePixels = 12.0;  // the end this near the start closes the stroke
constexpr double kLeaveStartPixels = 30.0;   // ... once the stroke has been this far from it
constexpr double kTrackballPixels = 120.0;

double screenDistance(const QPointF& a, const QPointF& b) {
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

// Distance from p to the segment ab.
double segmentDistance(const geometry::Vec2& a, const geometry::Vec2& b, const geometry::Vec2& p) {
    const geometry::Vec2 ab = b - a;
    const double t =
        ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

}  // namespace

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

}  // namespace inkrig::studio
