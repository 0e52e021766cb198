// Every rigged export passes the Khronos glTF validator (tools/gltf-validator) with no error.
// Fails, never skips, when node or the validator package is missing.
#include <QtTest>

#include "inkrig/document/write_mesh_file.h"
#include "inkrig/document/write_rigged_gltf.h"
#include "rig_fixtures.h"

using namespace inkrig;
using namespace inkrig::document;
using namespace inkrig::test;

class TestGltfValidator : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_node;

    /// Runs validate.js on a file; its report goes to the test log.
    void validate(const QString& path) {
        QProcess node;
        node.setProcessChannelMode(QProcess::MergedChannels);
        node.start(m_node, {INKRIG_GLTF_VALIDATOR, path});
        QVERIFY2(node.waitForStarted(),
                 qPrintable("cannot start " + m_node + ": " + node.errorString()));
        QVERIFY2(node.waitForFinished(120000), "the validator did not finish in 2 minutes");
        const QString report = QString::fromUtf8(node.readAll()).trimmed();
        for (const QString& line : report.split('\n'))
            qInfo("%s", qPrintable(line));
        QVERIFY2(node.exitStatus() == QProcess::NormalExit && node.exitCode() == 0,
                 qPrintable(
                     QString("the validator exited with %1: %2").arg(node.exitCode()).arg(report)));
        QVERIFY2(report.contains(": 0 errors,"), qPrintable(report));
    }

private slots:
    void initTestCase() {
        m_node = QStandardPaths::findExecutable("node");
        if (m_node.isEmpty())
            m_node = QStandardPaths::findExecutable("nodejs");
        QVERIFY2(!m_node.isEmpty(), "node is not installed: run scripts/setup-debian");
        QVERIFY2(QFile::exists(INKRIG_GLTF_VALIDATOR), INKRIG_GLTF_VALIDATOR " is missing");
    }

    void riggedExportIsValid_data() { addExportSampleRows(); }
    void riggedExportIsValid() {
        QFETCH(QString, name);
        QFETCH(bool, animated);
        const RiggedSample s = rigSample(name);
        const QString path = m_dir.filePath(QString(name).replace('.', '_') +
                                            (animated ? "_animated" : "") + ".glb");
        auto written = writeRiggedGltf(s.model, s.rigs, animated ? &s.clip : nullptr, path);
        QVERIFY2(written, written ? "" : written.error().message.c_str());
        validate(path);
    }

    // The unrigged export, for comparison.
    void meshExportIsValid() {
        const RiggedSample s = rigSample("fontawesome_person.svg");
        const QString path = m_dir.filePath("person_mesh.glb");
        auto written = writeMeshFile(s.model, path);
        QVERIFY2(written, written ? "" : written.error().message.c_str());
        validate(path);
    }

    // The check itself works: a broken file fails.
    void corruptFileFails() {
        const QString path = m_dir.filePath("corrupt.glb");
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("glTF\x02\x00\x00\x00garbage", 15);
        file.close();
        QProcess node;
        node.start(m_node, {INKRIG_GLTF_VALIDATOR, path});
        QVERIFY(node.waitForFinished(120000));
        QCOMPARE(node.exitCode(), 1);
    }
};

QTEST_APPLESS_MAIN(TestGltfValidator)
#include "tst_gltf_validator.moc"
