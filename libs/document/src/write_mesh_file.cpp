#include "inkrig/document/write_mesh_file.h"

#include <memory>

#include <QFileInfo>

#include "assimp_export.h"
#include "glb_builder.h"

#include "inkrig/io/write_file_atomically.h"

namespace inkrig::document {
namespace {

const char* assimpFormatId(MeshFileFormat format) {
    switch (format) {
        case MeshFileFormat::Obj:
            return "objnomtl";
        case MeshFileFormat::Ply:
            return "plyb";
        case MeshFileFormat::Stl:
            return "stlb";
        case MeshFileFormat::Glb:
            break;  // written by GlbBuilder
    }
    return "";
}

std::unique_ptr<aiScene> toAssimpScene(const geometry::Model& model) {
    auto scene = std::make_unique<aiScene>();
    scene->mRootNode = new aiNode("inkrig_model");
    scene->mNumMaterials = 1;
    scene->mMaterials = new aiMaterial* [1] { new aiMaterial };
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

// The shapes as unskinned meshes, each in a node "shape_<k>" under "inkrig_model".
Result<void> writeMeshGlb(const geometry::Model& model, const QString& path) {
    GlbBuilder glb;
    const int root = glb.addNode({{"name", "inkrig_model"}});
    for (size_t i = 0; i < model.shapes.size(); ++i) {
        const std::string name = "shape_" + std::to_string(i + 1);
        const int mesh = glb.addMesh(model.shapes[i].surface, name);
        glb.addChild(root, glb.addNode({{"name", QString::fromStdString(name)}, {"mesh", mesh}}));
    }
    const Result<QByteArray> bytes = glb.finish({root});
    if (!bytes)
        return std::unexpected(bytes.error());
    return io::writeFileAtomically(path, *bytes);
}

}  // namespace

std::optional<MeshFileFormat> meshFileFormatForPath(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == "obj")
        return MeshFileFormat::Obj;
    if (suffix == "ply")
        return MeshFileFormat::Ply;
    if (suffix == "stl")
        return MeshFileFormat::Stl;
    if (suffix == "glb")
        return MeshFileFormat::Glb;
    return std::nullopt;
}

Result<void> writeMeshFile(const geometry::Model& model, const QString& path) {
    const auto format = meshFileFormatForPath(path);
    if (!format)
        return fail(
            ErrorCode::UnsupportedFormat,
            "cannot write '" + path.toStdString() + "': use a .obj, .ply, .stl or .glb file name");
    if (model.shapes.empty())
        return fail(ErrorCode::EmptyInput, "there is no surface to write");
    if (*format == MeshFileFormat::Glb)
        return writeMeshGlb(model, path);
    return exportScene(*toAssimpScene(model), assimpFormatId(*format), path);
}

}  // namespace inkrig::document
