#pragma once

#include <string>

#include <QString>

#include <assimp/scene.h>

#include "inkrig/base/error.h"
#include "inkrig/geometry/surface.h"

// What the Assimp exports share: a surface as an aiMesh, and writing a scene atomically.
namespace inkrig::document {

aiVector3D toAssimp(const geometry::Vec3& v);

/// A triangle mesh with positions and normals, material 0. The caller's scene owns it.
aiMesh* toAssimpMesh(const geometry::Surface& surface, const std::string& name);

/// Exports through Assimp (format id such as "glb2", "objnomtl") into a temporary file that
/// replaces `path` once complete. Fails with WriteFailed, saying whether the exporter or the
/// file system failed.
Result<void> exportScene(const aiScene& scene, const char* formatId, const QString& path);

}  // namespace inkrig::document
