#pragma once

#include <vector>

#include <QPixmap>
#include <QWidget>

#include "inkrig/document/document.h"
#include "timeline_layout.h"

class QMenu;

namespace inkrig::studio {

class CommandRunner;

/// The key area of the timeline (a dope sheet): a fixed time ruler, then a row for the root's
/// translation, one for the root joint and, per limb, a header row followed by a row per joint
/// of the first shape. Keys are drawn by interpolation: a square is Constant, a diamond Linear,
/// a circle Smooth. A collapsed limb shows its keys on the header row, where pressing one
/// takes every key of the limb at that time.
///
/// Everything works by press, drag and release, so a pen does it as well as a mouse: press the
/// ruler and drag to scrub; press a key to select it (Shift toggles), drag to retime the
/// selection (one undo step, snapped to frames); press empty space and drag to box-select;
/// press a limb's header name to fold it, a joint's name to pick it for keying. Keys: I keys
/// the picked joint (every joint when none is), Delete removes, Ctrl+C / Ctrl+V copy and paste
/// at the current time, A selects all, T opens the interpolation menu, which is also the
/// context menu and the timeline's Keys button. Ctrl + wheel (or + and −) zooms time, Shift +
/// wheel pans it, Home shows the whole clip; the Keys button has these too.
class KeyArea : public QWidget {
    Q_OBJECT

public:
    KeyArea(document::Document& document, CommandRunner& runner, QWidget* parent = nullptr);

    double currentTime() const { return m_time; }
    void setCurrentTime(double time);
    const std::vector<document::KeyRef>& selection() const { return m_selection; }
    void setSelection(std::vector<document::KeyRef> keys);
    void selectAll();
    int selectedJoint() const { return m_joint; }
    void setSelectedJoint(int joint);

    /// The limb of every joint of the first shape (0 for the root), as the joint names count
    /// them: a joint continues its parent's limb when it is the parent's first child.
    const std::vector<int>& limbOfJoint() const { return m_rows.limbOfJoint(); }
    int limbCount() const { return m_rows.limbCount(); }
    bool limbCollapsed(int limb) const { return m_rows.collapsed(limb); }
    void setLimbCollapsed(int limb, bool collapsed);

    /// Where a key is drawn (for tests): the centre of its mark, on its limb's header row when
    /// the limb is collapsed.
    QPointF keyPosition(const document::KeyRef& key) const;
    /// The centre of a limb's header name (for tests).
    QPointF limbHeaderPosition(int limb) const;
    double timeAt(double x) const;
    double xAt(double time) const;
    /// The time range in view: all of the clip (at least 2 s) until zoomed.
    double viewStart() const;
    double visibleLength() const;
    /// Zooms time by `factor` (> 1 closer) keeping `aroundTime` where it is on screen; from ten
    /// frames across to the whole clip. Ctrl + wheel, + and − do it; Shift + wheel pans.
    void zoom(double factor, double aroundTime);
    /// The whole clip in view again (Home).
    void showWholeClip();

    /// The height of every row, and the vertical scroll offset of the rows under the ruler.
    int contentHeight() const;
    int scrollOffset() const { return m_scroll; }
    void setScrollOffset(int offset);

    // Editing the selection; each is one undo step, refused with a message when it does not
    // apply (nothing selected, nothing copied).
    void insertKeys();
    void deleteSelection();
    void copySelection();
    void paste();
    void setSelectionInterpolation(anim::Interpolation interpolation);
    bool hasCopiedKeys() const { return !m_clipboard.empty(); }
    /// The Keys menu: insert, delete, copy, paste, select all and interpolation.
    void fillKeyMenu(QMenu& menu);

    static constexpr int kRuler = 22;
    static constexpr int kRow = 18;
    static constexpr int kNames = 150;

signals:
    void currentTimeChanged(double time);
    void selectionChanged();
    /// A joint's name was pressed.
    void jointPicked(int joint);
    void contentHeightChanged();
    void scrollOffsetChanged(int offset);

protected:
    bool event(QEvent* event) override;
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void tabletEvent(QTabletEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    using Row = KeyRows::Row;

    void press(const QPointF& pos, Qt::KeyboardModifiers modifiers);
    void move(const QPointF& pos);
    void release(const QPointF& pos);
    void documentChanged(document::Changes changes);
    void rebuildRows();
    void invalidate();
    void paintKeys(QPainter& painter);
    /// The time axis, told the clip and the track's width as they are now.
    const TimeAxis& axis() const;
    TimeAxis& axis();
    int rowTop(int row) const { return kRuler + row * kRow - m_scroll; }
    int rowAt(double y) const;
    /// The visible row showing a key: its joint's row, or its limb's header when folded.
    int rowOfKey(const document::KeyRef& key) const;
    double keyTime(const document::KeyRef& key) const;
    /// The keys under a point: one on a track row, every key of the limb at that time on a
    /// folded limb's header.
    std::vector<document::KeyRef> keysAt(const QPointF& pos) const;
    std::vector<document::KeyRef> allKeys() const;
    bool selected(const document::KeyRef& key) const;

    document::Document& m_document;
    CommandRunner& m_runner;
    double m_time = 0.0;
    int m_joint = -1;
    std::vector<document::KeyRef> m_selection;
    document::KeyClipboard m_clipboard;

    KeyRows m_rows;
    int m_scroll = 0;
    mutable TimeAxis m_axis;

    // Rows and keys change far less often than the time: they are drawn once into a picture,
    // and scrubbing only draws the cursor over it.
    QPixmap m_cache;
    bool m_cacheValid = false;

    enum class Drag { None, Scrub, Keys, Box } m_drag = Drag::None;
    double m_dragStartTime = 0.0;
    double m_dragApplied = 0.0;
    document::DragId m_dragId = 0;
    QPointF m_boxStart, m_boxEnd;
    std::vector<document::KeyRef> m_boxBase;  ///< the selection a Shift box adds to
};

}  // namespace inkrig::studio
