#include "inkrig/document/write_rigged_gltf.h"

#include <cmath>
#include <exception>
#include <memory>
#include <vector>

#include "assimp_export.h"

#include "inkrig/rig/pose.h"

namespace inkrig::document {
namespace {

const char* const kRootNodeName = "inkrig_model";
const char* const kAnimationName = "inkrig_motion";

aiMatrix4x4 toAssimpMatrix(const Eigen::Isometry3d& transform) {
    const Eigen::Matrix4d m = transform.matrix();
    // aiMatrix4x4 is row-major with the translation in the last column, like Eigen's matrix.
    return aiMatrix4x4(static_cast<ai_real>(m(0, 0)), static_cast<ai_real>(m(0, 1)),
                       static_cast<ai_real>(m(0, 2)), static_cast<ai_real>(m(0, 3)),
                       static_cast<ai_real>(m(1, 0)), static_cast<ai_real>(m(1, 1)),
                       static_cast<ai_real>(m(1, 2)), static_cast<ai_real>(m(1, 3)),
                       static_cast<ai_real>(m(2, 0)), static_cast<ai_real>(m(2, 1)),
                       static_cast<ai_real>(m(2, 2)), static_cast<ai_real>(m(2, 3)), 0, 0, 0, 1);
}

aiMesh* toSkinnedMesh(const geometry::Surface& surface, const rig::ShapeRig& rig, int shape,
                      const std::string& name) {
    aiMesh* mesh = toAssimpMesh(surface, name);

    // Assimp stores weights per bone; every joint becomes a bone, even one that moves no
    // vertex, so the skin lists the whole skeleton.
    const auto& joints = rig.skeleton.joints;
    const std::vector<Eigen::Isometry3d> rest = rig::restTransforms(rig.skeleton);
    std::vector<std::vector<aiVertexWeight>> perJoint(joints.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v)
        for (int k = 0; k < rig::kMaxInfluences; ++k)
            if (rig.weights.weights[v][k] > 0.0f)
                perJoint[rig.weights.joints[v][k]].emplace_back(v, rig.weights.weights[v][k]);
    mesh->mNumBones = static_cast<unsigned>(joints.size());
    mesh->mBones = new aiBone*[mesh->mNumBones];
    for (size_t j = 0; j < joints.size(); ++j) {
        auto* bone = new aiBone;
        bone->mName = riggedJointNodeName(shape, joints[j].name);
        bone->mOffsetMatrix = toAssimpMatrix(rest[j].inverse());
        bone->mNumWeights = static_cast<unsigned>(perJoint[j].size());
        if (bone->mNumWeights > 0) {
            bone->mWeights = new aiVertexWeight[bone->mNumWeights];
            std::copy(perJoint[j].begin(), perJoint[j].end(), bone->mWeights);
        }
        mesh->mBones[j] = bone;
    }
    return mesh;
}

// The joint tree of one skeleton as nodes whose local transforms are the rest pose relative
// to the parent joint. Returns every joint's node, the root's first.
std::vector<aiNode*> toJointNodes(const rig::Skeleton& skeleton, int shape) {
    const std::vector<Eigen::Isometry3d> rest = rig::restTransforms(skeleton);
    std::vector<aiNode*> nodes(skeleton.joints.size());
    std::vector<std::vector<aiNode*>> children(skeleton.joints.size());
    for (size_t j = 0; j < skeleton.joints.size(); ++j) {
        const int parent = skeleton.joints[j].parent;
        nodes[j] = new aiNode(riggedJointNodeName(shape, skeleton.joints[j].name));
        nodes[j]->mTransformation =
            toAssimpMatrix(parent < 0 ? rest[j] : rest[parent].inverse() * rest[j]);
        if (parent >= 0)
            children[parent].push_back(nodes[j]);
    }
    for (size_t j = 0; j < nodes.size(); ++j)
        if (!children[j].empty())
            nodes[j]->addChildren(static_cast<unsigned>(children[j].size()), children[j].data());
    return nodes;
}

aiAnimation* toAssimpAnimation(const rig::Skeleton& skeleton, const rig::SampledClip& clip) {
    const std::vector<Eigen::Isometry3d> rest = rig::restTransforms(skeleton);
    const unsigned frameCount = static_cast<unsigned>(clip.frames.size());
    auto* animation = new aiAnimation;
    animation->mName = kAnimationName;
    // One tick a frame: the exporter divides key times by this to write seconds.
    animation->mTicksPerSecond = clip.framesPerSecond;
    animation->mDuration = frameCount - 1;
    animation->mNumChannels = static_cast<unsigned>(skeleton.joints.size());
    animation->mChannels = new aiNodeAnim*[animation->mNumChannels];
    for (size_t j = 0; j < skeleton.joints.size(); ++j) {
        const int parent = skeleton.joints[j].parent;
        const Eigen::Isometry3d restLocal = parent < 0 ? rest[j] : rest[parent].inverse() * rest[j];
        const Eigen::Quaterniond restRotation(restLocal.linear());
        auto* channel = new aiNodeAnim;
        channel->mNodeName = riggedJointNodeName(0, skeleton.joints[j].name);
        // Assimp's readers and writers expect all three key kinds on a channel (DESIGN.md).
        channel->mNumPositionKeys = channel->mNumRotationKeys = channel->mNumScalingKeys =
            frameCount;
        channel->mPositionKeys = new aiVectorKey[frameCount];
        channel->mRotationKeys = new aiQuatKey[frameCount];
        channel->mScalingKeys = new aiVectorKey[frameCount];
        for (unsigned k = 0; k < frameCount; ++k) {
            const rig::Pose& pose = clip.frames[k];
            geometry::Vec3 translation = restLocal.translation();
            if (parent < 0 && pose.rootTranslation.allFinite())
                translation += pose.rootTranslation;
            const Eigen::Quaterniond rotation =
                (restRotation * rig::normalizedOrIdentity(pose.rotations[j])).normalized();
            const double time = k;
            channel->mPositionKeys[k] = aiVectorKey(time, toAssimp(translation));
            channel->mRotationKeys[k] = aiQuatKey(
                time, aiQuaternion(
                          static_cast<ai_real>(rotation.w()), static_cast<ai_real>(rotation.x()),
                          static_cast<ai_real>(rotation.y()), static_cast<ai_real>(rotation.z())));
            channel->mScalingKeys[k] = aiVectorKey(time, aiVector3D(1, 1, 1));
        }
        animation->mChannels[j] = channel;
    }
    return animation;
}

std::unique_ptr<aiScene> toAssimpScene(const geometry::Model& model,
                                       std::span<const rig::ShapeRig> rigs,
                                       const rig::SampledClip* clip) {
    auto scene = std::make_unique<aiScene>();
    scene->mRootNode = new aiNode(kRootNodeName);
    scene->mNumMaterials = 1;
    scene->mMaterials = new aiMaterial* [1] { new aiMaterial };
    const unsigned count = static_cast<unsigned>(model.shapes.size());
    scene->mNumMeshes = count;
    scene->mMeshes = new aiMesh*[count];
    std::vector<aiNode*> children;
    std::vector<std::vector<aiNode*>> joints(count);
    for (unsigned i = 0; i < count; ++i) {
        const std::string name = "shape_" + std::to_string(i + 1);
        scene->mMeshes[i] =
            toSkinnedMesh(model.shapes[i].surface, rigs[i], static_cast<int>(i), name);
        auto* meshNode = new aiNode(name);
        meshNode->mNumMeshes = 1;
        meshNode->mMeshes = new unsigned[1]{i};
        children.push_back(meshNode);
        joints[i] = toJointNodes(rigs[i].skeleton, static_cast<int>(i));
        // A piece's skeleton hangs from the joint it is attached to: one armature, which
        // moves it along as the joint moves.
        const rig::PieceAttachment& a = rigs[i].attachedTo;
        if (a.attached() && a.shape < int(i) && size_t(a.joint) < joints[size_t(a.shape)].size()) {
            const Eigen::Isometry3d parent = rig::restTransforms(rigs[size_t(a.shape)].skeleton)[size_t(a.joint)];
            const Eigen::Isometry3d own = rig::restTransforms(rigs[i].skeleton)[0];
            joints[i][0]->mTransformation = toAssimpMatrix(parent.inverse() * own);
            joints[size_t(a.shape)][size_t(a.joint)]->addChildren(1, &joints[i][0]);
        } else {
            children.push_back(joints[i][0]);
        }
    }
    scene->mRootNode->addChildren(static_cast<unsigned>(children.size()), children.data());
    if (clip) {
        scene->mNumAnimations = 1;
        scene->mAnimations = new aiAnimation* [1] { toAssimpAnimation(rigs[0].skeleton, *clip) };
    }
    return scene;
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
    return exportScene(*toAssimpScene(model, rigs, clip), "glb2", path);
}

}  // namespace inkrig::document
