#include "timeline_widget.h"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QToolButton>
#include <QVBoxLayout>

#include "command_runner.h"

namespace inkrig::studio {

TimelineWidget::TimelineWidget(document::Document& document, CommandRunner& runner, QWidget* parent)
    : QWidget(parent), m_document(document), m_runner(runner) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* bar = new QHBoxLayout;
    auto* back = new QPushButton(tr("◀ Frame"));
    m_play = new QPushButton(tr("Play"));
    auto* forward = new QPushButton(tr("Frame ▶"));
    m_loop = new QCheckBox(tr("Loop"));
    m_autoKey = new QPushButton(tr("● Auto Key"));
    m_autoKey->setCheckable(true);
    m_autoKey->setToolTip(tr("Posing a joint keys it at the current time"));
    m_autoKey->setStyleSheet("QPushButton:checked { color: white; background: #b03030; }");
    m_keys = new KeyArea(document, runner, this);
    // The Keys menu: everything of the context menu, for a pen without a right button.
    auto* keyMenuButton = new QToolButton;
    keyMenuButton->setText(tr("Keys"));
    keyMenuButton->setPopupMode(QToolButton::InstantPopup);
    auto* keyMenu = new QMenu(keyMenuButton);
    keyMenuButton->setMenu(keyMenu);
    connect(keyMenu, &QMenu::aboutToShow, this, [this, keyMenu] {
        keyMenu->clear();
        m_keys->fillKeyMenu(*keyMenu);
    });
    m_fps = new QDoubleSpinBox;
    m_fps->setRange(1, 240);
    m_fps->setSuffix(tr(" fps"));
    m_fps->setKeyboardTracking(false);
    m_length = new QDoubleSpinBox;
    m_length->setRange(0, 3600);
    m_length->setDecimals(2);
    m_length->setSuffix(tr(" s"));
    m_length->setKeyboardTracking(false);
    for (QWidget* w :
         std::initializer_list<QWidget*>{back, m_play, forward, m_loop, m_autoKey, keyMenuButton})
        bar->addWidget(w);
    bar->addStretch();
    bar->addWidget(new QLabel(tr("Rate")));
    bar->addWidget(m_fps);
    bar->addWidget(new QLabel(tr("Length")));
    bar->addWidget(m_length);
    layout->addLayout(bar);
    auto* area = new QHBoxLayout;
    area->setSpacing(0);
    area->addWidget(m_keys, 1);
    m_scrollBar = new QScrollBar(Qt::Vertical);
    area->addWidget(m_scrollBar);
    layout->addLayout(area, 1);
    setMinimumHeight(KeyArea::kRuler + 6 * KeyArea::kRow);

    connect(back, &QPushButton::clicked, this, [this] { step(-1); });
    connect(forward, &QPushButton::clicked, this, [this] { step(1); });
    connect(m_play, &QPushButton::clicked, this, [this] { setPlaying(!playing()); });
    connect(m_loop, &QCheckBox::toggled, this, &TimelineWidget::applyTiming);
    connect(m_fps, &QDoubleSpinBox::valueChanged, this, &TimelineWidget::applyTiming);
    connect(m_length, &QDoubleSpinBox::valueChanged, this, &TimelineWidget::applyTiming);
    connect(m_keys, &KeyArea::currentTimeChanged, this, &TimelineWidget::currentTimeChanged);
    connect(m_keys, &KeyArea::contentHeightChanged, this, &TimelineWidget::updateScrollBar);
    connect(m_keys, &KeyArea::scrollOffsetChanged, m_scrollBar, &QScrollBar::setValue);
    connect(m_scrollBar, &QScrollBar::valueChanged, m_keys, &KeyArea::setScrollOffset);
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

QSize TimelineWidget::sizeHint() const {
    return {900, 40 + KeyArea::kRuler + 12 * KeyArea::kRow};
}

bool TimelineWidget::autoKey() const {
    return m_autoKey->isChecked();
}

void TimelineWidget::setAutoKey(bool on) {
    m_autoKey->setChecked(on);
}

void TimelineWidget::updateScrollBar() {
    const int visible = std::max(0, m_keys->height() - KeyArea::kRuler);
    m_scrollBar->setRange(0, std::max(0, m_keys->contentHeight() - m_keys->height()));
    m_scrollBar->setPageStep(visible);
    m_scrollBar->setSingleStep(KeyArea::kRow);
    m_scrollBar->setValue(m_keys->scrollOffset());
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
}

void TimelineWidget::applyTiming() {
    if (!m_runner.run(tr("Change Clip Timing"), [&] {
            return m_document.setClipTiming(m_fps->value(), m_length->value(), m_loop->isChecked());
        }))
        refresh();
}

}  // namespace inkrig::studio
