// The document's commands on strokes and the surface.

#include "inkrig/document/document.h"

#include <algorithm>

#include "document_edits.h"
#include "inkrig/geometry/build_contours.h"

namespace inkrig::document {

using namespace detail;

// Strokes

Result<StrokeId> Document::addStroke(geometry::Outline outline) {
    if (auto valid = geometry::checkOutline(outline, "the stroke"); !valid)
        return std::unexpected(valid.error());
    const StrokeId id = m_state.nextStrokeId;
    std::vector<Stroke> strokes = *m_state.strokes;
    strokes.push_back({id, std::move(outline)});
    std::vector<rig::DroppedJointEdit> dropped;
    if (auto pushed = push(undoEntry(UndoStep::AddStroke),
                           withStrokes(std::move(strokes), Stage::Surface, dropped), 0, dropped);
        !pushed)
        return std::unexpected(pushed.error());
    return id;
}

Result<void> Document::eraseStroke(StrokeId id) {
    std::vector<Stroke> strokes = *m_state.strokes;
    const auto found = std::ranges::find(strokes, id, &Stroke::id);
    if (found == strokes.end())
        return invalidEdit(QStringLiteral("there is no stroke %1 to erase").arg(id));
    strokes.erase(found);
    std::vector<rig::DroppedJointEdit> dropped;
    return push(undoEntry(UndoStep::EraseStroke),
                withStrokes(std::move(strokes), Stage::Surface, dropped), 0, dropped);
}

Result<void> Document::editStroke(StrokeId id, geometry::Outline outline, DragId drag) {
    if (auto valid = geometry::checkOutline(outline, "the stroke"); !valid)
        return valid;
    std::vector<Stroke> strokes = *m_state.strokes;
    const auto found = std::ranges::find(strokes, id, &Stroke::id);
    if (found == strokes.end())
        return invalidEdit(QStringLiteral("there is no stroke %1 to edit").arg(id));
    found->outline = std::move(outline);
    std::vector<rig::DroppedJointEdit> dropped;
    return push(undoEntry(UndoStep::EditStroke),
                withStrokes(std::move(strokes), Stage::Surface, dropped), drag, dropped);
}

// Surface

Result<void> Document::setInflationParams(const geometry::InflationParams& params) {
    if (auto valid = geometry::validateInflationParams(params); !valid)
        return valid;
    if (params == *m_state.inflation)
        return {};
    DocumentState state = m_state;
    state.inflation = share(params);
    std::vector<rig::DroppedJointEdit> dropped;
    Result<DocumentState> after = state;
    if (m_liveUpdate)
        after = recompute(std::move(state), Stage::Surface, &dropped);
    else
        after->stale = Stage::Surface;
    return push(undoEntry(UndoStep::ChangeInflation), std::move(after), 0, dropped);
}

Result<void> Document::rebuildSurface() {
    if (m_state.stale == Stage::Current)
        return {};
    std::vector<rig::DroppedJointEdit> dropped;
    return push(undoEntry(UndoStep::RebuildSurface), recompute(m_state, m_state.stale, &dropped), 0,
                dropped);
}

}  // namespace inkrig::document
