#include "timeline_layout.h"

#include <algorithm>
#include <cmath>

namespace inkrig::studio {

// ---- TimeAxis

void TimeAxis::setClip(double length, double framesPerSecond) {
    m_length = length;
    m_fps = framesPerSecond > 0.0 ? framesPerSecond : 30.0;
}

void TimeAxis::setTrack(double left, double width) {
    m_left = left;
    m_width = std::max(1.0, width);
}

double TimeAxis::wholeLength() const {
    return std::max(m_length, 2.0);
}

double TimeAxis::visibleLength() const {
    return m_viewLength > 0.0 ? std::min(m_viewLength, wholeLength()) : wholeLength();
}

double TimeAxis::viewStart() const {
    return std::clamp(m_viewStart, 0.0, wholeLength() - visibleLength());
}

double TimeAxis::xAt(double time) const {
    return m_left + (time - viewStart()) / visibleLength() * m_width;
}

double TimeAxis::timeAt(double x) const {
    return std::max(0.0, viewStart() + (x - m_left) / m_width * visibleLength());
}

double TimeAxis::snap(double time) const {
    return std::max(0.0, std::round(time * m_fps) / m_fps);
}

void TimeAxis::zoom(double factor, double aroundTime) {
    // From ten frames across to the whole clip; the time under the pointer stays under it.
    const double before = visibleLength();
    const double length = std::clamp(before / factor, 10.0 / m_fps, wholeLength());
    const double fraction = (aroundTime - viewStart()) / before;
    m_viewLength = length >= wholeLength() ? 0.0 : length;
    m_viewStart = std::clamp(aroundTime - fraction * length, 0.0, wholeLength() - length);
}

void TimeAxis::pan(double fraction) {
    m_viewStart =
        std::clamp(viewStart() + fraction * visibleLength(), 0.0, wholeLength() - visibleLength());
}

void TimeAxis::showWholeClip() {
    m_viewLength = 0.0;
    m_viewStart = 0.0;
}

bool TimeAxis::follow(double time) {
    if (!zoomed() || (time >= viewStart() && time <= viewStart() + visibleLength()))
        return false;
    m_viewStart = std::clamp(time - 0.1 * visibleLength(), 0.0, wholeLength() - visibleLength());
    return true;
}

std::vector<TimeAxis::Tick> TimeAxis::ticks() const {
    const double pixelsPerFrame = (xAt(1.0) - xAt(0.0)) / m_fps;
    const int every =
        std::max(1, static_cast<int>(std::ceil(6.0 / std::max(pixelsPerFrame, 1e-6))));
    const double first = viewStart(), last = viewStart() + visibleLength();
    std::vector<Tick> ticks;
    for (int f = int(std::ceil(first * m_fps / every)) * every; f / m_fps <= last + 1e-9;
         f += every)
        ticks.push_back({f, xAt(f / m_fps), std::abs(std::fmod(f, m_fps)) < 1e-6});
    return ticks;
}

// ---- KeyRows

void KeyRows::rebuild(const std::vector<int>& parents) {
    m_parents = parents;
    const int joints = int(parents.size());
    m_limbOf.assign(joints, 0);
    std::vector<int> children(joints, 0);
    m_limbs = 0;
    for (int j = 1; j < joints; ++j) {
        const int parent = parents[j];
        const bool starts = parent <= 0 || children[parent] > 0;
        m_limbOf[j] = starts ? ++m_limbs : m_limbOf[parent];
        ++children[parent];
    }
    std::erase_if(m_collapsed, [&](int limb) { return limb > m_limbs; });

    m_rows.clear();
    m_rowOfJoint.assign(joints, 0);
    m_rows.push_back({Row::Kind::RootTranslation});
    if (joints > 0) {
        m_rowOfJoint[0] = int(m_rows.size());
        m_rows.push_back({Row::Kind::Joint, 0, 0});
    }
    for (int limb = 1; limb <= m_limbs; ++limb) {
        const int header = int(m_rows.size());
        m_rows.push_back({Row::Kind::Limb, -1, limb});
        for (int j = 1; j < joints; ++j) {
            if (m_limbOf[j] != limb)
                continue;
            if (collapsed(limb)) {
                m_rowOfJoint[j] = header;
            } else {
                m_rowOfJoint[j] = int(m_rows.size());
                m_rows.push_back({Row::Kind::Joint, j, limb});
            }
        }
    }
}

bool KeyRows::setCollapsed(int limb, bool collapse) {
    if (limb < 1 || limb > m_limbs || collapse == collapsed(limb))
        return false;
    if (collapse)
        m_collapsed.insert(limb);
    else
        m_collapsed.erase(limb);
    rebuild(m_parents);
    return true;
}

int KeyRows::rowOfKey(const document::KeyRef& key) const {
    return key.joint < 0 ? 0 : m_rowOfJoint[size_t(key.joint)];
}

int KeyRows::headerRow(int limb) const {
    for (size_t row = 0; row < m_rows.size(); ++row)
        if (m_rows[row].kind == Row::Kind::Limb && m_rows[row].limb == limb)
            return int(row);
    return -1;
}

}  // namespace inkrig::studio
