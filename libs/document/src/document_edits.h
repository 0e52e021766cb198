#pragma once

// What the files of Document's commands share (libs/document's own; not installed).

#include <iterator>
#include <memory>
#include <vector>

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include "inkrig/base/error.h"
#include "inkrig/document/document_state.h"
#include "inkrig/geometry/types.h"

namespace inkrig::document::detail {

// Merge ids of the commands (QUndoCommand::id()), one per kind of edit: the steps of one drag
// merge when their ids are the same.
enum class CommandId : int {
    AddStroke = 1,
    EraseStroke,
    EditStroke,
    SetInflation,
    RebuildSurface,
    ComputeSkeleton,
    AddJoint,
    RemoveJoint,
    MoveJoint,
    SetJointType,
    SetJointParams,
    BindSkin,
    PoseJoint,
    ResetPose,
    SetAnimation,
    InsertKeys,
    RemoveKeys,
    MoveKeys,
    SetInterpolation,
    SetClipTiming,
    PasteKeys,
    RetargetMotion,
    AttachPiece,
};

// Every undo step the commands push, by what it says.
enum class UndoStep : int {
    AddStroke,
    EraseStroke,
    EditStroke,
    ChangeInflation,
    RebuildSurface,
    ComputeSkeleton,
    SetJointSensitivity,
    ChangeJointParameters,
    AddJoint,
    RemoveJoint,
    MoveJoint,
    MakeHinge,
    MakeBallJoint,
    FreePiece,
    AttachPiece,
    BindSkinHeat,
    BindSkinSmooth,
    BindSkinPaper,
    PoseJoint,
    MoveRoot,
    ResetPose,
    SetAnimation,
    RemoveAnimation,
    InsertKeyframe,
    DeleteKey,
    DeleteKeys,
    MoveKeys,
    SetInterpolation,
    ChangeClipTiming,
    PasteKeys,
    RetargetMotion,
    RetargetClip,
};

// The steps' merge ids and texts, one row a step in UndoStep's order (checked below). A text
// is Qt's, translated in Document's context, with %1 and %2 for what the step names.
struct UndoStepRow {
    UndoStep step;
    CommandId id;
    const char* text;
};
inline constexpr UndoStepRow kUndoSteps[] = {
    {UndoStep::AddStroke, CommandId::AddStroke,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Add Stroke")},
    {UndoStep::EraseStroke, CommandId::EraseStroke,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Erase Stroke")},
    {UndoStep::EditStroke, CommandId::EditStroke,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Edit Stroke")},
    {UndoStep::ChangeInflation, CommandId::SetInflation,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Change Inflation")},
    {UndoStep::RebuildSurface, CommandId::RebuildSurface,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Rebuild Surface")},
    {UndoStep::ComputeSkeleton, CommandId::ComputeSkeleton,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Compute Skeleton")},
    {UndoStep::SetJointSensitivity, CommandId::SetJointParams,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Set Joint Sensitivity")},
    {UndoStep::ChangeJointParameters, CommandId::SetJointParams,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Change Joint Parameters")},
    {UndoStep::AddJoint, CommandId::AddJoint,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Add Joint")},
    {UndoStep::RemoveJoint, CommandId::RemoveJoint,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Remove Joint %1")},
    {UndoStep::MoveJoint, CommandId::MoveJoint,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Move Joint %1")},
    {UndoStep::MakeHinge, CommandId::SetJointType,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Make %1 a Hinge")},
    {UndoStep::MakeBallJoint, CommandId::SetJointType,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Make %1 a Ball Joint")},
    {UndoStep::FreePiece, CommandId::AttachPiece,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Free Piece %1")},
    {UndoStep::AttachPiece, CommandId::AttachPiece,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Attach Piece %1 to %2")},
    {UndoStep::BindSkinHeat, CommandId::BindSkin,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Bind Skin (Bone Heat)")},
    {UndoStep::BindSkinSmooth, CommandId::BindSkin,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Bind Skin (Smooth Weights)")},
    {UndoStep::BindSkinPaper, CommandId::BindSkin,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Bind Skin (Paper Weights)")},
    {UndoStep::PoseJoint, CommandId::PoseJoint,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Pose Joint %1")},
    {UndoStep::MoveRoot, CommandId::PoseJoint,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Move Root")},
    {UndoStep::ResetPose, CommandId::ResetPose,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Reset Pose")},
    {UndoStep::SetAnimation, CommandId::SetAnimation,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Set Animation")},
    {UndoStep::RemoveAnimation, CommandId::SetAnimation,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Remove Animation")},
    {UndoStep::InsertKeyframe, CommandId::InsertKeys,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Insert Keyframe")},
    {UndoStep::DeleteKey, CommandId::RemoveKeys,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Delete Key")},
    {UndoStep::DeleteKeys, CommandId::RemoveKeys,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Delete Keys")},
    {UndoStep::MoveKeys, CommandId::MoveKeys,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Move Keys")},
    {UndoStep::SetInterpolation, CommandId::SetInterpolation,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Interpolation: %1")},
    {UndoStep::ChangeClipTiming, CommandId::SetClipTiming,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Change Clip Timing")},
    {UndoStep::PasteKeys, CommandId::PasteKeys,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Paste Keys")},
    {UndoStep::RetargetMotion, CommandId::RetargetMotion,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Retarget Motion")},
    {UndoStep::RetargetClip, CommandId::RetargetMotion,
     QT_TRANSLATE_NOOP("inkrig::document::Document", "Retarget %1")},
};

consteval bool undoStepsInOrder() {
    for (size_t i = 0; i < std::size(kUndoSteps); ++i)
        if (kUndoSteps[i].step != UndoStep(i))
            return false;
    return true;
}
static_assert(undoStepsInOrder(), "kUndoSteps has a row per UndoStep, in its order");

// A step as pushed: its merge id and its text with what it names filled in.
struct UndoEntry {
    CommandId id;
    QString text;
};

inline UndoEntry undoEntry(UndoStep step, const QStringList& names = {}) {
    const UndoStepRow& row = kUndoSteps[size_t(step)];
    QString text = QCoreApplication::translate("inkrig::document::Document", row.text);
    // One arg() for all: a name that holds "%2" is not filled in again.
    if (names.size() == 1)
        text = text.arg(names[0]);
    else if (names.size() == 2)
        text = text.arg(names[0], names[1]);
    return {row.id, text};
}

// "(12.0, 40.5)", for messages.
inline QString pointText(const geometry::Vec2& p) {
    return QStringLiteral("(%1, %2)").arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1);
}

// The refusal of an edit, with its reason.
inline Result<void> invalidEdit(const QString& message) {
    return fail(ErrorCode::InvalidEdit, message.toStdString());
}

// A value as a state's shared, immutable part.
template <class T>
Shared<T> share(T value) {
    return std::make_shared<const T>(std::move(value));
}

}  // namespace inkrig::document::detail
