#pragma once

#include <set>
#include <vector>

#include "inkrig/document/document.h"

namespace inkrig::studio {

/// The key area's time axis: which seconds are in view and where on screen they are. The view
/// is the whole clip (at least 2 s) until zoomed; zoomed, it spans from ten frames to the whole
/// clip. No widget: the key area gives it the clip and the track's pixels before asking.
class TimeAxis {
public:
    /// The clip's length (s) and frame rate, which set the view's bounds and the snapping.
    void setClip(double length, double framesPerSecond);
    /// Where the track is drawn: x of the view's first second, and its width (at least 1).
    void setTrack(double left, double width);

    double wholeLength() const;
    double visibleLength() const;
    double viewStart() const;
    bool zoomed() const { return m_viewLength > 0.0; }

    double xAt(double time) const;
    /// The time at x, never before 0.
    double timeAt(double x) const;
    /// The nearest frame's time, never before 0.
    double snap(double time) const;

    /// Zooms by `factor` (> 1 closer), keeping `aroundTime` where it is on screen.
    void zoom(double factor, double aroundTime);
    /// Moves the view by `fraction` of its length (negative: earlier), within the clip.
    void pan(double fraction);
    void showWholeClip();
    /// Zoomed in, pages along so that `time` is in view (playing, stepping): true when the view
    /// moved.
    bool follow(double time);

    /// The ruler's ticks in view: a tick every frame when frames are at least 6 pixels apart,
    /// else every few frames; `second` marks whole seconds, which carry a number.
    struct Tick {
        int frame = 0;
        double x = 0.0;
        bool second = false;
    };
    std::vector<Tick> ticks() const;

private:
    double m_length = 0.0;
    double m_fps = 30.0;
    double m_left = 0.0;
    double m_width = 1.0;
    double m_viewStart = 0.0;   // seconds at the left edge when zoomed
    double m_viewLength = 0.0;  // seconds across when zoomed; 0: the whole clip
};

/// The key area's rows for the first shape's skeleton: the root's translation, the root joint,
/// then every limb's header row followed by its joints' rows. A joint continues its parent's
/// limb when it is the parent's first child (the joint names' rule); a folded limb shows its
/// joints' keys on its header row.
class KeyRows {
public:
    struct Row {
        enum class Kind { RootTranslation, Joint, Limb } kind = Kind::RootTranslation;
        int joint = -1;  ///< Joint rows
        int limb = 0;    ///< Limb rows, and the limb of a Joint row
    };

    /// Rebuilds the rows for joints with these parents (parents[0] is the root's, -1). Folded
    /// limbs stay folded while they exist.
    void rebuild(const std::vector<int>& parents);

    const std::vector<Row>& rows() const { return m_rows; }
    const std::vector<int>& limbOfJoint() const { return m_limbOf; }
    int limbCount() const { return m_limbs; }
    bool collapsed(int limb) const { return m_collapsed.contains(limb); }
    /// Folds or unfolds a limb: false when nothing changed (no such limb, or already so).
    bool setCollapsed(int limb, bool collapsed);

    /// The visible row showing a key: its joint's row, or its limb's header when folded; the
    /// root translation's for joint −1.
    int rowOfKey(const document::KeyRef& key) const;
    /// The header row of a limb, or −1.
    int headerRow(int limb) const;

private:
    std::vector<int> m_parents;
    std::vector<int> m_limbOf;
    int m_limbs = 0;
    std::set<int> m_collapsed;
    std::vector<Row> m_rows;
    std::vector<int> m_rowOfJoint;  // visible row per joint (its header when folded)
};

}  // namespace inkrig::studio
