#include "inkrig/document/write_mesh_file.h"

#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>

#include <QFileInfo>

#include "glb_builder.h"

#include "inkrig/io/write_file_atomically.h"

namespace inkrig::document {
namespace {

// Every format is written here in one pass over the shapes, in time linear in the file's size
// (Assimp 5.2's writers took 26 ms a shape for OBJ: 1 000 pieces in 19 s).

void appendNumber(QByteArray& out, double value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, float(value)).ptr;
    out.append(text, end - text);
}

void appendInteger(QByteArray& out, long long value) {
    char text[24];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    out.append(text, end - text);
}

template <class T>
void appendBinary(QByteArray& out, T value) {  // little-endian, as x86 stores it
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.append(bytes, sizeof(T));
}

// Wavefront OBJ: an object "shape_<k>" per shape, positions, normals, faces v//vn.
QByteArray toObj(const geometry::Model& model) {
    QByteArray out = "# Inkrig\n";
    long long offset = 1;
    for (size_t s = 0; s < model.shapes.size(); ++s) {
        const geometry::Surface& surface = model.shapes[s].surface;
        out += "o shape_" + QByteArray::number(qulonglong(s + 1)) + "\n";
        for (const char* kind : {"v", "vn"}) {
            const auto& values = kind[1] ? surface.normals : surface.positions;
            for (const geometry::Vec3& v : values) {
                out += kind;
                for (int k = 0; k < 3; ++k) {
                    out += ' ';
                    appendNumber(out, v[k]);
                }
                out += '\n';
            }
        }
        for (const geometry::Tri& t : surface.triangles) {
            out += 'f';
            for (int k = 0; k < 3; ++k) {
                out += ' ';
                appendInteger(out, offset + t[k]);
                out += "//";
                appendInteger(out, offset + t[k]);
            }
            out += '\n';
        }
        offset += static_cast<long long>(surface.positions.size());
    }
    return out;
}

// Binary little-endian PLY: every shape's vertices (position, normal) and triangles, as one.
QByteArray toPly(const geometry::Model& model) {
    size_t vertices = 0, faces = 0;
    for (const auto& shape : model.shapes) {
        vertices += shape.surface.positions.size();
        faces += shape.surface.triangles.size();
    }
    QByteArray out = "ply\nformat binary_little_endian 1.0\ncomment Inkrig\nelement vertex " +
                     QByteArray::number(qulonglong(vertices)) +
                     "\nproperty float x\nproperty float y\nproperty float z\n"
                     "property float nx\nproperty float ny\nproperty float nz\n"
                     "element face " +
                     QByteArray::number(qulonglong(faces)) +
                     "\nproperty list uchar int vertex_indices\nend_header\n";
    out.reserve(out.size() + qsizetype(24 * vertices + 13 * faces));
    for (const auto& shape : model.shapes)
        for (size_t v = 0; v < shape.surface.positions.size(); ++v)
            for (const geometry::Vec3* value :
                 {&shape.surface.positions[v], &shape.surface.normals[v]})
                for (int k = 0; k < 3; ++k)
                    appendBinary(out, float((*value)[k]));
    std::int32_t offset = 0;
    for (const auto& shape : model.shapes) {
        for (const geometry::Tri& t : shape.surface.triangles) {
            appendBinary(out, std::uint8_t(3));
            for (int k = 0; k < 3; ++k)
                appendBinary(out, std::int32_t(offset + t[k]));
        }
        offset += std::int32_t(shape.surface.positions.size());
    }
    return out;
}

// Binary STL: every triangle with its face normal; STL shares no vertices.
QByteArray toStl(const geometry::Model& model) {
    std::uint32_t faces = 0;
    for (const auto& shape : model.shapes)
        faces += std::uint32_t(shape.surface.triangles.size());
    QByteArray out(80, '\0');
    std::memcpy(out.data(), "Inkrig", 6);
    out.reserve(84 + qsizetype(50) * faces);
    appendBinary(out, faces);
    for (const auto& shape : model.shapes)
        for (const geometry::Tri& t : shape.surface.triangles) {
            const auto& p = shape.surface.positions;
            const geometry::Vec3 normal = (p[size_t(t[1])] - p[size_t(t[0])])
                                              .cross(p[size_t(t[2])] - p[size_t(t[0])])
                                              .normalized();
            for (int k = 0; k < 3; ++k)
                appendBinary(out, float(normal[k]));
            for (int corner = 0; corner < 3; ++corner)
                for (int k = 0; k < 3; ++k)
                    appendBinary(out, float(p[size_t(t[corner])][k]));
            appendBinary(out, std::uint16_t(0));
        }
    return out;
}

// The shapes as unskinned meshes, each in a node "shape_<k>" under "inkrig_model".
Result<QByteArray> toGlb(const geometry::Model& model) {
    GlbBuilder glb;
    const int root = glb.addNode({{"name", "inkrig_model"}});
    for (size_t i = 0; i < model.shapes.size(); ++i) {
        const std::string name = "shape_" + std::to_string(i + 1);
        const int mesh = glb.addMesh(model.shapes[i].surface, name);
        glb.addChild(root, glb.addNode({{"name", QString::fromStdString(name)}, {"mesh", mesh}}));
    }
    return glb.finish({root});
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
    Result<QByteArray> bytes;
    switch (*format) {
        case MeshFileFormat::Obj:
            bytes = toObj(model);
            break;
        case MeshFileFormat::Ply:
            bytes = toPly(model);
            break;
        case MeshFileFormat::Stl:
            bytes = toStl(model);
            break;
        case MeshFileFormat::Glb:
            bytes = toGlb(model);
            break;
    }
    if (!bytes)
        return std::unexpected(bytes.error());
    return io::writeFileAtomically(path, *bytes);
}

}  // namespace inkrig::document
