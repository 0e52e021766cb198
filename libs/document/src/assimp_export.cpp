#include "assimp_export.h"

#include <exception>

#include <assimp/Exporter.hpp>

#include "inkrig/io/write_file_atomically.h"

namespace inkrig::document {

aiVector3D toAssimp(const geometry::Vec3& v) {
    return aiVector3D(static_cast<ai_real>(v.x()), static_cast<ai_real>(v.y()),
                      static_cast<ai_real>(v.z()));
}

aiMesh* toAssimpMesh(const geometry::Surface& surface, const std::string& name) {
    auto* mesh = new aiMesh;
    mesh->mName = name;
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mMaterialIndex = 0;
    mesh->mNumVertices = static_cast<unsigned>(surface.positions.size());
    mesh->mVertices = new aiVector3D[mesh->mNumVertices];
    mesh->mNormals = new aiVector3D[mesh->mNumVertices];
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        mesh->mVertices[v] = toAssimp(surface.positions[v]);
        mesh->mNormals[v] = toAssimp(surface.normals[v]);
    }
    mesh->mNumFaces = static_cast<unsigned>(surface.triangles.size());
    mesh->mFaces = new aiFace[mesh->mNumFaces];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        aiFace& face = mesh->mFaces[f];
        face.mNumIndices = 3;
        face.mIndices = new unsigned[3];
        for (int k = 0; k < 3; ++k)
            face.mIndices[k] = static_cast<unsigned>(surface.triangles[f][k]);
    }
    return mesh;
}

Result<void> exportScene(const aiScene& scene, const char* formatId, const QString& path) {
    try {
        Assimp::Exporter exporter;
        const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, formatId);
        if (!blob)
            return fail(ErrorCode::WriteFailed,
                        std::string("the mesh exporter failed: ") + exporter.GetErrorString());
        return io::writeFileAtomically(
            path, QByteArrayView(static_cast<const char*>(blob->data), qsizetype(blob->size)));
    } catch (const std::exception& error) {
        return fail(ErrorCode::WriteFailed,
                    std::string("the mesh exporter failed: ") + error.what());
    }
}

}  // namespace inkrig::document
