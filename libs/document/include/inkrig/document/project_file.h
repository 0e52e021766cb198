#pragma once

#include <QByteArray>
#include <QString>

#include "inkrig/base/error.h"
#include "inkrig/document/project.h"

namespace inkrig::document {

/// The newest project format version this Inkrig reads and the one it writes. Every older
/// version keeps loading (the tests hold a file of each). Version 2 keeps the animation as
/// key-framed tracks; version 1 had a pose per frame (read as a linear key per frame). Version 3
/// adds the motion source (the retargeting's file, mapping and parameters). Version 4 adds the
/// motion source's per-group views, whether the guessed joint limits hold and whether limbs
/// are layered in depth, symmetric skeletons (joints.symmetric; older files read as false, so
/// their skeletons stay as they were) and where pieces hang ("pieces"). Version 5 adds
/// "nextStrokeId", so that an erased stroke's id is never given again (older files: one above
/// their largest id). Version 6 adds whether retargeting holds feet where they are put down
/// (motion.plantFeet; older files read as false, as their keys were made without). Version 7
/// adds the bone-heat skin weights (weights.method "heat"), the default of new documents.
/// Version 8 adds the legs' roles by hand to the motion source's mapping (motion.legRoles;
/// older files have none).
constexpr int kProjectFormatVersion = 8;

/// The newest mapping file version: 3 adds the legs' roles by hand ("legRoles"), 2 the
/// per-group views ("views"); 1 had the entries only. All still load.
constexpr int kMappingFormatVersion = 3;

/// A project file's content.
struct ProjectFile {
    Project project;
    int version = kProjectFormatVersion;  ///< the format version the file was written in
    /// Set in a recovery file (autosave): the project file it is a recovery of, or empty for a
    /// document that was never saved.
    QString recoveryOf;
};

/// The project as a `.inkrig` file (JSON, UTF-8; the README documents the format). Writing
/// the same project gives the same bytes, and readProject() reads back the same values, bit
/// for bit.
QByteArray writeProject(const Project& project, const QString& recoveryOf = {});

/// Reads a project file. Fails with EmptyInput (no data), ParseError (malformed or truncated
/// JSON with line and column; not an Inkrig project; a value of the wrong type, with its place
/// "strokes[2].points[5]") or NewerVersion (a format newer than kProjectFormatVersion).
/// Parameter ranges, stroke geometry and joint names are checked when the project is loaded
/// into a document (stateOfProject()).
Result<ProjectFile> readProject(const QByteArray& data);

/// A motion mapping as its own file (`inkrig retarget --mapping`): JSON with
/// "format": "inkrig-mapping", "version": kMappingFormatVersion, "views" (one entry per limb
/// group: {"group": "arms", "view": "front"}) and "mapping", as a project's "motion" holds them.
QByteArray writeMotionMapping(const anim::MotionMapping& mapping);
/// Reads a mapping file: EmptyInput, ParseError (with the place of the bad value, a joint
/// mapped twice, an unknown group or view, or a group given twice: "views[1].view") or
/// NewerVersion.
Result<anim::MotionMapping> readMotionMapping(const QByteArray& data);
/// Reads a mapping file from disk: FileNotFound, FileUnreadable, or readMotionMapping()'s
/// errors, each message starting with the file's name.
Result<anim::MotionMapping> loadMotionMappingFile(const QString& path);
/// Writes writeMotionMapping()'s text atomically; WriteFailed names the file and the reason.
Result<void> saveMotionMappingFile(const anim::MotionMapping& mapping, const QString& path);

/// Where saveProjectFile() keeps the previous version: `<path>.bak`.
QString projectBackupPath(const QString& path);

/// Writes the project atomically: to a temporary file in the same folder that then replaces
/// `path`, so a crash leaves the old file or the new one, never a mix. With `keepBackup`, an
/// existing file is first copied to projectBackupPath(). Fails with WriteFailed, naming the
/// file and the reason; the old file is then untouched.
Result<void> saveProjectFile(const Project& project, const QString& path, bool keepBackup = true,
                             const QString& recoveryOf = {});

/// Reads a project file from disk: FileNotFound, FileUnreadable, or readProject()'s errors,
/// each message starting with the file's name.
Result<ProjectFile> loadProjectFile(const QString& path);

}  // namespace inkrig::document
