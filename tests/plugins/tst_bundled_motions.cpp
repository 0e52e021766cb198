#include <QFile>
#include <QTest>

#include "bundled_motions.h"
#include "inkrig/bvh/read_bvh.h"

using namespace inkrig;

// The clips in resources/motions are exactly what the project's own generator makes (so they
// can be remade, and none is a copy of a real clip), and they import cleanly.
class BundledMotionsTest : public QObject {
    Q_OBJECT

private slots:
    void filesAreWhatTheGeneratorMakes_data() {
        QTest::addColumn<int>("index");
        const auto motions = tools::bundledMotions();
        for (size_t i = 0; i < motions.size(); ++i)
            QTest::newRow(motions[i].fileName.c_str()) << int(i);
    }
    void filesAreWhatTheGeneratorMakes() {
        QFETCH(int, index);
        const tools::BundledMotion motion = tools::bundledMotions()[index];
        QFile file(QString(INKRIG_RESOURCES_DIR) + "/motions/" +
                   QString::fromStdString(motion.fileName));
        QVERIFY2(file.open(QIODevice::ReadOnly),
                 "missing: run inkrig-make-motions resources/motions");
        const QByteArray bytes = file.readAll();
        const auto made = bvh::writeBvh(anim::makeProceduralMotion(motion.params),
                                        tools::bundledMotionOptions());
        QVERIFY(made);
        QVERIFY2(bytes == QByteArray::fromStdString(*made),
                 "resources/motions differs from the generator: run inkrig-make-motions "
                 "resources/motions and check the change");
        const auto imported = bvh::readBvh(bytes.toStdString());
        QVERIFY2(imported, imported ? "" : imported.error().message.c_str());
        QVERIFY(imported->warnings.empty());
        QCOMPARE(imported->clip.validate(), std::string());
        QVERIFY(imported->clip.frameCount() >= 60);
    }
};

QTEST_APPLESS_MAIN(BundledMotionsTest)
#include "tst_bundled_motions.moc"
