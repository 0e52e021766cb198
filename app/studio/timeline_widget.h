#pragma once

#include <QTimer>
#include <QWidget>

#include "inkrig/document/document.h"
#include "key_area.h"

class QCheckBox;
class QDoubleSpinBox;
class QPushButton;
class QScrollBar;

namespace inkrig::studio {

class CommandRunner;

/// The timeline dock: transport (play/pause, loop, step), auto-key, the Keys menu, frame rate
/// and length, and the key area with its scroll bar. Playing advances the time at the clip's
/// frame rate, in real time.
class TimelineWidget : public QWidget {
    Q_OBJECT

public:
    TimelineWidget(document::Document& document, CommandRunner& runner, QWidget* parent = nullptr);

    KeyArea& keys() { return *m_keys; }
    bool playing() const { return m_timer.isActive(); }
    void setPlaying(bool playing);
    void step(int frames);
    /// Auto-key: posing a joint keys it at the current time.
    bool autoKey() const;
    void setAutoKey(bool on);
    /// Room for the transport bar and a dozen rows.
    QSize sizeHint() const override;

signals:
    void currentTimeChanged(double time);

private:
    void refresh();
    void applyTiming();
    void updateScrollBar();

    document::Document& m_document;
    CommandRunner& m_runner;
    KeyArea* m_keys;
    QScrollBar* m_scrollBar;
    QPushButton* m_play;
    QPushButton* m_autoKey;
    QCheckBox* m_loop;
    QDoubleSpinBox* m_fps;
    QDoubleSpinBox* m_length;
    QTimer m_timer;
    qint64 m_lastTick = 0;
};

}  // namespace inkrig::studio
