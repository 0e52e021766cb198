#pragma once

#include <vector>

#include <QTimer>
#include <QWidget>

#include "inkrig/document/document.h"

class QCheckBox;
class QDoubleSpinBox;
class QPushButton;
class QSpinBox;

namespace inkrig::studio {

class CommandRunner;

/// The key area of the timeline: a time ruler, a row per joint of the first shape with its keys
/// as diamonds, and the current-time cursor. Press on the ruler and drag to scrub; press a
/// diamond to select it (Shift adds), drag to retime the selection (one undo step, snapped to
/// frames); I keys the selected joint (every joint when none is), Delete removes the selected
/// keys. Everything works by press, drag and release, so a pen does it as well as a mouse.
class KeyArea : public QWidget {
    Q_OBJECT

public:
    KeyArea(document::Document& document, CommandRunner& runner, QWidget* parent = nullptr);

    double currentTime() const { return m_time; }
    void setCurrentTime(double time);
    const std::vector<document::KeyRef>& selection() const { return m_selection; }
    void setSelectedJoint(int joint) { m_joint = joint; }
    /// Where a key is drawn (for tests): the centre of its diamond.
    QPointF keyPosition(const document::KeyRef& key) const;
    double timeAt(double x) const;
    double xAt(double time) const;

    static constexpr int kRuler = 22;
    static constexpr int kRow = 18;
    static constexpr int kNames = 130;

signals:
    void currentTimeChanged(double time);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    double visibleLength() const;
    double snap(double time) const;
    std::optional<document::KeyRef> keyAt(const QPointF& pos) const;

    document::Document& m_document;
    CommandRunner& m_runner;
    double m_time = 0.0;
    int m_joint = -1;
    std::vector<document::KeyRef> m_selection;
    enum class Drag { None, Scrub, Keys } m_drag = Drag::None;
    double m_dragStartTime = 0.0;
    double m_dragApplied = 0.0;
    document::DragId m_dragId = 0;
};

/// The timeline dock: transport (play/pause, loop, step), frame rate and length, and the key
/// area. Playing advances the time at the clip's frame rate, in real time.
class TimelineWidget : public QWidget {
    Q_OBJECT

public:
    TimelineWidget(document::Document& document, CommandRunner& runner, QWidget* parent = nullptr);

    KeyArea& keys() { return *m_keys; }
    bool playing() const { return m_timer.isActive(); }
    void setPlaying(bool playing);
    void step(int frames);

signals:
    void currentTimeChanged(double time);

private:
    void refresh();
    void applyTiming();

    document::Document& m_document;
    CommandRunner& m_runner;
    KeyArea* m_keys;
    QPushButton* m_play;
    QCheckBox* m_loop;
    QDoubleSpinBox* m_fps;
    QDoubleSpinBox* m_length;
    QTimer m_timer;
    qint64 m_lastTick = 0;
};

}  // namespace inkrig::studio
