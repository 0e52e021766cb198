#include <QDir>
#include <QFileInfo>
#include <QTest>

#include "inkrig/anim/find_motion_chains.h"
#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/anim/measure_retarget_quality.h"
#include "inkrig/anim/retarget_motion.h"
#include "inkrig/bvh/read_bvh.h"
#include "rig_fixtures.h"

using namespace inkrig;

// Every real clip in ../shared/data/bvh retargeted onto the doll, in both planes, with the
// automatic mapping: the quality measures, printed as a table (the README quotes it)
// and held to limits. Real clips are varied (Y-up and Z-up, T- and A-poses, CMU, Bandai,
// Mixamo-style names, fingers), so this is where the mapping meets the world.
class RetargetCorpusTest : public QObject {
    Q_OBJECT

    test::Rigged m_doll;
    struct Totals {
        double direction = 0, raw = 0, slide = 0;
        int files = 0;
    } m_totals[2];

private slots:
    void initTestCase() { m_doll = test::rigFile(test::samplePath("doll")); }

    void realClipsOntoTheDoll_data() {
        QTest::addColumn<QString>("path");
        QTest::addColumn<bool>("sketch");
        const QDir folder(QString(INKRIG_SHARED_DATA_DIR) + "/bvh");
        const QStringList files = folder.entryList({"*.bvh"}, QDir::Files, QDir::Name);
        QVERIFY2(files.size() >= 10, qPrintable(folder.path()));
        for (const QString& file : files) {
            QTest::addRow("%s, sketch", qPrintable(file)) << folder.filePath(file) << true;
            QTest::addRow("%s, 3d", qPrintable(file)) << folder.filePath(file) << false;
        }
    }
    void realClipsOntoTheDoll() {
        QFETCH(QString, path);
        QFETCH(bool, sketch);
        const auto imported = bvh::readBvhFile(path.toStdString());
        QVERIFY2(imported, imported ? "" : imported.error().message.c_str());
        const anim::MotionClip& clip = imported->clip;
        const rig::Skeleton& skeleton = m_doll.rigs[0].skeleton;
        const auto mapping = anim::mapMotionToSkeleton(clip, skeleton);
        QVERIFY2(mapping, mapping ? "" : mapping.error().message.c_str());
        // A human clip drives head, both arms, both legs and the root, whatever the file calls
        // them; a clip without limbs (a test file of three joints) drives less.
        const auto chains = anim::findMotionChains(clip);
        QVERIFY(chains);
        const bool human = chains->find(anim::ChainKind::LeftArm) &&
                           chains->find(anim::ChainKind::RightArm) &&
                           chains->find(anim::ChainKind::LeftLeg) &&
                           chains->find(anim::ChainKind::RightLeg);
        if (human)
            QVERIFY2(mapping->joints.size() >= 6,
                     qPrintable(QString::number(mapping->joints.size())));
        anim::RetargetParams params;
        params.plane = sketch ? anim::RetargetPlane::Sketch : anim::RetargetPlane::Full3D;
        const auto result = anim::retargetMotion(clip, skeleton, *mapping, params);
        QVERIFY2(result, result ? "" : result.error().message.c_str());
        QCOMPARE(result->clip.validate(skeleton.joints.size()), std::string());
        QCOMPARE(result->tally.frames, clip.frameCount());
        const auto quality =
            anim::measureRetargetQuality(clip, skeleton, *mapping, result->clip, params);
        QVERIFY2(quality, quality ? "" : quality.error().message.c_str());
        const bool side = result->tally.views[anim::LimbGroup::Legs] == anim::SketchView::Side;
        qInfo("| %s | %s | %zu | %.2f° | %.1f° | %.1f° | %.3f |",
              qPrintable(QFileInfo(path).fileName()),
              !sketch ? "3d" : side ? "sketch, side" : "sketch, front",
              clip.frameCount(), quality->meanTargetErrorDegrees,
              quality->maxTargetErrorDegrees, quality->meanBoneToSegmentDegrees,
              quality->footSlideLegsPerSecond);
        QVERIFY(std::isfinite(quality->meanTargetErrorDegrees));
        // What is left is what hinges (which turn in the drawing's plane only), joint limits
        // and, in the sketch plane, bones held at rest while they point at the viewer cost.
        // Seen from the front, boxing (fists thrown at the viewer) costs most, 15°; seen from
        // the side, CMU's forward jumps (deep crouches and leg swings against the doll's
        // limits), 22°; in 3D a drawing's knees and elbows cannot bend towards the viewer.
        const double limit = !sketch ? 35.0 : side ? 25.0 : 16.0;
        QVERIFY2(quality->meanTargetErrorDegrees < limit,
                 qPrintable(QString::number(quality->meanTargetErrorDegrees)));
        Totals& totals = m_totals[sketch ? 0 : 1];
        totals.direction += quality->meanTargetErrorDegrees;
        totals.raw += quality->meanBoneToSegmentDegrees;
        totals.slide += quality->footSlideLegsPerSecond;
        ++totals.files;
    }

    void cleanupTestCase() {
        // Over the corpus, in the sketch plane (the default), bones follow within 9° on average.
        if (m_totals[0].files > 0)
            QVERIFY2(m_totals[0].direction / m_totals[0].files < 9.0,
                     qPrintable(QString::number(m_totals[0].direction / m_totals[0].files)));
        for (int plane = 0; plane < 2; ++plane)
            if (m_totals[plane].files > 0)
                qInfo("| mean of %d files | %s | | %.2f° | | %.1f° | %.3f |", m_totals[plane].files,
                      plane == 0 ? "sketch" : "3d", m_totals[plane].direction / m_totals[plane].files,
                      m_totals[plane].raw / m_totals[plane].files,
                      m_totals[plane].slide / m_totals[plane].files);
    }
};

QTEST_APPLESS_MAIN(RetargetCorpusTest)
#include "tst_retarget_corpus.moc"
