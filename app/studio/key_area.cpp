#include "key_area.h"

#include <algorithm>
#include <cmath>

#include <QContextMenuEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QTabletEvent>

#include "command_runner.h"

namespace inkrig::studio {

namespace {

constexpr double kKeyRadius = 5.0;
constexpr double kSameTime = 1e-6;

}  // namespace

KeyArea::KeyArea(document::Document& document, CommandRunner& runner, QWidget* parent)
    : QWidget(parent), m_document(document), m_runner(runner) {
    setFocusPolicy(Qt::StrongFocus);
    setMinimumHeight(kRuler + 2 * kRow);
    setAttribute(Qt::WA_OpaquePaintEvent);
    connect(&m_document, &document::Document::changed, this, &KeyArea::documentChanged);
    rebuildRows();
}

void KeyArea::documentChanged(document::Changes changes) {
    // Rows follow the skeleton and marks the keys; a pose drag (many steps a second) touches
    // neither, and must not redraw the whole key area.
    if (!(changes & (document::Change::Skeleton | document::Change::Animation)))
        return;
    // Keys may have gone: keep only the selection that still exists.
    const auto& clip = m_document.animation();
    const size_t before = m_selection.size();
    std::erase_if(m_selection, [&](const document::KeyRef& key) {
        const size_t size = key.joint < 0 ? clip.rootTranslation.size()
                            : key.joint < int(clip.rotations.size())
                                ? clip.rotations[key.joint].size()
                                : 0;
        return key.index >= size;
    });
    rebuildRows();
    if (m_selection.size() != before)
        emit selectionChanged();
}

void KeyArea::rebuildRows() {
    const auto& rigs = m_document.rigs();
    std::vector<int> parents;
    if (!rigs.empty())
        for (const rig::Joint& joint : rigs.front().skeleton.joints)
            parents.push_back(joint.parent);
    m_rows.rebuild(parents);
    if (m_joint >= int(parents.size()))
        m_joint = -1;
    setScrollOffset(m_scroll);  // clamps to the new height
    emit contentHeightChanged();
    invalidate();
}

void KeyArea::invalidate() {
    m_cacheValid = false;
    update();
}

void KeyArea::setLimbCollapsed(int limb, bool collapsed) {
    if (!m_rows.setCollapsed(limb, collapsed))
        return;
    setScrollOffset(m_scroll);  // clamps to the new height
    emit contentHeightChanged();
    invalidate();
}

int KeyArea::contentHeight() const {
    return kRuler + int(m_rows.rows().size()) * kRow;
}

void KeyArea::setScrollOffset(int offset) {
    const int clamped = std::clamp(offset, 0, std::max(0, contentHeight() - height()));
    if (clamped == m_scroll)
        return;
    m_scroll = clamped;
    emit scrollOffsetChanged(m_scroll);
    invalidate();
}

const TimeAxis& KeyArea::axis() const {
    const auto& clip = m_document.animation();
    m_axis.setClip(clip.length, clip.rotations.empty() ? 30.0 : clip.framesPerSecond);
    m_axis.setTrack(kNames + 8, width() - kNames - 16);
    return m_axis;
}

TimeAxis& KeyArea::axis() {
    std::as_const(*this).axis();
    return m_axis;
}

double KeyArea::visibleLength() const {
    return axis().visibleLength();
}

double KeyArea::viewStart() const {
    return axis().viewStart();
}

double KeyArea::xAt(double time) const {
    return axis().xAt(time);
}

double KeyArea::timeAt(double x) const {
    return axis().timeAt(x);
}

void KeyArea::zoom(double factor, double aroundTime) {
    axis().zoom(factor, aroundTime);
    invalidate();
}

void KeyArea::showWholeClip() {
    axis().showWholeClip();
    invalidate();
}

void KeyArea::setCurrentTime(double time) {
    m_time = std::max(0.0, time);
    // Zoomed in, the view pages along so that the cursor (playing, stepping) stays in it.
    if (axis().follow(m_time))
        invalidate();
    emit currentTimeChanged(m_time);
    update();
}

void KeyArea::setSelection(std::vector<document::KeyRef> keys) {
    std::ranges::sort(keys);
    const auto [first, last] = std::ranges::unique(keys);
    keys.erase(first, last);
    if (keys == m_selection)
        return;
    m_selection = std::move(keys);
    emit selectionChanged();
    invalidate();
}

void KeyArea::selectAll() {
    setSelection(allKeys());
}

void KeyArea::setSelectedJoint(int joint) {
    if (joint == m_joint)
        return;
    m_joint = joint;
    invalidate();
}

bool KeyArea::selected(const document::KeyRef& key) const {
    return std::ranges::binary_search(m_selection, key);
}

double KeyArea::keyTime(const document::KeyRef& key) const {
    const auto& clip = m_document.animation();
    return key.joint < 0 ? clip.rootTranslation.keys()[key.index].time
                         : clip.rotations[key.joint].keys()[key.index].time;
}

int KeyArea::rowOfKey(const document::KeyRef& key) const {
    return m_rows.rowOfKey(key);
}

QPointF KeyArea::keyPosition(const document::KeyRef& key) const {
    return {xAt(keyTime(key)), rowTop(rowOfKey(key)) + kRow / 2.0};
}

QPointF KeyArea::limbHeaderPosition(int limb) const {
    const int row = m_rows.headerRow(limb);
    return row < 0 ? QPointF() : QPointF(kNames / 2.0, rowTop(row) + kRow / 2.0);
}

int KeyArea::rowAt(double y) const {
    if (y < kRuler)
        return -1;
    const int row = int(std::floor((y + m_scroll - kRuler) / kRow));
    return row < int(m_rows.rows().size()) ? row : -1;
}

std::vector<document::KeyRef> KeyArea::allKeys() const {
    const auto& clip = m_document.animation();
    std::vector<document::KeyRef> keys;
    for (size_t i = 0; i < clip.rootTranslation.size(); ++i)
        keys.push_back({-1, i});
    for (int j = 0; j < int(clip.rotations.size()) && j < int(m_rows.limbOfJoint().size()); ++j)
        for (size_t i = 0; i < clip.rotations[j].size(); ++i)
            keys.push_back({j, i});
    return keys;
}

std::vector<document::KeyRef> KeyArea::keysAt(const QPointF& pos) const {
    const int row = rowAt(pos.y());
    if (row < 0 || pos.x() < kNames)
        return {};
    std::vector<document::KeyRef> hit;
    std::optional<double> time;  // on a header: the time of the nearest mark
    double best = kKeyRadius + 1.0;
    for (const document::KeyRef& key : allKeys()) {
        if (rowOfKey(key) != row)
            continue;
        const double distance = std::abs(xAt(keyTime(key)) - pos.x());
        if (distance < best) {
            best = distance;
            time = keyTime(key);
        }
    }
    if (!time)
        return {};
    for (const document::KeyRef& key : allKeys())
        if (rowOfKey(key) == row && std::abs(keyTime(key) - *time) < kSameTime) {
            hit.push_back(key);
            if (m_rows.rows()[row].kind != Row::Kind::Limb)
                break;
        }
    return hit;
}

void KeyArea::resizeEvent(QResizeEvent*) {
    setScrollOffset(m_scroll);
    emit contentHeightChanged();
    invalidate();
}

void KeyArea::paintEvent(QPaintEvent*) {
    if (!m_cacheValid || m_cache.size() != size() * devicePixelRatioF()) {
        m_cache = QPixmap(size() * devicePixelRatioF());
        m_cache.setDevicePixelRatio(devicePixelRatioF());
        QPainter painter(&m_cache);
        paintKeys(painter);
        m_cacheValid = true;
    }
    QPainter painter(this);
    painter.drawPixmap(0, 0, m_cache);
    painter.setPen(QPen(QColor(90, 160, 255), 2));
    painter.drawLine(QPointF(xAt(m_time), 0), QPointF(xAt(m_time), height()));
    if (m_drag == Drag::Box) {
        painter.setPen(QPen(QColor(255, 200, 60), 1, Qt::DashLine));
        painter.setBrush(QColor(255, 200, 60, 40));
        painter.drawRect(QRectF(m_boxStart, m_boxEnd).normalized());
    }
}

void KeyArea::paintKeys(QPainter& painter) {
    painter.fillRect(rect(), QColor(42, 44, 50));
    const auto& clip = m_document.animation();
    const auto& rigs = m_document.rigs();
    // Rows below the ruler, only those in view.
    painter.save();
    painter.setClipRect(QRect(0, kRuler, width(), height() - kRuler));
    const int firstRow = std::max(0, m_scroll / kRow);
    const int lastRow = std::min(int(m_rows.rows().size()) - 1, (m_scroll + height()) / kRow);
    for (int row = firstRow; row <= lastRow; ++row) {
        const Row& r = m_rows.rows()[row];
        const int y = rowTop(row);
        const bool header = r.kind == Row::Kind::Limb;
        if (header)
            painter.fillRect(QRect(0, y, width(), kRow), QColor(52, 55, 64));
        if (r.kind == Row::Kind::Joint && r.joint == m_joint)
            painter.fillRect(QRect(0, y, width(), kRow), QColor(70, 74, 90));
        painter.setPen(header ? QColor(235, 235, 240) : QColor(200, 200, 210));
        QString name;
        int indent = 6;
        if (r.kind == Row::Kind::RootTranslation) {
            name = tr("root translation");
        } else if (header) {
            name = (limbCollapsed(r.limb) ? QStringLiteral("▸ ") : QStringLiteral("▾ ")) +
                   tr("limb %1").arg(r.limb);
        } else {
            name = QString::fromStdString(rigs.front().skeleton.joints[r.joint].name);
            indent = r.limb > 0 ? 18 : 6;
        }
        painter.drawText(QRect(indent, y, kNames - indent, kRow), Qt::AlignVCenter, name);
        painter.setPen(QColor(60, 62, 70));
        painter.drawLine(0, y + kRow, width(), y + kRow);
    }
    // Keys, shaped by interpolation; selected ones bright. A folded limb's header shows one
    // mark per time, selected when every key there is.
    painter.setRenderHint(QPainter::Antialiasing);
    auto mark = [&](double time, int row, anim::Interpolation interpolation, bool isSelected) {
        const double y = rowTop(row) + kRow / 2.0;
        if (y < kRuler - kKeyRadius || y > height() + kKeyRadius)
            return;
        const QPointF c(xAt(time), y);
        if (c.x() < kNames + kKeyRadius || c.x() > width() + kKeyRadius)
            return;  // scrolled out of view in time (zoomed), or under the names
        painter.setPen(QColor(20, 20, 20));
        painter.setBrush(isSelected ? QColor(255, 200, 60) : QColor(220, 220, 220));
        const double r = kKeyRadius;
        switch (interpolation) {
            case anim::Interpolation::Constant:
                painter.drawRect(QRectF(c.x() - r + 1, c.y() - r + 1, 2 * r - 2, 2 * r - 2));
                break;
            case anim::Interpolation::Linear:
                painter.drawPolygon(QPolygonF{c + QPointF(0, -r), c + QPointF(r, 0),
                                              c + QPointF(0, r), c + QPointF(-r, 0)});
                break;
            case anim::Interpolation::Smooth:
                painter.drawEllipse(c, r - 0.5, r - 0.5);
                break;
        }
    };
    struct HeaderMark {
        double time;
        anim::Interpolation interpolation;
        bool allSelected;
    };
    std::vector<std::vector<HeaderMark>> headers(m_rows.rows().size());
    auto draw = [&](const document::KeyRef& key, double time, anim::Interpolation interpolation) {
        const int row = rowOfKey(key);
        if (m_rows.rows()[row].kind != Row::Kind::Limb) {
            mark(time, row, interpolation, selected(key));
            return;
        }
        auto& marks = headers[row];
        auto it = std::ranges::find_if(
            marks, [&](const HeaderMark& m) { return std::abs(m.time - time) < kSameTime; });
        if (it == marks.end())
            marks.push_back({time, interpolation, selected(key)});
        else
            it->allSelected = it->allSelected && selected(key);
    };
    for (size_t i = 0; i < clip.rootTranslation.size(); ++i)
        draw({-1, i}, clip.rootTranslation.keys()[i].time,
             clip.rootTranslation.keys()[i].interpolation);
    for (int j = 0; j < int(clip.rotations.size()) && j < int(m_rows.limbOfJoint().size()); ++j) {
        const int row = m_rows.rowOfKey({j, 0});
        const int y = rowTop(row);
        if (y + kRow < kRuler || y > height())
            continue;
        for (size_t i = 0; i < clip.rotations[j].size(); ++i)
            draw({j, i}, clip.rotations[j].keys()[i].time,
                 clip.rotations[j].keys()[i].interpolation);
    }
    for (size_t row = 0; row < headers.size(); ++row)
        for (const HeaderMark& m : headers[row])
            mark(m.time, int(row), m.interpolation, m.allSelected);
    painter.restore();

    // The ruler stays put while the rows scroll: a tick every frame when there is room,
    // numbers every second.
    painter.fillRect(QRect(0, 0, width(), kRuler), QColor(58, 60, 68));
    painter.setPen(QColor(160, 160, 170));
    for (const TimeAxis::Tick& tick : axis().ticks()) {
        painter.drawLine(QPointF(tick.x, kRuler - (tick.second ? 10 : 4)), QPointF(tick.x, kRuler));
        if (tick.second)
            painter.drawText(QPointF(tick.x + 2, 11), QString::number(tick.frame));
    }
    if (clip.length > 0.0) {
        painter.setPen(QPen(QColor(230, 120, 80), 1, Qt::DashLine));
        painter.drawLine(QPointF(xAt(clip.length), 0), QPointF(xAt(clip.length), height()));
    }
}

void KeyArea::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton)
        press(event->position(), event->modifiers());
    // The context menu comes from contextMenuEvent().
}

void KeyArea::mouseMoveEvent(QMouseEvent* event) {
    move(event->position());
}

void KeyArea::mouseReleaseEvent(QMouseEvent* event) {
    release(event->position());
}

void KeyArea::tabletEvent(QTabletEvent* event) {
    // The pen's tip works as the left button, its barrel button opens the Keys menu. Handled
    // here rather than left to Qt's mouse emulation, so that every pen event arrives whole.
    switch (event->type()) {
        case QEvent::TabletPress:
            if (event->button() == Qt::LeftButton) {
                press(event->position(), event->modifiers());
            } else if (event->button() == Qt::RightButton) {
                QContextMenuEvent menu(QContextMenuEvent::Other, event->position().toPoint(),
                                       event->globalPosition().toPoint(), event->modifiers());
                contextMenuEvent(&menu);
            }
            break;
        case QEvent::TabletMove:
            if (event->buttons() & Qt::LeftButton)
                move(event->position());
            break;
        case QEvent::TabletRelease:
            if (event->button() == Qt::LeftButton)
                release(event->position());
            break;
        default:
            break;
    }
    event->accept();
}

void KeyArea::press(const QPointF& pos, Qt::KeyboardModifiers modifiers) {
    setFocus();
    const bool shift = modifiers & Qt::ShiftModifier;
    if (pos.y() < kRuler) {
        m_drag = Drag::Scrub;
        setCurrentTime(axis().snap(timeAt(pos.x())));
        return;
    }
    const int row = rowAt(pos.y());
    if (row >= 0 && pos.x() < kNames) {
        const Row& r = m_rows.rows()[row];
        if (r.kind == Row::Kind::Limb) {
            setLimbCollapsed(r.limb, !limbCollapsed(r.limb));
        } else if (r.kind == Row::Kind::Joint) {
            setSelectedJoint(r.joint);
            emit jointPicked(r.joint);
        }
        return;
    }
    const std::vector<document::KeyRef> hit = keysAt(pos);
    if (hit.empty()) {
        // Empty space: a box selection starts (Shift adds to the selection).
        m_drag = Drag::Box;
        m_boxStart = m_boxEnd = pos;
        m_boxBase = shift ? m_selection : std::vector<document::KeyRef>{};
        if (!shift)
            setSelection({});
        update();
        return;
    }
    const bool allSelected =
        std::ranges::all_of(hit, [&](const auto& key) { return selected(key); });
    if (shift) {
        std::vector<document::KeyRef> keys = m_selection;
        if (allSelected)
            std::erase_if(
                keys, [&](const auto& key) { return std::ranges::find(hit, key) != hit.end(); });
        else
            keys.insert(keys.end(), hit.begin(), hit.end());
        setSelection(std::move(keys));
        if (allSelected)
            return;  // a toggled-off key is not dragged
    } else if (!allSelected) {
        setSelection(hit);
    }
    m_drag = Drag::Keys;
    m_dragStartTime = axis().snap(timeAt(pos.x()));
    m_dragApplied = 0.0;
    m_dragId = m_document.beginDrag();
}

void KeyArea::move(const QPointF& pos) {
    if (m_drag == Drag::Scrub) {
        setCurrentTime(axis().snap(timeAt(pos.x())));
    } else if (m_drag == Drag::Box) {
        m_boxEnd = pos;
        update();
    } else if (m_drag == Drag::Keys) {
        const double offset = axis().snap(timeAt(pos.x())) - m_dragStartTime - m_dragApplied;
        if (std::abs(offset) < 1e-9)
            return;
        std::vector<document::KeyRef> moved;
        if (m_runner.run(tr("Move Keys"), [&]() -> Result<void> {
                auto result = m_document.moveKeys(m_selection, offset, m_dragId);
                if (!result)
                    return std::unexpected(result.error());
                moved = std::move(*result);
                return {};
            })) {
            setSelection(std::move(moved));
            m_dragApplied += offset;
        }
    }
}

void KeyArea::release(const QPointF& pos) {
    if (m_drag == Drag::Box) {
        m_boxEnd = pos;
        const QRectF box = QRectF(m_boxStart, m_boxEnd).normalized().adjusted(-2, -2, 2, 2);
        std::vector<document::KeyRef> keys = m_boxBase;
        for (const document::KeyRef& key : allKeys())
            if (box.contains(keyPosition(key)) && keyPosition(key).y() >= kRuler)
                keys.push_back(key);
        m_drag = Drag::None;
        setSelection(std::move(keys));
        update();
        return;
    }
    m_drag = Drag::None;
}

void KeyArea::wheelEvent(QWheelEvent* event) {
    const double notches = event->angleDelta().y() / 120.0;
    if (event->modifiers() & Qt::ControlModifier) {
        // Ctrl + wheel zooms time about the pointer, as in Blender's dope sheet.
        zoom(std::pow(1.25, notches), timeAt(event->position().x()));
    } else if ((event->modifiers() & Qt::ShiftModifier) || event->angleDelta().x() != 0) {
        // Shift + wheel, or a sideways wheel, pans time.
        const double pan =
            event->angleDelta().x() != 0 ? -event->angleDelta().x() / 120.0 : -notches;
        axis().pan(0.1 * pan);
        invalidate();
    } else {
        setScrollOffset(m_scroll - int(notches * 3 * kRow));
    }
    event->accept();
}

}  // namespace inkrig::studio
