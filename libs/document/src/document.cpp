// The document: its undo steps (one command that swaps two immutable states, merged by drag
// id), the checks its commands share, and opening and saving. The commands are in
// document_strokes.cpp, document_joints.cpp and document_keys.cpp.

#include "inkrig/document/document.h"

#include <algorithm>

#include <QUndoCommand>

#include "document_edits.h"
#include "inkrig/document/document_files.h"
#include "inkrig/document/project_file.h"

namespace inkrig::document {

namespace {

// True when two states hold the same user data by value (the derived parts follow from it).
bool sameUserData(const DocumentState& a, const DocumentState& b) {
    return *a.strokes == *b.strokes && *a.inflation == *b.inflation &&
           *a.rigParams == *b.rigParams && *a.jointEdits == *b.jointEdits &&
           *a.pieceEdits == *b.pieceEdits && *a.poses == *b.poses && *a.animation == *b.animation &&
           *a.motion == *b.motion && a.stale == b.stale;
}

}  // namespace

namespace detail {

// One undo step: the document's state before and after. Undo and redo install one or the
// other; the removed stroke, the old skeleton, the previous pose live in `m_before`.
class DocumentCommand final : public QUndoCommand {
public:
    DocumentCommand(Document& document, CommandId id, const QString& text, DocumentState before,
                    DocumentState after, DragId drag)
        : QUndoCommand(text),
          m_document(document),
          m_id(id),
          m_drag(drag),
          m_before(std::move(before)),
          m_after(std::move(after)) {}

    // Only the steps of a drag merge, so each command kind has its id only then.
    int id() const override { return m_drag != 0 ? static_cast<int>(m_id) : -1; }

    bool mergeWith(const QUndoCommand* other) override {
        const auto* next = static_cast<const DocumentCommand*>(other);
        if (next->m_drag != m_drag)
            return false;
        m_after = next->m_after;
        setObsolete(sameUserData(m_before, m_after));
        return true;
    }

    void redo() override { m_document.applyState(m_after, changesBetween(m_before, m_after)); }
    void undo() override { m_document.applyState(m_before, changesBetween(m_after, m_before)); }

private:
    Document& m_document;
    CommandId m_id;
    DragId m_drag;
    DocumentState m_before;
    DocumentState m_after;
};

}  // namespace detail

using detail::DocumentCommand;
using detail::invalidEdit;
using detail::share;

Document::Document(QObject* parent) : QObject(parent), m_state(DocumentState::empty()) {}

Document::~Document() {
    // The commands refer to the document: delete them while it is still whole.
    m_undoStack.clear();
}

void Document::applyState(const DocumentState& state, Changes changes) {
    m_state = state;
    if (changes)
        emit changed(changes);
}

void Document::setFilePath(const QString& path) {
    if (path == m_filePath)
        return;
    m_filePath = path;
    emit filePathChanged(path);
}

Result<void> Document::push(const detail::UndoEntry& entry, Result<DocumentState> after,
                            DragId drag, const std::vector<rig::DroppedJointEdit>& dropped) {
    if (!after)
        return std::unexpected(after.error());
    if (sameUserData(m_state, *after) && after->model == m_state.model &&
        after->rigs == m_state.rigs)
        return {};
    m_undoStack.push(
        new DocumentCommand(*this, entry.id, entry.text, m_state, std::move(*after), drag));
    if (!dropped.empty()) {
        QStringList reasons;
        for (const auto& edit : dropped)
            reasons << QString::fromStdString(edit.reason);
        emit editsDropped(reasons);
    }
    return {};
}

QString Document::jointName(int shape, int joint) const {
    return QString::fromStdString((*m_state.rigs)[shape].skeleton.joints[joint].name);
}

Result<void> Document::checkSkeletonCurrent() const {
    if (m_state.stale <= Stage::Skeleton)
        return invalidEdit("the skeleton is out of date; rebuild the surface first");
    return {};
}

Result<void> Document::checkJoint(int shape, int joint) const {
    if (shape < 0 || shape >= static_cast<int>(m_state.rigs->size()) || joint < 0 ||
        joint >= static_cast<int>((*m_state.rigs)[shape].skeleton.joints.size()))
        return invalidEdit(
            QStringLiteral("there is no joint %1 in shape %2").arg(joint).arg(shape));
    return {};
}

Result<void> Document::checkEditableJoint(int shape, int joint) const {
    if (auto current = checkSkeletonCurrent(); !current)
        return current;
    return checkJoint(shape, joint);
}

Result<DocumentState> Document::withStrokes(std::vector<Stroke> strokes, Stage from,
                                            std::vector<rig::DroppedJointEdit>& dropped) const {
    DocumentState state = m_state;
    for (const Stroke& stroke : strokes)
        state.nextStrokeId = std::max(state.nextStrokeId, stroke.id + 1);
    state.strokes = share(std::move(strokes));
    if (!m_liveUpdate) {
        state.stale = std::min(state.stale, from);
        return state;
    }
    return recompute(std::move(state), from, &dropped);
}

Result<DocumentState> Document::withSkeletonInputs(
    DocumentState state, std::vector<rig::DroppedJointEdit>& dropped) const {
    if (!m_liveUpdate) {
        state.stale = std::min(state.stale, Stage::Skeleton);
        return state;
    }
    return recompute(std::move(state), Stage::Skeleton, &dropped);
}

Result<DocumentState> Document::withJointEdits(std::vector<rig::JointEdit> edits) const {
    DocumentState state = m_state;
    state.jointEdits = share(std::move(edits));
    std::vector<rig::DroppedJointEdit> dropped;
    auto after = recompute(std::move(state), Stage::Skeleton, &dropped);
    if (after && !dropped.empty())
        return fail(ErrorCode::InvalidEdit, dropped.front().reason);
    return after;
}

Result<std::vector<std::string>> Document::resetTo(const Project& project) {
    std::vector<std::string> warnings;
    auto state = stateOfProject(project, &warnings);
    if (!state)
        return std::unexpected(state.error());
    resetToState(std::move(*state));
    return warnings;
}

void Document::resetToState(DocumentState state) {
    m_undoStack.clear();
    const Changes changes = changesBetween(m_state, state) | Change::Stale;
    applyState(state, changes);
    m_undoStack.setClean();
}

Result<void> Document::save(const QString& path) {
    if (auto saved = saveProjectFile(project(), path); !saved)
        return saved;
    m_undoStack.setClean();
    setFilePath(path);
    return {};
}

Result<std::vector<std::string>> Document::open(const QString& path) {
    auto opened = loadProject(path);
    if (!opened)
        return std::unexpected(opened.error());
    resetToState(std::move(opened->state));
    setFilePath(path);
    return std::move(opened->warnings);
}

Result<std::vector<std::string>> Document::restoreRecovery(const QString& path) {
    auto opened = loadProject(path);
    if (!opened)
        return std::unexpected(opened.error());
    resetToState(std::move(opened->state));
    // A clean index that no step reaches: the document counts as modified until saved.
    m_undoStack.resetClean();
    setFilePath(opened->recoveryOf);
    return std::move(opened->warnings);
}

}  // namespace inkrig::document
