#include "inkrig/document/write_rigged_gltf.h"

#include <cmath>
#include <vector>

#include "glb_builder.h"

#include "inkrig/base/progress.h"
#include "inkrig/io/write_file_atomically.h"
#include "inkrig/rig/pose.h"

namespace inkrig::document {
namespace {

const char* const kRootNodeName = "inkrig_model";
const char* const kAnimationName = "inkrig_motion";

using Use = GlbBuilder::Use;

QJsonObject transformNode(const std::string& name, const Eigen::Isometry3d& local) {
    return {{"name", QString::fromStdString(name)},
            {"translation", toJson(local.translation())},
            {"rotation", toJsonRotation(Eigen::Quaterniond(local.linear()).normalized())}};
}

// The joint tree of one skeleton as nodes whose local transforms are the rest pose relative
// to the parent joint. Returns every joint's node index, the root's first.
std::vector<int> addJointNodes(GlbBuilder& glb, const rig::Skeleton& skeleton, int shape) {
    const std::vector<Eigen::Isometry3d> rest = rig::restTransforms(skeleton);
    std::vector<int> nodes(skeleton.joints.size());
    for (size_t j = 0; j < skeleton.joints.size(); ++j) {
        const int parent = skeleton.joints[j].parent;
        nodes[j] =
            glb.addNode(transformNode(riggedJointNodeName(shape, skeleton.joints[j].name),
                                      parent < 0 ? rest[j] : rest[parent].inverse() * rest[j]));
        if (parent >= 0)
            glb.addChild(nodes[size_t(parent)], nodes[j]);
    }
    return nodes;
}

// The skin of one shape: its own joints, with the inverse bind matrices rest[j]⁻¹.
int addSkin(GlbBuilder& glb, const rig::Skeleton& skeleton, const std::vector<int>& jointNodes,
            const std::string& name) {
    std::vector<float> matrices;
    matrices.reserve(16 * jointNodes.size());
    for (const Eigen::Isometry3d& rest : rig::restTransforms(skeleton)) {
        const Eigen::Matrix4d m = rest.inverse().matrix();
        for (int column = 0; column < 4; ++column)  // glTF matrices are column-major
            for (int row = 0; row < 4; ++row)
                matrices.push_back(float(m(row, column)));
    }
    QJsonArray joints;
    for (int node : jointNodes)
        joints.append(node);
    glb.skins().append(
        QJsonObject{{"name", QString::fromStdString(name)},
                    {"joints", joints},
                    {"skeleton", jointNodes[0]},
                    {"inverseBindMatrices", glb.addFloats(matrices, "MAT4", 16, Use::Other)}});
    return int(glb.skins().size() - 1);
}

int addSkinnedMesh(GlbBuilder& glb, const geometry::Surface& surface, const rig::ShapeRig& rig,
                   const std::string& name) {
    std::vector<float> weights;
    weights.reserve(rig::kMaxInfluences * rig.weights.weights.size());
    for (const auto& vertex : rig.weights.weights)
        weights.insert(weights.end(), vertex.begin(), vertex.end());
    const int joints = glb.addJoints(rig.weights.joints);
    return glb.addMesh(surface, name, joints,
                       glb.addFloats(weights, "VEC4", rig::kMaxInfluences, Use::Vertices));
}

// Translation, rotation and scale of every joint of `skeleton` at every frame. The samplers
// share one time accessor and one accessor of unit scales.
void addAnimation(GlbBuilder& glb, const rig::Skeleton& skeleton,
                  const std::vector<int>& jointNodes, const rig::SampledClip& clip) {
    const std::vector<Eigen::Isometry3d> rest = rig::restTransforms(skeleton);
    const size_t frameCount = clip.frames.size();
    std::vector<float> times(frameCount);
    for (size_t k = 0; k < frameCount; ++k)
        times[k] = float(double(k) / clip.framesPerSecond);
    const int input = glb.addFloats(times, "SCALAR", 1, Use::Other, true);
    const int unitScales =
        glb.addFloats(std::vector<float>(3 * frameCount, 1.0f), "VEC3", 3, Use::Other);

    QJsonArray samplers, channels;
    auto channel = [&](int output, int node, const char* path) {
        samplers.append(
            QJsonObject{{"input", input}, {"interpolation", "LINEAR"}, {"output", output}});
        channels.append(QJsonObject{{"sampler", int(samplers.size() - 1)},
                                    {"target", QJsonObject{{"node", node}, {"path", path}}}});
    };
    std::vector<float> translations, rotations;
    for (size_t j = 0; j < skeleton.joints.size(); ++j) {
        const int parent = skeleton.joints[j].parent;
        const Eigen::Isometry3d restLocal = parent < 0 ? rest[j] : rest[parent].inverse() * rest[j];
        const Eigen::Quaterniond restRotation(restLocal.linear());
        translations.clear();
        rotations.clear();
        Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
        for (size_t k = 0; k < frameCount; ++k) {
            const rig::Pose& pose = clip.frames[k];
            geometry::Vec3 translation = restLocal.translation();
            if (parent < 0 && pose.rootTranslation.allFinite())
                translation += pose.rootTranslation;
            Eigen::Quaterniond rotation =
                (restRotation * rig::normalizedOrIdentity(pose.rotations[j])).normalized();
            // Keep neighbouring keys in one hemisphere, so that interpolation takes the short way.
            if (k > 0 && rotation.dot(previous) < 0.0)
                rotation.coeffs() = -rotation.coeffs();
            previous = rotation;
            for (int c = 0; c < 3; ++c)
                translations.push_back(float(translation[c]));
            for (double c : {rotation.x(), rotation.y(), rotation.z(), rotation.w()})
                rotations.push_back(float(c));
        }
        const int node = jointNodes[j];
        channel(glb.addFloats(translations, "VEC3", 3, Use::Other), node, "translation");
        channel(glb.addFloats(rotations, "VEC4", 4, Use::Other), node, "rotation");
        channel(unitScales, node, "scale");
    }
    glb.animations().append(
        QJsonObject{{"name", kAnimationName}, {"samplers", samplers}, {"channels", channels}});
}

Result<QByteArray> toGlb(const geometry::Model& model, std::span<const rig::ShapeRig> rigs,
                         const rig::SampledClip* clip) {
    GlbBuilder glb;
    const int root = glb.addNode({{"name", kRootNodeName}});
    std::vector<std::vector<int>> joints(model.shapes.size());
    reportProgress("writing", 0, model.shapes.size());
    for (size_t i = 0; i < model.shapes.size(); ++i) {
        const std::string name = "shape_" + std::to_string(i + 1);
        const rig::ShapeRig& rig = rigs[i];
        joints[i] = addJointNodes(glb, rig.skeleton, int(i));
        const int skin = addSkin(glb, rig.skeleton, joints[i], name);
        const int mesh = addSkinnedMesh(glb, model.shapes[i].surface, rig, name);
        glb.addChild(
            root,
            glb.addNode({{"name", QString::fromStdString(name)}, {"mesh", mesh}, {"skin", skin}}));
        // A piece's skeleton hangs from the joint it is attached to: one armature, which
        // moves it along as the joint moves.
        const rig::PieceAttachment& a = rig.attachedTo;
        if (a.attached() && a.shape < int(i) && size_t(a.joint) < joints[size_t(a.shape)].size()) {
            const Eigen::Isometry3d parent =
                rig::restTransforms(rigs[size_t(a.shape)].skeleton)[size_t(a.joint)];
            const Eigen::Isometry3d own = rig::restTransforms(rig.skeleton)[0];
            glb.node(joints[i][0]) = transformNode(
                riggedJointNodeName(int(i), rig.skeleton.joints[0].name), parent.inverse() * own);
            glb.addChild(joints[size_t(a.shape)][size_t(a.joint)], joints[i][0]);
        } else {
            glb.addChild(root, joints[i][0]);
        }
        reportProgress("writing", i + 1, model.shapes.size());
    }
    if (clip)
        addAnimation(glb, rigs[0].skeleton, joints[0], *clip);
    return glb.finish({root});
}

Result<void> validateInput(const geometry::Model& model, std::span<const rig::ShapeRig> rigs,
                           const rig::SampledClip* clip) {
    auto bad = [](const std::string& what) { return fail(ErrorCode::InvalidParameter, what); };
    if (model.shapes.empty())
        return fail(ErrorCode::EmptyInput, "there is no surface to write");
    if (rigs.size() != model.shapes.size())
        return bad("the model has " + std::to_string(model.shapes.size()) + " shapes but " +
                   std::to_string(rigs.size()) + " rigs were given: rig the model again");
    for (size_t i = 0; i < rigs.size(); ++i) {
        const std::string shape = "shape " + std::to_string(i + 1);
        const geometry::Surface& surface = model.shapes[i].surface;
        const rig::ShapeRig& rig = rigs[i];
        const int jointCount = static_cast<int>(rig.skeleton.joints.size());
        if (surface.positions.empty() || surface.triangles.empty())
            return bad(shape + " has an empty surface");
        if (surface.normals.size() != surface.positions.size())
            return bad(shape + " has no normal for every vertex");
        if (jointCount == 0)
            return bad(shape + " has no joints: rig the model first");
        if (const std::string problem = rig.skeleton.validate(); !problem.empty())
            return bad(shape + " has a broken skeleton: " + problem);
        if (rig.weights.joints.size() != surface.positions.size() ||
            rig.weights.weights.size() != surface.positions.size())
            return bad(shape + " has weights for " + std::to_string(rig.weights.weights.size()) +
                       " vertices but " + std::to_string(surface.positions.size()) +
                       " vertices: rig the model again");
        if (const std::string problem = rig.weights.validate(jointCount); !problem.empty())
            return bad(shape + " has broken skin weights: " + problem);
    }
    if (clip) {
        const size_t jointCount = rigs[0].skeleton.joints.size();
        if (clip->frames.empty())
            return bad("the motion has no frames");
        if (!(clip->framesPerSecond > 0.0) || !std::isfinite(clip->framesPerSecond))
            return bad("the motion's frame rate must be > 0, got " +
                       std::to_string(clip->framesPerSecond));
        for (size_t k = 0; k < clip->frames.size(); ++k)
            if (clip->frames[k].rotations.size() != jointCount)
                return bad("frame " + std::to_string(k) + " of the motion has " +
                           std::to_string(clip->frames[k].rotations.size()) +
                           " joint rotations but the first shape's skeleton has " +
                           std::to_string(jointCount) + " joints");
    }
    return {};
}

}  // namespace

std::string riggedJointNodeName(int shape, const std::string& joint) {
    return shape == 0 ? joint : "shape_" + std::to_string(shape + 1) + "/" + joint;
}

Result<void> writeRiggedGltf(const geometry::Model& model, std::span<const rig::ShapeRig> rigs,
                             const rig::SampledClip* clip, const QString& path) {
    if (auto valid = validateInput(model, rigs, clip); !valid)
        return valid;
    const Result<QByteArray> bytes = toGlb(model, rigs, clip);
    if (!bytes)
        return std::unexpected(bytes.error());
    return io::writeFileAtomically(path, *bytes);
}

}  // namespace inkrig::document
