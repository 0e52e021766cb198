// The one way in and out of a document (document_files.h): open, import, export.
#include <QTemporaryDir>
#include <QTest>

#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "figure_strokes.h"
#include "inkrig/anim/clip.h"
#include "inkrig/document/document_files.h"
#include "inkrig/document/project_file.h"
#include "inkrig/rig/make_demo_motion.h"

using namespace inkrig;
using namespace inkrig::document;
using namespace inkrig::test;

namespace {

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
    return std::ranges::any_of(
        warnings, [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

}  // namespace

class TestDocumentFiles : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

private slots:
    // Outlines become strokes 1, 2, …; the file's warnings come first, then the model's (the
    // figure's strokes overlap and are united).
    void outlinesBecomeAProjectWithEveryWarning() {
        const std::vector<Outline> strokes = figureStrokes();
        const Warnings fromFile{{WarningCode::SpecksDropped, "dropped 2 specks"}};
        auto opened = projectFromOutlines(strokes, fromFile);
        QVERIFY2(opened, opened ? "" : opened.error().message.c_str());
        QCOMPARE(opened->state.strokes->size(), strokes.size());
        QCOMPARE((*opened->state.strokes)[0].id, StrokeId(1));
        QCOMPARE(opened->version, 0);
        QVERIFY(!opened->state.rigs->empty());
        QVERIFY(opened->warnings.size() >= 2);
        QCOMPARE(opened->warnings.front(), std::string("dropped 2 specks"));
        QVERIFY(mentions(opened->warnings, "united into one shape"));
    }

    void importReadsTheFile() {
        auto opened = importOutlines(QString(INKRIG_RESOURCES_DIR) + "/sketches/doll.json");
        QVERIFY2(opened, opened ? "" : opened.error().message.c_str());
        QVERIFY(!opened->state.model->shapes.empty());
        auto missing = importOutlines(m_dir.filePath("none.json"));
        QVERIFY(!missing);
        QCOMPARE(missing.error().code, ErrorCode::FileNotFound);
    }

    // A saved project opens with its version and its model's warnings, which the studio and
    // `inkrig info` now both show; a broken one names the file.
    void projectOpensWithItsWarnings() {
        Project project;
        for (const Outline& stroke : figureStrokes())
            project.strokes.push_back({StrokeId(project.strokes.size() + 1), stroke});
        const QString path = m_dir.filePath("figure.inkrig");
        QVERIFY(saveProjectFile(project, path, false));
        auto opened = loadProject(path);
        QVERIFY2(opened, opened ? "" : opened.error().message.c_str());
        QCOMPARE(opened->version, kProjectFormatVersion);
        QVERIFY(mentions(opened->warnings, "united into one shape"));

        project.inflation.amount = -1;  // read back, refused when the state is built
        const QString bad = m_dir.filePath("bad.inkrig");
        QVERIFY(saveProjectFile(project, bad, false));
        auto refused = loadProject(bad);
        QVERIFY(!refused);
        QVERIFY2(refused.error().message.starts_with("bad.inkrig: "),
                 refused.error().message.c_str());
    }

    // Export by suffix: .glb with the animation sampled, .obj the surface; nothing for an empty
    // state or an unknown suffix.
    void exportFollowsTheSuffix() {
        auto opened = projectFromOutlines(figureStrokes());
        QVERIFY(opened);
        DocumentState state = opened->state;
        state.animation = std::make_shared<const anim::Clip>(
            anim::keyEveryFrame(rig::makeDemoMotion(state.rigs->front().skeleton, 1.0)));
        const QString glb = m_dir.filePath("figure.glb");
        QVERIFY(exportState(state, glb));
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(glb.toStdString(), 0);
        QVERIFY2(scene, importer.GetErrorString());
        QCOMPARE(scene->mNumAnimations, 1u);
        QCOMPARE(size_t(scene->mNumMeshes), state.model->shapes.size());
        QVERIFY(exportState(state, m_dir.filePath("figure.obj")));
        QVERIFY(QFile::exists(m_dir.filePath("figure.obj")));

        auto unknown = exportState(state, m_dir.filePath("figure.fbx"));
        QVERIFY(!unknown);
        QCOMPARE(unknown.error().code, ErrorCode::UnsupportedFormat);
        auto empty = exportState(DocumentState::empty(), m_dir.filePath("empty.glb"));
        QVERIFY(!empty);
        QCOMPARE(empty.error().code, ErrorCode::EmptyInput);
        QVERIFY(!QFile::exists(m_dir.filePath("empty.glb")));
    }
};

QTEST_GUILESS_MAIN(TestDocumentFiles)
#include "tst_document_files.moc"
