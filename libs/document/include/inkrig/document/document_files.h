#pragma once

#include <span>
#include <string>
#include <vector>

#include <QString>

#include "inkrig/base/error.h"
#include "inkrig/document/document_state.h"

// The one way in and out of a document: a project file opened, outlines imported as a new
// project, a state exported. The studio, `Document::open` and every command of the command line
// go through these, so that each is spelled once. All of them may run on a worker thread.
namespace inkrig::document {

/// A document state built from a file, with what building it changed, in order: the file's own
/// warnings (specks dropped, holes filled), the loading's (joint edits that no longer apply,
/// poses and tracks for joints the skeleton lacks) and the model's (outlines merged, spacing
/// reduced).
struct OpenedState {
    DocumentState state;
    std::vector<std::string> warnings;
    int version = 0;     ///< the project file's format version; 0 for imported outlines
    QString recoveryOf;  ///< a recovery file's original (see ProjectFile::recoveryOf)
};

/// Opens a project file, every stage recomputed. Fails with loadProjectFile()'s errors, or
/// stateOfProject()'s with the file's name in front.
Result<OpenedState> loadProject(const QString& path);

/// A new project's state from outlines, each a stroke (ids 1, 2, …), with these parameters;
/// `fileWarnings` (what reading them said) come first among the warnings.
Result<OpenedState> projectFromOutlines(std::span<const geometry::Outline> outlines,
                                        const Warnings& fileWarnings = {},
                                        const geometry::InflationParams& inflation = {},
                                        const rig::RigParams& rig = {});

/// projectFromOutlines() of an outline file, SVG or image (io::readOutlines()).
Result<OpenedState> importOutlines(const QString& path,
                                   const geometry::InflationParams& inflation = {},
                                   const rig::RigParams& rig = {});

/// Writes the state by the path's suffix: .glb the rigged model with its animation sampled at
/// every frame (none without one), .obj, .ply and .stl the surface alone. Atomic like the writers
/// it calls. Fails with UnsupportedFormat (another suffix), EmptyInput (no surface yet), or the
/// writer's error.
Result<void> exportState(const DocumentState& state, const QString& path);

/// The warnings' messages, for a list of strings.
std::vector<std::string> warningMessages(const Warnings& warnings);

}  // namespace inkrig::document
