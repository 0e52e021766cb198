#pragma once

// What the files of Document's commands share (libs/document's own; not installed).

#include <memory>
#include <vector>

#include <QString>

#include "inkrig/base/error.h"
#include "inkrig/document/document_state.h"
#include "inkrig/geometry/types.h"

namespace inkrig::document::detail {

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
