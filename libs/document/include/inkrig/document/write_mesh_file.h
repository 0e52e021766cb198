#pragma once

#include <optional>

#include <QString>

#include "inkrig/base/error.h"
#include "inkrig/geometry/build_model.h"

namespace inkrig::document {

enum class MeshFileFormat {
    Obj,  ///< Wavefront OBJ, text, without a material file
    Ply,  ///< binary Stanford PLY
    Stl,  ///< binary STL
    Glb,  ///< binary glTF 2.0
};

/// The format named by a path's extension (case-insensitive), or nothing.
std::optional<MeshFileFormat> meshFileFormatForPath(const QString& path);

/// Writes every shape's surface (one mesh each, named shape_1, shape_2, …, with normals) in
/// sketch units, y up; .glb is written by Inkrig itself, the others through Assimp. The file
/// appears complete or not at all: it is written to a temporary file that then replaces
/// `path`. Fails with UnsupportedFormat (unknown extension), TooLarge (a .glb past 4 GiB) or
/// WriteFailed (the exporter or the file system failed; the message says which).
Result<void> writeMeshFile(const geometry::Model& model, const QString& path);

}  // namespace inkrig::document
