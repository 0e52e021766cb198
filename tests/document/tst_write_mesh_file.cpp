#include <QtTest>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "file_size_limit.h"
#include "inkrig/document/write_mesh_file.h"
#include "synthetic_shapes.h"

using namespace inkrig;
using namespace inkrig::document;
using namespace inkrig::test;

namespace {

geometry::Model twoShapes() {
    std::vector<geometry::Outline> outlines{star(5), circle(40, 120, geometry::Vec2(400, 0))};
    auto model = geometry::buildModel(outlines, {});
    if (!model)
        qFatal("%s", model.error().message.c_str());
    return std::move(*model);
}

}  // namespace

class TestWriteMeshFile : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

private slots:
    void formatFromExtension() {
        QCOMPARE(meshFileFormatForPath("a/b.OBJ"), std::optional(MeshFileFormat::Obj));
        QCOMPARE(meshFileFormatForPath("x.glb"), std::optional(MeshFileFormat::Glb));
        QCOMPARE(meshFileFormatForPath("x.fbx"), std::nullopt);
    }

    void readsBackWithAssimp_data() {
        QTest::addColumn<QString>("name");
        QTest::newRow("obj") << "mesh.obj";
        QTest::newRow("ply") << "mesh.ply";
        QTest::newRow("stl") << "mesh.stl";
        QTest::newRow("glb") << "mesh.glb";
    }
    void readsBackWithAssimp() {
        QFETCH(QString, name);
        const geometry::Model model = twoShapes();
        const QString path = m_dir.filePath(name);
        auto written = writeMeshFile(model, path);
        QVERIFY2(written, written ? "" : written.error().message.c_str());

        Assimp::Importer importer;
        const aiScene* scene =
            importer.ReadFile(path.toStdString(), aiProcess_JoinIdenticalVertices);
        QVERIFY2(scene, importer.GetErrorString());
        size_t faces = 0, expectedFaces = 0, expectedVertices = 0, vertices = 0;
        for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
            faces += scene->mMeshes[m]->mNumFaces;
            vertices += scene->mMeshes[m]->mNumVertices;
        }
        for (const auto& shape : model.shapes) {
            expectedFaces += shape.surface.triangles.size();
            expectedVertices += shape.surface.positions.size();
        }
        QCOMPARE(faces, expectedFaces);
        if (name.endsWith(".stl"))
            return;  // STL stores no shared vertices or normals
        QCOMPARE(vertices, expectedVertices);
        if (name.endsWith(".obj") || name.endsWith(".glb"))
            QCOMPARE(scene->mNumMeshes, 2u);
        // Positions survive (as floats): the importers may reorder vertices, so compare the
        // bounds, and where meshes and order are kept (glTF) every vertex.
        Eigen::AlignedBox3d expectedBox, box;
        for (const auto& shape : model.shapes)
            for (const auto& p : shape.surface.positions)
                expectedBox.extend(p);
        for (unsigned m = 0; m < scene->mNumMeshes; ++m)
            for (unsigned v = 0; v < scene->mMeshes[m]->mNumVertices; ++v) {
                const aiVector3D& p = scene->mMeshes[m]->mVertices[v];
                box.extend(geometry::Vec3(p.x, p.y, p.z));
            }
        QVERIFY((box.min() - expectedBox.min()).norm() < 1e-3 &&
                (box.max() - expectedBox.max()).norm() < 1e-3);
        if (name.endsWith(".glb")) {
            const aiMesh* first = scene->mMeshes[0];
            const auto& surface = model.shapes[0].surface;
            QCOMPARE(size_t(first->mNumVertices), surface.positions.size());
            for (unsigned v = 0; v < first->mNumVertices; ++v)
                QVERIFY((geometry::Vec3(first->mVertices[v].x, first->mVertices[v].y,
                                        first->mVertices[v].z) -
                         surface.positions[v])
                            .norm() < 1e-3);
        }
    }

    void unsupportedExtensionFails() {
        auto written = writeMeshFile(twoShapes(), m_dir.filePath("mesh.fbx"));
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::UnsupportedFormat);
        QVERIFY(!QFile::exists(m_dir.filePath("mesh.fbx")));
    }

    void unwritablePathFails() {
        auto written = writeMeshFile(twoShapes(), m_dir.filePath("no/such/folder/mesh.obj"));
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::WriteFailed);
    }

    void emptyModelFailsAndKeepsTheOldFile() {
        const QString path = m_dir.filePath("keep.obj");
        {
            QFile file(path);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write("old");
        }
        auto written = writeMeshFile(geometry::Model{}, path);
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::EmptyInput);
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), QByteArray("old"));
    }

    // A full disk: every format fails with WriteFailed and leaves the old file whole.
    void fullDiskFailsAndKeepsTheOldFile_data() {
        QTest::addColumn<QString>("name");
        for (const char* name : {"full.obj", "full.ply", "full.stl", "full.glb"})
            QTest::newRow(name) << name;
    }
    void fullDiskFailsAndKeepsTheOldFile() {
        QFETCH(QString, name);
        QTemporaryDir folder;
        const QString path = folder.filePath(name);
        {
            QFile file(path);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write("old");
        }
        const geometry::Model model = twoShapes();
        Result<void> written;
        {
            const test::FileSizeLimit limit(2000);
            written = writeMeshFile(model, path);
        }
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::WriteFailed);
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), QByteArray("old"));
        QCOMPARE(QDir(folder.path()).entryList(QDir::Files | QDir::Hidden), QStringList{name});
    }
};

QTEST_APPLESS_MAIN(TestWriteMeshFile)
#include "tst_write_mesh_file.moc"
