#include "timeline_widget.h"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "command_runner.h"

namespace inkrig::studio {

KeyArea::KeyArea(document::Document& document, CommandRunner& runner, QWidget* parent)
    : QWidget(parent), m_document(document), m_runner(runner) {
    setFocusPolicy(Qt::StrongFocus);
    setMinimumHeight(kRuler + kRow);
    connect(&m_document, &document::Document::changed, this, [this] {
        // Keys may have gone: keep only the selection that still exists.
        const auto& clip = m_document.animation();
        std::erase_if(m_selection, [&](const document::KeyRef& key) {
            const size_t size = key.joint < 0 ? clip.rootTranslation.size()
                                : key.joint < int(clip.rotations.size())
                                    ? clip.rotations[key.joint].size()
                                    : 0;
            return key.index >= size;
        });
        update();
    });
}

double KeyArea::visibleLength() const {
    return std::max(m_document.animation().length, 2.0);
}

double KeyArea::xAt(double time) const {
    return kNames + 8 + time / visibleLength() * std::max(1, width() - kNames - 16);
}

double KeyArea::timeAt(double x) const {
    return std::max(0.0, (x - kNames - 8) / std::max(1, width() - kNames - 16) * visibleLength());
}

double KeyArea::snap(double time) const {
    const double fps =
        m_document.animation().rotations.empty() ? 30.0 : m_document.animation().framesPerSecond;
    return std::max(0.0, std::round(time * fps) / fps);
}

void KeyArea::setCurrentTime(double time) {
    m_time = std::max(0.0, time);
    emit currentTimeChanged(m_time);
    update();
}

QPointF KeyArea::keyPosition(const document::KeyRef& key) const {
    const auto& clip = m_document.animation();
    const double time = key.joint < 0 ? clip.rootTranslation.keys()[key.index].time
                                      : clip.rotations[key.joint].keys()[key.index].time;
    const int row = key.joint < 0 ? 0 : key.joint + 1;
    return {xAt(time), kRuler + row * kRow + kRow / 2.0};
}

std::optional<document::KeyRef> KeyArea::keyAt(const QPointF& pos) const {
    const auto& clip = m_document.animation();
    const int row = static_cast<int>(std::floor((pos.y() - kRuler) / kRow));
    if (row < 0 || row > static_cast<int>(clip.rotations.size()))
        return std::nullopt;
    const int joint = row - 1;
    const size_t count = joint < 0 ? clip.rootTranslation.size() : clip.rotations[joint].size();
    for (size_t i = 0; i < count; ++i) {
        const document::KeyRef key{joint, i};
        if (std::abs(keyPosition(key).x() - pos.x()) <= 6.0)
            return key;
    }
    return std::nullopt;
}

void KeyArea::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), QColor(42, 44, 50));
    const auto& clip = m_document.animation();
    const double fps = clip.rotations.empty() ? 30.0 : clip.framesPerSecond;
    // Ruler: a tick every frame when there is room, numbers every second.
    painter.fillRect(QRect(0, 0, width(), kRuler), QColor(58, 60, 68));
    painter.setPen(QColor(160, 160, 170));
    const double pixelsPerFrame = (xAt(1.0) - xAt(0.0)) / fps;
    const int every =
        std::max(1, static_cast<int>(std::ceil(6.0 / std::max(pixelsPerFrame, 1e-6))));
    for (int f = 0; f / fps <= visibleLength() + 1e-9; f += every) {
        const double x = xAt(f / fps);
        const bool second = std::abs(std::fmod(f, fps)) < 1e-6;
        painter.drawLine(QPointF(x, kRuler - (second ? 10 : 4)), QPointF(x, kRuler));
        if (second)
            painter.drawText(QPointF(x + 2, 11), QString::number(f));
    }
    // Rows: the root's translation, then a row per joint.
    const auto& rigs = m_document.rigs();
    const int joints = rigs.empty() ? 0 : static_cast<int>(rigs.front().skeleton.joints.size());
    for (int row = 0; row <= joints; ++row) {
        const int y = kRuler + row * kRow;
        if (row - 1 == m_joint)
            painter.fillRect(QRect(0, y, width(), kRow), QColor(70, 74, 90));
        painter.setPen(QColor(200, 200, 210));
        const QString name =
            row == 0 ? tr("root translation")
                     : QString::fromStdString(rigs.front().skeleton.joints[row - 1].name);
        painter.drawText(QRect(6, y, kNames - 6, kRow), Qt::AlignVCenter, name);
        painter.setPen(QColor(60, 62, 70));
        painter.drawLine(0, y + kRow, width(), y + kRow);
    }
    // Keys as diamonds; selected ones bright.
    painter.setRenderHint(QPainter::Antialiasing);
    auto diamond = [&](const document::KeyRef& key) {
        const QPointF c = keyPosition(key);
        const bool selected = std::ranges::find(m_selection, key) != m_selection.end();
        painter.setPen(QColor(20, 20, 20));
        painter.setBrush(selected ? QColor(255, 200, 60) : QColor(220, 220, 220));
        painter.drawPolygon(QPolygonF{c + QPointF(0, -5), c + QPointF(5, 0), c + QPointF(0, 5),
                                      c + QPointF(-5, 0)});
    };
    for (size_t i = 0; i < clip.rootTranslation.size(); ++i)
        diamond({-1, i});
    for (int j = 0; j < static_cast<int>(clip.rotations.size()); ++j)
        for (size_t i = 0; i < clip.rotations[j].size(); ++i)
            diamond({j, i});
    // The current time.
    painter.setPen(QPen(QColor(90, 160, 255), 2));
    painter.drawLine(QPointF(xAt(m_time), 0), QPointF(xAt(m_time), height()));
}

void KeyArea::mousePressEvent(QMouseEvent* event) {
    setFocus();
    const QPointF pos = event->position();
    if (pos.y() < kRuler) {
        m_drag = Drag::Scrub;
        setCurrentTime(snap(timeAt(pos.x())));
        return;
    }
    const auto key = keyAt(pos);
    if (!key) {
        if (!(event->modifiers() & Qt::ShiftModifier))
            m_selection.clear();
        update();
        return;
    }
    if (event->modifiers() & Qt::ShiftModifier) {
        m_selection.push_back(*key);
    } else if (std::ranges::find(m_selection, *key) == m_selection.end()) {
        m_selection = {*key};
    }
    m_drag = Drag::Keys;
    m_dragStartTime = snap(timeAt(pos.x()));
    m_dragApplied = 0.0;
    m_dragId = m_document.beginDrag();
    update();
}

void KeyArea::mouseMoveEvent(QMouseEvent* event) {
    const QPointF pos = event->position();
    if (m_drag == Drag::Scrub) {
        setCurrentTime(snap(timeAt(pos.x())));
    } else if (m_drag == Drag::Keys) {
        const double offset = snap(timeAt(pos.x())) - m_dragStartTime - m_dragApplied;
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
            m_selection = moved;
            m_dragApplied += offset;
        }
    }
}

void KeyArea::mouseReleaseEvent(QMouseEvent*) {
    m_drag = Drag::None;
}

void KeyArea::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_I) {
        std::vector<int> joints;
        const auto& rigs = m_document.rigs();
        if (m_joint >= 0) {
            joints.push_back(m_joint);
        } else if (!rigs.empty()) {
            for (int j = 0; j < static_cast<int>(rigs.front().skeleton.joints.size()); ++j)
                joints.push_back(j);
        }
        m_runner.run(tr("Insert Keyframe"),
                     [&] { return m_document.insertKeys(joints, m_joint < 0, snap(m_time)); });
    } else if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
        if (!m_selection.empty() &&
            m_runner.run(tr("Delete Keys"), [&] { return m_document.removeKeys(m_selection); }))
            m_selection.clear();
    } else {
        QWidget::keyPressEvent(event);
        return;
    }
    event->accept();
}

TimelineWidget::TimelineWidget(document::Document& document, CommandRunner& runner, QWidget* parent)
    : QWidget(parent), m_document(document), m_runner(runner) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* bar = new QHBoxLayout;
    auto* back = new QPushButton(tr("◀ Frame"));
    m_play = new QPushButton(tr("Play"));
    auto* forward = new QPushButton(tr("Frame ▶"));
    m_loop = new QCheckBox(tr("Loop"));
    m_fps = new QDoubleSpinBox;
    m_fps->setRange(1, 240);
    m_fps->setSuffix(tr(" fps"));
    m_fps->setKeyboardTracking(false);
    m_length = new QDoubleSpinBox;
    m_length->setRange(0, 3600);
    m_length->setDecimals(2);
    m_length->setSuffix(tr(" s"));
    m_length->setKeyboardTracking(false);
    for (QWidget* w : std::initializer_list<QWidget*>{back, m_play, forward, m_loop})
        bar->addWidget(w);
    bar->addStretch();
    bar->addWidget(new QLabel(tr("Rate")));
    bar->addWidget(m_fps);
    bar->addWidget(new QLabel(tr("Length")));
    bar->addWidget(m_length);
    layout->addLayout(bar);
    m_keys = new KeyArea(document, runner, this);
    auto* scroll = new QScrollArea;
    scroll->setWidget(m_keys);
    scroll->setWidgetResizable(true);  // as wide as the dock; as tall as its rows
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMinimumHeight(KeyArea::kRuler + 5 * KeyArea::kRow);
    layout->addWidget(scroll, 1);

    connect(back, &QPushButton::clicked, this, [this] { step(-1); });
    connect(forward, &QPushButton::clicked, this, [this] { step(1); });
    connect(m_play, &QPushButton::clicked, this, [this] { setPlaying(!playing()); });
    connect(m_loop, &QCheckBox::toggled, this, &TimelineWidget::applyTiming);
    connect(m_fps, &QDoubleSpinBox::valueChanged, this, &TimelineWidget::applyTiming);
    connect(m_length, &QDoubleSpinBox::valueChanged, this, &TimelineWidget::applyTiming);
    connect(m_keys, &KeyArea::currentTimeChanged, this, &TimelineWidget::currentTimeChanged);
    connect(&m_document, &document::Document::changed, this, &TimelineWidget::refresh);
    // Real time: each tick moves by the time that passed, whatever the timer's jitter.
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, [this] {
        const qint64 now = QDateTime::currentMSecsSinceEpoch();
        const auto& clip = m_document.animation();
        double time = m_keys->currentTime() + (now - m_lastTick) / 1000.0;
        m_lastTick = now;
        if (time > clip.length) {
            if (clip.looping && clip.length > 0)
                time = std::fmod(time, clip.length);
            else {
                time = clip.length;
                setPlaying(false);
            }
        }
        m_keys->setCurrentTime(time);
    });
    refresh();
}

void TimelineWidget::setPlaying(bool playing) {
    if (playing == this->playing())
        return;
    if (playing && m_document.animation().rotations.empty())
        return;
    if (playing) {
        m_lastTick = QDateTime::currentMSecsSinceEpoch();
        m_timer.start(static_cast<int>(1000.0 / m_document.animation().framesPerSecond));
    } else {
        m_timer.stop();
    }
    m_play->setText(playing ? tr("Pause") : tr("Play"));
}

void TimelineWidget::step(int frames) {
    const auto& clip = m_document.animation();
    const double fps = clip.rotations.empty() ? 30.0 : clip.framesPerSecond;
    m_keys->setCurrentTime(std::round(m_keys->currentTime() * fps + frames) / fps);
}

void TimelineWidget::refresh() {
    const QSignalBlocker a(m_fps), b(m_length), c(m_loop);
    const auto& clip = m_document.animation();
    m_fps->setValue(clip.rotations.empty() ? 30.0 : clip.framesPerSecond);
    m_length->setValue(clip.length);
    m_loop->setChecked(clip.looping);
    const auto& rigs = m_document.rigs();
    const int rows = rigs.empty() ? 1 : static_cast<int>(rigs.front().skeleton.joints.size()) + 1;
    m_keys->setMinimumHeight(KeyArea::kRuler + rows * KeyArea::kRow);
}

void TimelineWidget::applyTiming() {
    if (!m_runner.run(tr("Change Clip Timing"), [&] {
            return m_document.setClipTiming(m_fps->value(), m_length->value(), m_loop->isChecked());
        }))
        refresh();
}

}  // namespace inkrig::studio
