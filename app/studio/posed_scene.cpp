#include "posed_scene.h"

#include "inkrig/rig/attach_pieces.h"

namespace inkrig::studio {

std::vector<viewport::MeshData> PosedScene::bind(const geometry::Model& model,
                                                 const std::vector<rig::ShapeRig>& rigs) {
    const auto& shapes = model.shapes;
    m_skins.clear();
    m_positions.assign(shapes.size(), {});
    m_normals.assign(shapes.size(), {});
    m_joints.clear();
    m_bones.clear();
    m_pieceMotions.clear();
    std::vector<viewport::MeshData> meshes;
    for (size_t s = 0; s < shapes.size(); ++s) {
        const auto& surface = shapes[s].surface;
        if (s < rigs.size())
            m_skins.push_back(rig::SkinningMesh::from(surface, rigs[s].weights));
        viewport::MeshData mesh;
        mesh.positions.reserve(3 * surface.positions.size());
        mesh.normals.reserve(3 * surface.normals.size());
        for (const auto& p : surface.positions)
            mesh.positions.insert(mesh.positions.end(), {float(p.x()), float(p.y()), float(p.z())});
        for (const auto& n : surface.normals)
            mesh.normals.insert(mesh.normals.end(), {float(n.x()), float(n.y()), float(n.z())});
        mesh.triangles.reserve(3 * surface.triangles.size());
        for (const auto& t : surface.triangles)
            mesh.triangles.insert(mesh.triangles.end(), {t[0], t[1], t[2]});
        m_positions[s] = mesh.positions;
        m_normals[s] = mesh.normals;
        meshes.push_back(std::move(mesh));
    }
    return meshes;
}

void PosedScene::pose(const std::vector<rig::ShapeRig>& rigs, const std::vector<rig::Pose>& poses) {
    m_joints.assign(rigs.size(), {});
    m_bones.assign(rigs.size(), {});
    // Pieces move with the joints they hang from.
    m_pieceMotions = rig::pieceMotions(rigs, poses);
    for (size_t s = 0; s < rigs.size() && s < poses.size(); ++s) {
        const rig::Skeleton& skeleton = rigs[s].skeleton;
        const Eigen::Isometry3d& motion = m_pieceMotions[s];
        for (const auto& t : rig::posedTransforms(skeleton, poses[s]))
            m_joints[s].push_back(motion * t.translation());
        auto matrices = rig::skinningMatrices(skeleton, poses[s]);
        if (!motion.isApprox(Eigen::Isometry3d::Identity())) {
            const Eigen::Matrix<float, 3, 4> m = motion.matrix().topRows<3>().cast<float>();
            for (auto& matrix : matrices) {
                const rig::SkinMatrix own = matrix;
                matrix = m.leftCols<3>() * own;
                matrix.col(3) += m.col(3);
            }
        }
        for (const rig::Bone& bone : skeleton.bones) {
            std::vector<geometry::Vec3> points;
            const Eigen::Matrix<double, 3, 4> m = matrices[bone.joint].cast<double>();
            for (const rig::BoneFrame& frame : bone.frames)
                points.push_back(m.leftCols<3>() * frame.position + m.col(3));
            m_bones[s].push_back(std::move(points));
        }
        if (s < m_skins.size() && !m_skins[s].positions.empty() && s < m_positions.size())
            rig::skinLinear(m_skins[s], matrices, m_positions[s].data(), m_normals[s].data());
    }
}

const std::vector<geometry::Vec3>& PosedScene::joints(size_t s) const {
    static const std::vector<geometry::Vec3> none;
    return s < m_joints.size() ? m_joints[s] : none;
}

const std::vector<std::vector<geometry::Vec3>>& PosedScene::bones(size_t s) const {
    static const std::vector<std::vector<geometry::Vec3>> none;
    return s < m_bones.size() ? m_bones[s] : none;
}

Eigen::Isometry3d PosedScene::pieceMotion(size_t s) const {
    return s < m_pieceMotions.size() ? m_pieceMotions[s] : Eigen::Isometry3d::Identity();
}

}  // namespace inkrig::studio
