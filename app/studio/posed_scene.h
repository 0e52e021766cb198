#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "inkrig/geometry/build_model.h"
#include "inkrig/rig/build_rig.h"
#include "inkrig/rig/pose.h"
#include "inkrig/rig/skin_mesh.h"
#include "inkrig/viewport/scene_renderer.h"

namespace inkrig::studio {

/// The model as the viewport shows it, with no widget: each shape's skin bound to its rig, and
/// in a pose the skinned mesh (positions and normals), the joints and the bones' centre lines,
/// model space. Pieces (shapes attached to another's joint) move with what they hang from.
class PosedScene {
public:
    /// Binds every shape's surface to its rig (a shape without one keeps its rest mesh) and
    /// returns the rest meshes, for the renderer. The scene is at rest until posed.
    std::vector<viewport::MeshData> bind(const geometry::Model& model,
                                         const std::vector<rig::ShapeRig>& rigs);
    /// Poses every rigged shape (one pose a rig) and skins its mesh.
    void pose(const std::vector<rig::ShapeRig>& rigs, const std::vector<rig::Pose>& poses);

    size_t shapeCount() const { return m_positions.size(); }
    /// The shapes posed: those with a rig and a pose.
    size_t rigCount() const { return m_joints.size(); }
    /// #V × 3 floats of shape s as posed (at rest when it has no rig).
    const std::vector<float>& positions(size_t s) const { return m_positions[s]; }
    const std::vector<float>& normals(size_t s) const { return m_normals[s]; }
    /// Shape s's posed joints and bone centre lines; empty for a shape without a rig.
    const std::vector<geometry::Vec3>& joints(size_t s) const;
    const std::vector<std::vector<geometry::Vec3>>& bones(size_t s) const;
    /// How shape s moves as a whole (rig::pieceMotions()): the identity but for pieces.
    Eigen::Isometry3d pieceMotion(size_t s) const;

private:
    std::vector<rig::SkinningMesh> m_skins;  // per rigged shape
    std::vector<std::vector<float>> m_positions, m_normals;
    std::vector<std::vector<geometry::Vec3>> m_joints;
    std::vector<std::vector<std::vector<geometry::Vec3>>> m_bones;
    std::vector<Eigen::Isometry3d> m_pieceMotions;
};

}  // namespace inkrig::studio
