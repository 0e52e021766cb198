#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <QByteArray>
#include <QJsonArray>
#include <QJsonObject>

#include <Eigen/Geometry>

#include "inkrig/base/error.h"
#include "inkrig/geometry/surface.h"

// A binary glTF 2.0 file assembled in memory: one buffer, one buffer view per accessor, and
// the JSON beside it. Every add appends to the end, so building a file costs time linear in
// its size (Assimp 5.2's exporter copies its whole buffer for every accessor it adds).
namespace inkrig::document {

class GlbBuilder {
public:
    /// What the data of an accessor is for: vertex attributes and indices get their buffer
    /// view's target, the rest (matrices, animation keys) none.
    enum class Use { Vertices, Indices, Other };

    /// Float accessor of `values.size() / components` elements of `type` ("SCALAR", "VEC3",
    /// "VEC4", "MAT4"). With `bounds`, writes min and max, which glTF requires for positions
    /// and animation inputs. Returns its index.
    int addFloats(std::span<const float> values, const char* type, int components, Use use,
                  bool bounds = false);
    /// Unsigned 16-bit VEC4 accessor (JOINTS_0).
    int addJoints(std::span<const std::array<std::uint16_t, 4>> joints);
    /// Unsigned 32-bit SCALAR accessor (triangle indices).
    int addIndices(std::span<const std::uint32_t> indices);

    /// A mesh of one triangle primitive with positions, normals and material 0, and skin
    /// attributes when `joints` and `weights` (JOINTS_0, WEIGHTS_0 accessors) are ≥ 0.
    /// Returns its index.
    int addMesh(const geometry::Surface& surface, const std::string& name, int joints = -1,
                int weights = -1);

    /// Appends a node and returns its index; node() edits it afterwards.
    int addNode(QJsonObject node);
    QJsonObject& node(int index);
    /// Makes `child` a child of `parent`, after the children it already has.
    void addChild(int parent, int child);
    int nodeCount() const { return int(m_nodes.size()); }

    QJsonArray& skins() { return m_skins; }
    QJsonArray& animations() { return m_animations; }

    /// The file: the scene holds the root nodes given, one default material, the asset
    /// header. Call once. Fails with TooLarge past the 4 GiB a .glb can hold.
    Result<QByteArray> finish(const QJsonArray& sceneNodes);

private:
    int addAccessor(const void* data, qsizetype bytes, int componentType, int count,
                    const char* type, Use use, QJsonObject extra = {});

    QByteArray m_buffer;
    QJsonArray m_bufferViews;
    QJsonArray m_accessors;
    QJsonArray m_meshes;
    std::vector<QJsonObject> m_nodes;
    std::vector<std::vector<int>> m_children;
    QJsonArray m_skins;
    QJsonArray m_animations;
};

/// Translation, rotation as glTF writes them in a node: [x, y, z], [x, y, z, w].
QJsonArray toJson(const geometry::Vec3& v);
QJsonArray toJsonRotation(const Eigen::Quaterniond& q);

}  // namespace inkrig::document
