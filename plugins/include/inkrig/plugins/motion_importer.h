#pragma once

#include <QByteArrayView>
#include <QString>
#include <QStringList>
#include <QtPlugin>

#include "inkrig/base/error.h"
#include "inkrig/plugins/motion_import.h"

namespace inkrig::plugins {

/// A plugin that reads a motion-capture file format into an anim::MotionClip.
///
/// Implementations are stateless and never touch the document or its undo stack: they return
/// data (or an Error) and the app decides what to do with it. All functions may be called from
/// any thread, one call at a time per importer.
class MotionImporter {
public:
    virtual ~MotionImporter() = default;

    /// Short format name for menus and file dialogs ("BVH").
    virtual QString name() const = 0;

    /// File name extensions without the dot, lower case ({"bvh"}).
    virtual QStringList extensions() const = 0;

    /// Whether this importer reads the file whose first bytes are `head` (at least the first
    /// 512 bytes, or the whole file if shorter) and whose path is `path`. A cheap check of the
    /// content's signature; the import itself may still fail.
    virtual bool probe(QByteArrayView head, const QString& path) const = 0;

    /// Reads the file at `path`. Fails with FileNotFound / FileUnreadable when it cannot be
    /// read and ParseError (with the line number) when the content is malformed.
    virtual Result<MotionImport> import(const QString& path) const = 0;
};

}  // namespace inkrig::plugins

/// Interface id of MotionImporter; the trailing number changes when the interface does.
#define INKRIG_MOTION_IMPORTER_IID "org.inkrig.MotionImporter/1"
Q_DECLARE_INTERFACE(inkrig::plugins::MotionImporter, INKRIG_MOTION_IMPORTER_IID)
