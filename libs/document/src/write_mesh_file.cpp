#include "inkrig/document/write_mesh_file.h"

#include <memory>

#include <QFileInfo>
#include <QSaveFile>

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

namespace inkrig::document {
namespace {

const char* assimpFormatId(MeshFileFormat format) {
    switch (format) {
        case MeshFileFormat::Obj: return "objnomtl";
        case MeshFileFormat::Ply: return "plyb";
        case MeshFileFormat::Stl: return "stlb";
        case MeshFileFormat::Glb: return "glb2";
    }
    return "";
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
        const auto& p = surface.positions[v];
        const auto& n = surface.normals[v];
        mesh->mVertices[v] = aiVector3D(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
        mesh->mNormals[v] = aiVector3D(static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z()));
    }
    mesh->mNumFaces = static_cast<unsigned>(surface.triangles.size());
    mesh->mFaces = new aiFace[mesh->mNumFaces];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        aiFace& face = mesh->mFaces[f];
        face.mNumIndices = 3;
        face.mIndices = new unsigned[3];
        for (int k = 0; k < 3; ++k) face.mIndices[k] = static_cast<unsigned>(surface.triangles[f][k]);
    }
    return mesh;
}

std::unique_ptr<aiScene> toAssimpScene(const geometry::Model& model) {
    auto scene = std::make_unique<aiScene>();
    scene->mRootNode = new aiNode("inkrig_model");
    scene->mNumMaterials = 1;
    scene->mMaterials = new aiMaterial*[1]{new aiMaterial};
    const unsigned count = static_cast<unsigned>(model.shapes.size());
    scene->mNumMeshes = count;
    scene->mMeshes = new aiMesh*[count];
    scene->mRootNode->mNumChildren = count;
    scene->mRootNode->mChildren = new aiNode*[count];
    for (unsigned i = 0; i < count; ++i) {
        const std::string name = "shape_" + std::to_string(i + 1);
        scene->mMeshes[i] = toAssimpMesh(model.shapes[i].surface, name);
        auto* node = new aiNode(name);
        node->mParent = scene->mRootNode;
        node->mNumMeshes = 1;
        node->mMeshes = new unsigned[1]{i};
        scene->mRootNode->mChildren[i] = node;
    }
    return scene;
}

}  // namespace

std::optional<MeshFileFormat> meshFileFormatForPath(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == "obj") return MeshFileFormat::Obj;
    if (suffix == "ply") return MeshFileFormat::Ply;
    if (suffix == "stl") return MeshFileFormat::Stl;
    if (suffix == "glb") return MeshFileFormat::Glb;
    return std::nullopt;
}

Result<void> writeMeshFile(const geometry::Model& model, const QString& path) {
    const auto format = meshFileFormatForPath(path);
    if (!format)
        return fail(ErrorCode::UnsupportedFormat, "cannot write '" + path.toStdString() +
                                                      "': use a .obj, .ply, .stl or .glb file name");
    if (model.shapes.empty()) return fail(ErrorCode::EmptyInput, "there is no surface to write");
    const auto scene = toAssimpScene(model);
    Assimp::Exporter exporter;
    const aiExportDataBlob* blob = exporter.ExportToBlob(scene.get(), assimpFormatId(*format));
    if (!blob)
        return fail(ErrorCode::WriteFailed, std::string("the mesh exporter failed: ") + exporter.GetErrorString());
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(ErrorCode::WriteFailed, "cannot write '" + path.toStdString() + "': " + file.errorString().toStdString());
    file.write(static_cast<const char*>(blob->data), static_cast<qint64>(blob->size));
    if (!file.commit())
        return fail(ErrorCode::WriteFailed, "cannot write '" + path.toStdString() + "': " + file.errorString().toStdString());
    return {};
}

}  // namespace inkrig::document
