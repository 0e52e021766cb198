// The key area's commands on the selection: insert, delete, copy, paste and interpolation, the
// Keys menu that offers them, and their keys.
#include "key_area.h"

#include <algorithm>

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>

#include "command_runner.h"

namespace inkrig::studio {
namespace {

QString interpolationName(anim::Interpolation interpolation) {
    switch (interpolation) {
        case anim::Interpolation::Constant:
            return KeyArea::tr("Constant");
        case anim::Interpolation::Linear:
            return KeyArea::tr("Linear");
        case anim::Interpolation::Smooth:
            return KeyArea::tr("Smooth");
    }
    return {};
}

}  // namespace

void KeyArea::insertKeys() {
    std::vector<int> joints;
    if (m_joint >= 0) {
        joints.push_back(m_joint);
    } else if (!m_document.rigs().empty()) {
        for (int j = 0; j < int(m_document.rigs().front().skeleton.joints.size()); ++j)
            joints.push_back(j);
    }
    m_runner.run(tr("Insert Keyframe"),
                 [&] { return m_document.insertKeys(joints, m_joint < 0, axis().snap(m_time)); });
}

void KeyArea::deleteSelection() {
    if (m_runner.run(tr("Delete Keys"), [&] { return m_document.removeKeys(m_selection); }))
        setSelection({});
}

void KeyArea::copySelection() {
    if (m_selection.empty()) {
        m_runner.run(tr("Copy Keys"), []() -> Result<void> {
            return std::unexpected(Error{ErrorCode::InvalidEdit, "select the keys to copy"});
        });
        return;
    }
    // The selected keys themselves, relative to the earliest one, so that pasting puts that
    // one at the current time.
    const auto& clip = m_document.animation();
    double start = keyTime(m_selection.front());
    for (const auto& key : m_selection)
        start = std::min(start, keyTime(key));
    document::KeyClipboard copied;
    copied.rotations.resize(clip.rotations.size());
    for (const auto& key : m_selection) {
        if (key.joint < 0) {
            auto k = clip.rootTranslation.keys()[key.index];
            k.time -= start;
            copied.root.push_back(k);
        } else {
            auto k = clip.rotations[key.joint].keys()[key.index];
            k.time -= start;
            copied.rotations[key.joint].push_back(k);
        }
    }
    m_clipboard = std::move(copied);
}

void KeyArea::paste() {
    m_runner.run(tr("Paste Keys"),
                 [&] { return m_document.pasteKeys(m_clipboard, axis().snap(m_time)); });
}

void KeyArea::setSelectionInterpolation(anim::Interpolation interpolation) {
    m_runner.run(tr("Set Interpolation"),
                 [&] { return m_document.setKeyInterpolation(m_selection, interpolation); });
}

void KeyArea::fillKeyMenu(QMenu& menu) {
    const bool any = !m_selection.empty();
    menu.addAction(tr("Insert Key"), QKeySequence(Qt::Key_I), this, &KeyArea::insertKeys);
    menu.addAction(tr("Delete Keys"), QKeySequence::Delete, this, &KeyArea::deleteSelection)
        ->setEnabled(any);
    menu.addSeparator();
    menu.addAction(tr("Copy Keys"), QKeySequence::Copy, this, &KeyArea::copySelection)
        ->setEnabled(any);
    menu.addAction(tr("Paste Keys"), QKeySequence::Paste, this, &KeyArea::paste)
        ->setEnabled(hasCopiedKeys());
    menu.addAction(tr("Select All Keys"), QKeySequence(Qt::Key_A), this, &KeyArea::selectAll);
    menu.addSeparator();
    menu.addAction(tr("Zoom In on the Cursor"), QKeySequence(Qt::Key_Plus), this,
                   [this] { zoom(2.0, m_time); });
    menu.addAction(tr("Zoom Out"), QKeySequence(Qt::Key_Minus), this,
                   [this] { zoom(0.5, m_time); });
    menu.addAction(tr("Show the Whole Clip"), QKeySequence(Qt::Key_Home), this,
                   &KeyArea::showWholeClip);
    menu.addSeparator();
    // The interpolation the selection has, checked when all of it agrees.
    std::optional<anim::Interpolation> common;
    bool mixed = false;
    const auto& clip = m_document.animation();
    for (const auto& key : m_selection) {
        const anim::Interpolation i =
            key.joint < 0 ? clip.rootTranslation.keys()[key.index].interpolation
                          : clip.rotations[key.joint].keys()[key.index].interpolation;
        mixed = mixed || (common && *common != i);
        common = i;
    }
    for (anim::Interpolation i : {anim::Interpolation::Constant, anim::Interpolation::Linear,
                                  anim::Interpolation::Smooth}) {
        QAction* action = menu.addAction(tr("Interpolation: %1").arg(interpolationName(i)), this,
                                         [this, i] { setSelectionInterpolation(i); });
        action->setEnabled(any);
        action->setCheckable(true);
        action->setChecked(any && !mixed && common == i);
    }
}

void KeyArea::contextMenuEvent(QContextMenuEvent* event) {
    const std::vector<document::KeyRef> hit = keysAt(event->pos());
    if (!hit.empty() && !std::ranges::all_of(hit, [&](const auto& key) { return selected(key); }))
        setSelection(hit);
    QMenu menu(this);
    fillKeyMenu(menu);
    menu.exec(event->globalPos());
}

bool KeyArea::event(QEvent* event) {
    // With the timeline focused, Home shows the whole clip rather than framing the model.
    if (event->type() == QEvent::ShortcutOverride &&
        static_cast<QKeyEvent*>(event)->key() == Qt::Key_Home) {
        event->accept();
        return true;
    }
    return QWidget::event(event);
}

void KeyArea::keyPressEvent(QKeyEvent* event) {
    if (event->matches(QKeySequence::Copy)) {
        copySelection();
    } else if (event->matches(QKeySequence::Paste)) {
        paste();
    } else if (event->key() == Qt::Key_I && event->modifiers() == Qt::NoModifier) {
        insertKeys();
    } else if (event->key() == Qt::Key_Home) {
        showWholeClip();
    } else if (event->key() == Qt::Key_Plus || event->key() == Qt::Key_Equal) {
        zoom(2.0, m_time);
    } else if (event->key() == Qt::Key_Minus) {
        zoom(0.5, m_time);
    } else if (event->key() == Qt::Key_A && event->modifiers() == Qt::NoModifier) {
        selectAll();
    } else if (event->key() == Qt::Key_T && event->modifiers() == Qt::NoModifier) {
        QMenu menu(this);
        fillKeyMenu(menu);
        menu.exec(QCursor::pos());
    } else if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
        if (!m_selection.empty())
            deleteSelection();
    } else {
        QWidget::keyPressEvent(event);
        return;
    }
    event->accept();
}

}  // namespace inkrig::studio
