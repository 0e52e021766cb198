#include <QtTest>

#include <map>
#include <set>

#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "figure_strokes.h"
#include "file_size_limit.h"
#include "inkrig/document/document.h"
#include "inkrig/document/write_rigged_gltf.h"
#include "inkrig/rig/pose.h"
#include "rig_fixtures.h"

using namespace inkrig;
using namespace inkrig::document;
using namespace inkrig::test;

namespace {

// Positions are hundreds of sketch units stored as float: about 1e-5 relative precision.
constexpr double kPositionTolerance = 2e-3;
constexpr double kRotationTolerance = 2e-5;
constexpr float kWeightTolerance = 1e-6f;

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
    Eigen::Matrix4d e;
    e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
        m.d4;
    return e;
}

/// Largest difference of the rotation parts and of the translations of two rigid transforms.
std::pair<double, double> difference(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
    return {(a.topLeftCorner<3, 3>() - b.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff(),
            (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm()};
}

/// A node's world transform, its own and its ancestors' local transforms taken from `local`
/// when listed there, else from the file.
Eigen::Matrix4d worldOf(const aiNode* node,
                        const std::map<std::string, Eigen::Matrix4d>& local = {}) {
    Eigen::Matrix4d world = Eigen::Matrix4d::Identity();
    for (; node; node = node->mParent) {
        const auto found = local.find(node->mName.C_Str());
        world = (found != local.end() ? found->second : toEigen(node->mTransformation)) * world;
    }
    return world;
}

/// The local transform a channel gives at key `k`: translation · rotation · scale.
Eigen::Matrix4d keyTransform(const aiNodeAnim* channel, unsigned k) {
    const aiVector3D& t = channel->mPositionKeys[k].mValue;
    const aiQuaternion& r = channel->mRotationKeys[k].mValue;
    const aiVector3D& s = channel->mScalingKeys[k].mValue;
    Eigen::Affine3d m = Eigen::Translation3d(t.x, t.y, t.z) *
                        Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized() *
                        Eigen::Scaling(double(s.x), double(s.y), double(s.z));
    return m.matrix();
}

const aiBone* findBone(const aiMesh* mesh, const std::string& name) {
    for (unsigned b = 0; b < mesh->mNumBones; ++b)
        if (name == mesh->mBones[b]->mName.C_Str())
            return mesh->mBones[b];
    return nullptr;
}

}  // namespace

class TestWriteRiggedGltf : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    std::map<QString, RiggedSample> m_samples;

    const RiggedSample& sample(const QString& name) {
        auto found = m_samples.find(name);
        if (found == m_samples.end())
            found = m_samples.emplace(name, rigSample(name)).first;
        return found->second;
    }

    void addSamples() { addExportSampleRows(); }

private slots:
    void jointNodeNames() {
        QCOMPARE(riggedJointNodeName(0, "root"), std::string("root"));
        QCOMPARE(riggedJointNodeName(1, "limb_2_joint_1"), std::string("shape_2/limb_2_joint_1"));
    }

    void samplesAreWhatTheTestsNeed() {
        QCOMPARE(sample("egg.json").rigs[0].skeleton.joints.size(), size_t(1));  // rigid: one joint
        QCOMPARE(sample("fontawesome_person.svg").model.shapes.size(), size_t(2));
        QVERIFY(sample("doll.json").rigs[0].skeleton.joints.size() > 5);
    }

    // A full disk: the rigged, animated export fails with WriteFailed and leaves the old
    // file whole (it used to be replaced by a truncated one and reported as written).
    void fullDiskFailsAndKeepsTheOldFile() {
        const RiggedSample& s = sample("doll.json");
        QTemporaryDir folder;
        const QString path = folder.filePath("doll.glb");
        {
            QFile file(path);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write("old");
        }
        Result<void> written;
        {
            const test::FileSizeLimit limit(100000);
            written = writeRiggedGltf(s.model, s.rigs, &s.clip, path);
        }
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::WriteFailed);
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), QByteArray("old"));
        QCOMPARE(QDir(folder.path()).entryList(QDir::Files | QDir::Hidden),
                 QStringList{"doll.glb"});
    }

    // Meshes, skin and rest pose read back with Assimp as they were written.
    void roundTrip_data() { addSamples(); }
    void roundTrip() {
        QFETCH(QString, name);
        QFETCH(bool, animated);
        const RiggedSample& s = sample(name);
        const QString path = m_dir.filePath(QString(name).replace('.', '_') +
                                            (animated ? "_animated" : "") + ".glb");
        auto written = writeRiggedGltf(s.model, s.rigs, animated ? &s.clip : nullptr, path);
        QVERIFY2(written, written ? "" : written.error().message.c_str());

        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(path.toStdString(), 0);
        QVERIFY2(scene, importer.GetErrorString());
        QCOMPARE(size_t(scene->mNumMeshes), s.model.shapes.size());
        QCOMPARE(scene->mNumAnimations, animated ? 1u : 0u);

        double worstRotation = 0.0, worstTranslation = 0.0;
        for (size_t i = 0; i < s.model.shapes.size(); ++i) {
            const geometry::Surface& surface = s.model.shapes[i].surface;
            const rig::ShapeRig& rig = s.rigs[i];
            const aiMesh* mesh = scene->mMeshes[i];
            QCOMPARE(std::string(mesh->mName.C_Str()), "shape_" + std::to_string(i + 1));
            QCOMPARE(size_t(mesh->mNumVertices), surface.positions.size());
            QCOMPARE(size_t(mesh->mNumFaces), surface.triangles.size());
            QVERIFY(mesh->HasNormals());
            // Vertex and face order survive, so weights compare vertex by vertex.
            for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
                const aiVector3D& p = mesh->mVertices[v];
                QVERIFY2((geometry::Vec3(p.x, p.y, p.z) - surface.positions[v]).norm() <
                             kPositionTolerance,
                         qPrintable(QString("vertex %1 moved").arg(v)));
            }
            for (unsigned f = 0; f < mesh->mNumFaces; ++f)
                for (int k = 0; k < 3; ++k)
                    QCOMPARE(int(mesh->mFaces[f].mIndices[k]), surface.triangles[f][k]);

            // Each shape has its own skin: its mesh has its own joints as bones, no others.
            QCOMPARE(size_t(mesh->mNumBones), rig.skeleton.joints.size());
            const std::vector<Eigen::Isometry3d> rest = rig::restTransforms(rig.skeleton);
            std::set<std::string> ownJoints;
            for (size_t j = 0; j < rig.skeleton.joints.size(); ++j) {
                const std::string jointName =
                    riggedJointNodeName(int(i), rig.skeleton.joints[j].name);
                ownJoints.insert(jointName);
                const aiBone* bone = findBone(mesh, jointName);
                QVERIFY2(bone, jointName.c_str());
                const auto [rotation, translation] =
                    difference(toEigen(bone->mOffsetMatrix), rest[j].inverse().matrix());
                QVERIFY2(rotation < kRotationTolerance && translation < kPositionTolerance,
                         jointName.c_str());

                // The node hierarchy carries the rest pose: parent joint, and world = rest.
                const aiNode* node = scene->mRootNode->FindNode(jointName.c_str());
                QVERIFY2(node, jointName.c_str());
                const int parent = rig.skeleton.joints[j].parent;
                QVERIFY(node->mParent);
                if (parent >= 0)
                    QCOMPARE(std::string(node->mParent->mName.C_Str()),
                             riggedJointNodeName(int(i), rig.skeleton.joints[parent].name));
                const auto [r, t] = difference(worldOf(node), rest[j].matrix());
                worstRotation = std::max(worstRotation, r);
                worstTranslation = std::max(worstTranslation, t);
                // Inverse bind matrix times the rest world transform: the identity.
                const auto [ir, it] = difference(toEigen(bone->mOffsetMatrix) * worldOf(node),
                                                 Eigen::Matrix4d::Identity());
                QVERIFY2(ir < kRotationTolerance && it < kPositionTolerance, jointName.c_str());
            }

            std::vector<std::map<std::string, float>> weights(mesh->mNumVertices);
            for (unsigned b = 0; b < mesh->mNumBones; ++b) {
                const aiBone* bone = mesh->mBones[b];
                for (unsigned w = 0; w < bone->mNumWeights; ++w) {
                    if (bone->mWeights[w].mWeight == 0.0f)
                        continue;  // Assimp's placeholder for an unused bone
                    QVERIFY2(ownJoints.contains(bone->mName.C_Str()), bone->mName.C_Str());
                    weights[bone->mWeights[w].mVertexId][bone->mName.C_Str()] +=
                        bone->mWeights[w].mWeight;
                }
            }
            for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
                std::map<std::string, float> expected;
                for (int k = 0; k < rig::kMaxInfluences; ++k)
                    if (rig.weights.weights[v][k] > 0.0f)
                        expected[riggedJointNodeName(
                            int(i), rig.skeleton.joints[rig.weights.joints[v][k]].name)] +=
                            rig.weights.weights[v][k];
                QVERIFY(weights[v].size() <= size_t(rig::kMaxInfluences));
                QCOMPARE(weights[v].size(), expected.size());
                float sum = 0.0f;
                for (const auto& [joint, weight] : expected) {
                    QVERIFY2(weights[v].contains(joint),
                             qPrintable(QString("vertex %1 lost %2").arg(v).arg(joint.c_str())));
                    QVERIFY(std::abs(weights[v].at(joint) - weight) <= kWeightTolerance);
                    sum += weights[v].at(joint);
                }
                QVERIFY(std::abs(sum - 1.0f) <= kWeightTolerance);
            }
            // The weights as an application reads them jump across no edge by more than half a
            // bone's weight (bone heat, the default; see tst_rig_skinning for every drawing).
            double largestJump = 0.0;
            for (unsigned f = 0; f < mesh->mNumFaces; ++f)
                for (int k = 0; k < 3; ++k) {
                    const auto& a = weights[mesh->mFaces[f].mIndices[k]];
                    const auto& b = weights[mesh->mFaces[f].mIndices[(k + 1) % 3]];
                    double change = 0.0;
                    for (const auto& [joint, weight] : a)
                        change += std::abs(weight - (b.contains(joint) ? b.at(joint) : 0.0f));
                    for (const auto& [joint, weight] : b)
                        change += a.contains(joint) ? 0.0 : weight;
                    largestJump = std::max(largestJump, 0.5 * change);
                }
            QVERIFY2(largestJump <= 0.5, qPrintable(QString::number(largestJump)));
        }
        qInfo("rest pose: largest rotation difference %.2g, translation %.2g", worstRotation,
              worstTranslation);
        QVERIFY(worstRotation < kRotationTolerance);
        QVERIFY(worstTranslation < kPositionTolerance);
    }

    // Every key of the animation reproduces rig::posedTransforms() of its frame.
    void animationReproducesThePoses_data() {
        QTest::addColumn<QString>("name");
        for (const char* name : {"doll.json", "hand.json", "sea_star.json", "robot.json",
                                 "egg.json", "fontawesome_person.svg"})
            QTest::newRow(name) << QString(name);
    }
    void animationReproducesThePoses() {
        QFETCH(QString, name);
        RiggedSample s = sample(name);
        // A root translation too, so that it is tested: the demo motion keeps the root still.
        for (size_t k = 0; k < s.clip.frames.size(); ++k)
            s.clip.frames[k].rootTranslation = geometry::Vec3(3.0 * k, -2.0 * k, 0.5 * k);
        const QString path = m_dir.filePath(QString(name).replace('.', '_') + "_posed.glb");
        auto written = writeRiggedGltf(s.model, s.rigs, &s.clip, path);
        QVERIFY2(written, written ? "" : written.error().message.c_str());

        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(path.toStdString(), 0);
        QVERIFY2(scene, importer.GetErrorString());
        QCOMPARE(scene->mNumAnimations, 1u);
        const aiAnimation* animation = scene->mAnimations[0];
        const rig::Skeleton& skeleton = s.rigs[0].skeleton;
        QCOMPARE(std::string(animation->mName.C_Str()), std::string("inkrig_motion"));
        QVERIFY(animation->mTicksPerSecond > 0.0);
        QCOMPARE(size_t(animation->mNumChannels), skeleton.joints.size());
        const double durationSeconds = animation->mDuration / animation->mTicksPerSecond;
        QVERIFY2(std::abs(durationSeconds - s.clip.durationSeconds()) < 1e-4,
                 qPrintable(QString("duration %1 s, expected %2 s")
                                .arg(durationSeconds)
                                .arg(s.clip.durationSeconds())));

        std::map<std::string, const aiNodeAnim*> channels;
        for (unsigned c = 0; c < animation->mNumChannels; ++c) {
            const aiNodeAnim* channel = animation->mChannels[c];
            channels[channel->mNodeName.C_Str()] = channel;
            QCOMPARE(size_t(channel->mNumPositionKeys), s.clip.frames.size());
            QCOMPARE(size_t(channel->mNumRotationKeys), s.clip.frames.size());
            QCOMPARE(size_t(channel->mNumScalingKeys), s.clip.frames.size());
            for (unsigned k = 0; k < channel->mNumPositionKeys; ++k) {
                const double expected = k / s.clip.framesPerSecond;
                QVERIFY(std::abs(channel->mPositionKeys[k].mTime / animation->mTicksPerSecond -
                                 expected) < 1e-4);
                QVERIFY(std::abs(channel->mRotationKeys[k].mTime / animation->mTicksPerSecond -
                                 expected) < 1e-4);
                QVERIFY(std::abs(channel->mScalingKeys[k].mTime / animation->mTicksPerSecond -
                                 expected) < 1e-4);
            }
        }
        for (const auto& joint : skeleton.joints)
            QVERIFY2(channels.contains(joint.name), joint.name.c_str());

        double worstRotation = 0.0, worstTranslation = 0.0;
        for (unsigned k = 0; k < s.clip.frames.size(); ++k) {
            std::map<std::string, Eigen::Matrix4d> local;
            for (const auto& [node, channel] : channels)
                local[node] = keyTransform(channel, k);
            const std::vector<Eigen::Isometry3d> posed =
                rig::posedTransforms(skeleton, s.clip.frames[k]);
            for (size_t j = 0; j < skeleton.joints.size(); ++j) {
                const aiNode* node = scene->mRootNode->FindNode(skeleton.joints[j].name.c_str());
                QVERIFY(node);
                const auto [r, t] = difference(worldOf(node, local), posed[j].matrix());
                worstRotation = std::max(worstRotation, r);
                worstTranslation = std::max(worstTranslation, t);
            }
        }
        qInfo("%zu frames: largest rotation difference %.2g, translation %.2g",
              s.clip.frames.size(), worstRotation, worstTranslation);
        QVERIFY(worstRotation < kRotationTolerance);
        QVERIFY(worstTranslation < kPositionTolerance);

        // Other shapes are not animated and stay at rest.
        for (size_t i = 1; i < s.rigs.size(); ++i)
            for (const auto& joint : s.rigs[i].skeleton.joints)
                QVERIFY(!channels.contains(riggedJointNodeName(int(i), joint.name)));
    }

    // A drawing in pieces is one character: the person icon's head (a separate circle) hangs
    // from its body and walks with it. Read back from the .glb, the head's root keeps its drawn
    // offset from the joint it hangs from, within 1% of the figure's height, at every frame.
    void piecesMoveWithTheJointTheyHangFrom() {
        RiggedSample s = sample("fontawesome_person.svg");
        QCOMPARE(s.rigs.size(), size_t(2));
        // The body turns and moves about its root, where the head hangs, as it walks.
        for (size_t k = 0; k < s.clip.frames.size(); ++k) {
            s.clip.frames[k].rootTranslation = geometry::Vec3(4.0 * k, std::sin(0.3 * k), 0.0);
            s.clip.frames[k].rotations[0] = Eigen::Quaterniond(
                Eigen::AngleAxisd(0.2 * std::sin(0.2 * k), geometry::Vec3::UnitZ()));
        }
        const rig::PieceAttachment& head = s.rigs[1].attachedTo;
        QVERIFY(head.attached());
        QCOMPARE(head.shape, 0);
        const QString path = m_dir.filePath("person_pieces.glb");
        QVERIFY(writeRiggedGltf(s.model, s.rigs, &s.clip, path));
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(path.toStdString(), 0);
        QVERIFY2(scene, importer.GetErrorString());
        const aiAnimation* animation = scene->mAnimations[0];
        std::map<std::string, const aiNodeAnim*> channels;
        for (unsigned c = 0; c < animation->mNumChannels; ++c)
            channels[animation->mChannels[c]->mNodeName.C_Str()] = animation->mChannels[c];
        const rig::Skeleton& body = s.rigs[0].skeleton;
        const rig::Skeleton& piece = s.rigs[1].skeleton;
        const aiNode* parent =
            scene->mRootNode->FindNode(body.joints[size_t(head.joint)].name.c_str());
        const aiNode* root =
            scene->mRootNode->FindNode(riggedJointNodeName(1, piece.joints[0].name).c_str());
        QVERIFY(parent && root);
        QCOMPARE(root->mParent, parent);
        Eigen::AlignedBox3d box;
        for (const auto& p : s.model.shapes[0].surface.positions)
            box.extend(p);
        for (const auto& p : s.model.shapes[1].surface.positions)
            box.extend(p);
        const double height = box.sizes().y();
        const geometry::Vec3 drawn =
            rig::restTransforms(body)[size_t(head.joint)].inverse() * piece.joints[0].position;
        double worst = 0.0;
        bool moved = false;
        for (unsigned k = 0; k < s.clip.frames.size(); ++k) {
            std::map<std::string, Eigen::Matrix4d> local;
            for (const auto& [node, channel] : channels)
                local[node] = keyTransform(channel, k);
            const Eigen::Matrix4d joint = worldOf(parent, local);
            const Eigen::Matrix4d own = worldOf(root, local);
            const geometry::Vec3 offset = (joint.inverse() * own).col(3).head<3>();
            worst = std::max(worst, (offset - drawn).norm());
            moved =
                moved || (own.col(3).head<3>() - piece.joints[0].position).norm() > 0.01 * height;
        }
        qInfo("the head's offset from its joint: at most %.2g of the figure's height off",
              worst / height);
        QVERIFY(moved);  // the demo motion moves the body, and the head with it
        QVERIFY(worst < 0.01 * height);
    }

    // A hand-keyed clip of a document, exported as `inkrig export` does and read back with
    // Assimp: at every key's frame each joint has the key's rotation, and a Constant key holds
    // until the next one.
    void keyFramedAnimationReimportsWithItsKeys() {
        Document doc;
        for (const auto& stroke : figureStrokes())
            QVERIFY(doc.addStroke(stroke));
        const rig::Skeleton& skeleton = doc.rigs()[0].skeleton;
        std::vector<int> every;
        for (int j = 0; j < int(skeleton.joints.size()); ++j)
            every.push_back(j);
        const std::pair<double, anim::Interpolation> keys[] = {{0.0, anim::Interpolation::Smooth},
                                                               {0.5, anim::Interpolation::Linear},
                                                               {1.0, anim::Interpolation::Constant},
                                                               {1.6, anim::Interpolation::Smooth}};
        for (size_t k = 0; k < std::size(keys); ++k) {
            for (int j = 1; j < int(skeleton.joints.size()); ++j)
                QVERIFY(doc.poseJoint(0, j,
                                      Eigen::Quaterniond(Eigen::AngleAxisd(
                                          0.1 * (k + 1) * (j % 3 - 1), Eigen::Vector3d::UnitZ()))));
            QVERIFY(doc.setRootTranslation(0, geometry::Vec3(4.0 * k, -3.0 * k, 0.0)));
            QVERIFY(doc.insertKeys(every, true, keys[k].first, keys[k].second));
        }
        const anim::Clip& clip = doc.animation();
        const rig::SampledClip baked = bakedAnimation(doc.state());
        const QString path = m_dir.filePath("keyed.glb");
        QVERIFY(writeRiggedGltf(doc.model(), doc.rigs(), &baked, path));

        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(path.toStdString(), 0);
        QVERIFY2(scene && scene->mNumAnimations == 1, importer.GetErrorString());
        const aiAnimation* animation = scene->mAnimations[0];
        std::map<std::string, const aiNodeAnim*> channels;
        for (unsigned c = 0; c < animation->mNumChannels; ++c)
            channels[animation->mChannels[c]->mNodeName.C_Str()] = animation->mChannels[c];
        QCOMPARE(channels.size(), skeleton.joints.size());
        // The file's pose at a frame, against the pose made of the keys themselves.
        auto check = [&](unsigned frame, size_t key) {
            rig::Pose expected;
            for (const auto& track : clip.rotations)
                expected.rotations.push_back(track.keys()[key].value);
            expected.rootTranslation = clip.rootTranslation.keys()[key].value;
            std::map<std::string, Eigen::Matrix4d> local;
            for (const auto& [node, channel] : channels) {
                if (frame >= channel->mNumRotationKeys)
                    return false;
                local[node] = keyTransform(channel, frame);
            }
            const auto posed = rig::posedTransforms(skeleton, expected);
            for (size_t j = 0; j < skeleton.joints.size(); ++j) {
                const aiNode* node = scene->mRootNode->FindNode(skeleton.joints[j].name.c_str());
                const auto [r, t] = difference(worldOf(node, local), posed[j].matrix());
                if (!node || r > kRotationTolerance || t > kPositionTolerance)
                    return false;
            }
            return true;
        };
        for (size_t k = 0; k < std::size(keys); ++k) {
            const auto frame = unsigned(std::lround(keys[k].first * clip.framesPerSecond));
            QVERIFY2(check(frame, k), qPrintable(QString("key %1, frame %2").arg(k).arg(frame)));
            QVERIFY(std::abs(channels.begin()->second->mRotationKeys[frame].mTime /
                                 animation->mTicksPerSecond -
                             keys[k].first) < 1e-4);
        }
        // The Constant key at 1.0 s holds to the frame before 1.6 s; the Linear one does not.
        QVERIFY(check(unsigned(std::lround(1.6 * clip.framesPerSecond)) - 1, 2));
        QVERIFY(!check(unsigned(std::lround(1.0 * clip.framesPerSecond)) - 1, 1));
    }

    void zeroAndNonFiniteRotationsCountAsIdentity() {
        RiggedSample s = sample("hand.json");
        s.clip.frames.resize(2);
        s.clip.frames[1].rotations[0] = Eigen::Quaterniond(0, 0, 0, 0);
        s.clip.frames[1].rotations.back() = Eigen::Quaterniond(NAN, 0, 0, 1);
        const QString path = m_dir.filePath("odd_rotations.glb");
        QVERIFY(writeRiggedGltf(s.model, s.rigs, &s.clip, path));
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(path.toStdString(), 0);
        QVERIFY(scene && scene->mNumAnimations == 1);
        for (unsigned c = 0; c < scene->mAnimations[0]->mNumChannels; ++c) {
            const aiQuaternion& q = scene->mAnimations[0]->mChannels[c]->mRotationKeys[1].mValue;
            QVERIFY(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) &&
                    std::isfinite(q.z));
        }
    }

    void emptyModelFails() {
        auto written = writeRiggedGltf(geometry::Model{}, {}, nullptr, m_dir.filePath("empty.glb"));
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::EmptyInput);
        QVERIFY(!QFile::exists(m_dir.filePath("empty.glb")));
    }

    void rigCountMismatchFails() {
        const RiggedSample& s = sample("fontawesome_person.svg");
        auto written = writeRiggedGltf(s.model, std::span(s.rigs).first(1), nullptr,
                                       m_dir.filePath("mismatch.glb"));
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::InvalidParameter);
        QVERIFY2(written.error().message.find("2 shapes but 1 rigs") != std::string::npos,
                 written.error().message.c_str());
    }

    void rigOfAnotherModelFails() {
        const RiggedSample& doll = sample("doll.json");
        const RiggedSample& egg = sample("egg.json");
        auto written = writeRiggedGltf(doll.model, egg.rigs, nullptr, m_dir.filePath("other.glb"));
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::InvalidParameter);
    }

    void rigWithoutJointsFails() {
        RiggedSample s = sample("egg.json");
        s.rigs[0].skeleton = {};
        auto written = writeRiggedGltf(s.model, s.rigs, nullptr, m_dir.filePath("nojoints.glb"));
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::InvalidParameter);
    }

    void clipWithWrongJointCountFails() {
        const RiggedSample& doll = sample("doll.json");
        const RiggedSample& egg = sample("egg.json");
        auto written =
            writeRiggedGltf(doll.model, doll.rigs, &egg.clip, m_dir.filePath("wrongclip.glb"));
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::InvalidParameter);
        QVERIFY2(written.error().message.find("joint") != std::string::npos,
                 written.error().message.c_str());
    }

    void clipWithoutFramesFails() {
        const RiggedSample& s = sample("egg.json");
        rig::SampledClip clip;
        auto written = writeRiggedGltf(s.model, s.rigs, &clip, m_dir.filePath("noframes.glb"));
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::InvalidParameter);
    }

    void clipWithZeroFrameRateFails() {
        const RiggedSample& s = sample("egg.json");
        rig::SampledClip clip = s.clip;
        clip.framesPerSecond = 0.0;
        auto written = writeRiggedGltf(s.model, s.rigs, &clip, m_dir.filePath("zerofps.glb"));
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::InvalidParameter);
    }

    void unwritablePathFails() {
        const RiggedSample& s = sample("egg.json");
        auto written =
            writeRiggedGltf(s.model, s.rigs, &s.clip, m_dir.filePath("no/such/folder/egg.glb"));
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::WriteFailed);
    }

    void failureKeepsTheOldFile() {
        const QString path = m_dir.filePath("keep.glb");
        {
            QFile file(path);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write("old");
        }
        const RiggedSample& s = sample("doll.json");
        rig::SampledClip clip;
        QVERIFY(!writeRiggedGltf(s.model, s.rigs, &clip, path));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), QByteArray("old"));
    }
};

QTEST_APPLESS_MAIN(TestWriteRiggedGltf)
#include "tst_write_rigged_gltf.moc"
