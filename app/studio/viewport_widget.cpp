#include "viewport_widget.h"

#include <algorithm>
#include <cmath>

#include <QPainter>
#include <QPainterPath>

#include "inkrig/rig/pose.h"
#include "inkrig/viewport/scene_renderer.h"

namespace inkrig::studio {
namespace {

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

// A polyline on screen with points at least `spacing` pixels apart (and its last point): the
// raster engine's antialiased lines cost per segment, and finer segments show nothing more.
template <class Points, class Project>
QPolygonF screenPolyline(const Points& points, Project project, double spacing) {
    QPolygonF line;
    line.reserve(static_cast<qsizetype>(points.size()));
    for (const auto& p : points) {
        const QPointF at = project(p);
        if (line.isEmpty() || QLineF(at, line.back()).length() >= spacing)
            line << at;
    }
    if (!points.empty()) {
        const QPointF last = project(points.back());
        if (line.back() != last)
            line << last;
    }
    return line;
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

void ViewportWidget::setWeightsVisible(bool visible) {
    if (visible == m_weightsVisible)
        return;
    m_weightsVisible = visible;
    showWeights();
    scheduleRender();
}

void ViewportWidget::showWeights() {
    if (!m_renderer)
        return;
    const auto& rigs = m_document.rigs();
    for (int s = 0; s < m_renderer->meshCount(); ++s) {
        const bool shown =
            m_weightsVisible && m_selected.shape == s && s < static_cast<int>(rigs.size());
        m_renderer->setMeshWeights(
            s, shown ? rigs[size_t(s)].weights.of(m_selected.joint) : std::vector<float>());
    }
}

void ViewportWidget::selectJoint(JointRef joint) {
    if (joint == m_selected)
        return;
    m_selected = joint;
    emit jointSelected(joint);
    if (m_weightsVisible) {
        showWeights();
        scheduleRender();
    }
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
    showWeights();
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
