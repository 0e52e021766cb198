#include "glb_builder.h"

#include <algorithm>
#include <limits>

#include <QJsonDocument>

namespace inkrig::document {
namespace {

constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

constexpr std::uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"

void appendWord(QByteArray& bytes, std::uint32_t word) {
    char little[4];
    for (int i = 0; i < 4; ++i)
        little[i] = char((word >> (8 * i)) & 0xFF);
    bytes.append(little, 4);
}

void padTo4(QByteArray& bytes, char fill) {
    while (bytes.size() % 4 != 0)
        bytes.append(fill);
}

QJsonArray toJson(std::span<const float> values) {
    QJsonArray array;
    for (float v : values)
        array.append(double(v));
    return array;
}

}  // namespace

QJsonArray toJson(const geometry::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

QJsonArray toJsonRotation(const Eigen::Quaterniond& q) {
    return {q.x(), q.y(), q.z(), q.w()};
}

int GlbBuilder::addAccessor(const void* data, qsizetype bytes, int componentType, int count,
                            const char* type, Use use, QJsonObject extra) {
    padTo4(m_buffer, '\0');
    QJsonObject view{{"buffer", 0}, {"byteOffset", m_buffer.size()}, {"byteLength", bytes}};
    if (use != Use::Other)
        view["target"] = use == Use::Indices ? kElementArrayBuffer : kArrayBuffer;
    m_buffer.append(static_cast<const char*>(data), bytes);
    m_bufferViews.append(view);
    extra["bufferView"] = int(m_bufferViews.size() - 1);
    extra["componentType"] = componentType;
    extra["count"] = count;
    extra["type"] = type;
    m_accessors.append(extra);
    return int(m_accessors.size() - 1);
}

int GlbBuilder::addFloats(std::span<const float> values, const char* type, int components, Use use,
                          bool bounds) {
    const int count = int(values.size() / size_t(components));
    QJsonObject extra;
    if (bounds && count > 0) {
        std::vector<float> low(size_t(components), std::numeric_limits<float>::max());
        std::vector<float> high(size_t(components), std::numeric_limits<float>::lowest());
        for (size_t i = 0; i < values.size(); ++i) {
            const size_t c = i % size_t(components);
            low[c] = std::min(low[c], values[i]);
            high[c] = std::max(high[c], values[i]);
        }
        extra["min"] = toJson(low);
        extra["max"] = toJson(high);
    }
    return addAccessor(values.data(), qsizetype(values.size_bytes()), kFloat, count, type, use,
                       extra);
}

int GlbBuilder::addJoints(std::span<const std::array<std::uint16_t, 4>> joints) {
    return addAccessor(joints.data(), qsizetype(joints.size_bytes()), kUnsignedShort,
                       int(joints.size()), "VEC4", Use::Vertices);
}

int GlbBuilder::addIndices(std::span<const std::uint32_t> indices) {
    return addAccessor(indices.data(), qsizetype(indices.size_bytes()), kUnsignedInt,
                       int(indices.size()), "SCALAR", Use::Indices);
}

int GlbBuilder::addMesh(const geometry::Surface& surface, const std::string& name, int joints,
                        int weights) {
    std::vector<float> positions, normals;
    positions.reserve(3 * surface.positions.size());
    normals.reserve(3 * surface.normals.size());
    for (size_t v = 0; v < surface.positions.size(); ++v)
        for (int k = 0; k < 3; ++k) {
            positions.push_back(float(surface.positions[v][k]));
            normals.push_back(float(surface.normals[v][k]));
        }
    std::vector<std::uint32_t> indices;
    indices.reserve(3 * surface.triangles.size());
    for (const geometry::Tri& t : surface.triangles)
        for (int k = 0; k < 3; ++k)
            indices.push_back(std::uint32_t(t[k]));

    QJsonObject attributes{{"POSITION", addFloats(positions, "VEC3", 3, Use::Vertices, true)},
                           {"NORMAL", addFloats(normals, "VEC3", 3, Use::Vertices)}};
    if (joints >= 0 && weights >= 0) {
        attributes["JOINTS_0"] = joints;
        attributes["WEIGHTS_0"] = weights;
    }
    const QJsonObject primitive{
        {"attributes", attributes}, {"indices", addIndices(indices)}, {"material", 0}, {"mode", 4}};
    m_meshes.append(
        QJsonObject{{"name", QString::fromStdString(name)}, {"primitives", QJsonArray{primitive}}});
    return int(m_meshes.size() - 1);
}

int GlbBuilder::addNode(QJsonObject node) {
    m_nodes.push_back(std::move(node));
    m_children.emplace_back();
    return int(m_nodes.size() - 1);
}

QJsonObject& GlbBuilder::node(int index) {
    return m_nodes[size_t(index)];
}

void GlbBuilder::addChild(int parent, int child) {
    m_children[size_t(parent)].push_back(child);
}

Result<QByteArray> GlbBuilder::finish(const QJsonArray& sceneNodes) {
    padTo4(m_buffer, '\0');
    QJsonArray nodes;
    for (size_t i = 0; i < m_nodes.size(); ++i) {
        if (!m_children[i].empty()) {
            QJsonArray children;
            for (int child : m_children[i])
                children.append(child);
            m_nodes[i]["children"] = children;
        }
        nodes.append(std::move(m_nodes[i]));
    }
    QJsonObject root{
        {"asset", QJsonObject{{"version", "2.0"}, {"generator", "Inkrig"}}},
        {"scene", 0},
        {"scenes", QJsonArray{QJsonObject{{"nodes", sceneNodes}}}},
        {"nodes", nodes},
        {"meshes", m_meshes},
        {"materials",
         QJsonArray{QJsonObject{{"name", "material"},
                                {"pbrMetallicRoughness", QJsonObject{{"metallicFactor", 0.0}}}}}},
        {"accessors", m_accessors},
        {"bufferViews", m_bufferViews},
        {"buffers", QJsonArray{QJsonObject{{"byteLength", m_buffer.size()}}}}};
    if (!m_skins.isEmpty())
        root["skins"] = m_skins;
    if (!m_animations.isEmpty())
        root["animations"] = m_animations;
    QByteArray json = QJsonDocument(root).toJson(QJsonDocument::Compact);
    padTo4(json, ' ');

    const qsizetype total = 12 + 8 + json.size() + 8 + m_buffer.size();
    if (total > qsizetype(std::numeric_limits<std::uint32_t>::max()))
        return fail(ErrorCode::TooLarge, "the .glb would be " + std::to_string(total >> 20) +
                                             " MiB; a .glb holds at most 4 GiB");
    QByteArray file;
    file.reserve(total);
    appendWord(file, kGlbMagic);
    appendWord(file, 2);
    appendWord(file, std::uint32_t(total));
    appendWord(file, std::uint32_t(json.size()));
    appendWord(file, kJsonChunk);
    file.append(json);
    appendWord(file, std::uint32_t(m_buffer.size()));
    appendWord(file, kBinChunk);
    file.append(m_buffer);
    m_buffer.clear();
    return file;
}

}  // namespace inkrig::document
