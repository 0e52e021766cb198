#include <cstdlib>

#include <QCoreApplication>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "document_fingerprint.h"
#include "figure_strokes.h"
#include "inkrig/document/autosave.h"
#include "inkrig/document/document.h"
#include "inkrig/document/project_file.h"

using namespace inkrig;
using namespace std::chrono_literals;
using document::Autosaver;
using document::Document;

namespace {

void drawFigure(Document& doc) {
    for (const auto& stroke : test::figureStrokes())
        if (!doc.addStroke(stroke))
            qFatal("figure stroke refused");
}

// The crashing half of crashLeavesARecoveryFile(), run in a child process: edits a document
// with autosave on, waits for the recovery file and dies without any clean-up.
[[noreturn]] void crashAfterAutosave(const QString& recoveryPath) {
    Document doc;
    doc.setFilePath("/somewhere/figure.inkrig");
    Autosaver autosaver(doc, recoveryPath, 20ms);
    QSignalSpy written(&autosaver, &Autosaver::recoveryWritten);
    drawFigure(doc);
    if (!written.wait(5000))
        std::_Exit(3);
    std::abort();
}

}  // namespace

class AutosaveTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString recovery(const QString& name = "doc.inkrig-recovery") const {
        return m_dir.filePath(name);
    }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }
    void cleanup() {
        for (const QString& file : Autosaver::findRecoveryFiles(m_dir.path()))
            QFile::remove(file);
    }

    void writesTheDocumentAfterAChange() {
        Document doc;
        Autosaver autosaver(doc, recovery(), 30ms);
        QSignalSpy written(&autosaver, &Autosaver::recoveryWritten);
        drawFigure(doc);
        QVERIFY(written.wait(5000));
        QCOMPARE(written.at(0).at(0).toString(), recovery());
        const auto file = document::loadProjectFile(recovery());
        QVERIFY2(file, file ? "" : file.error().message.c_str());
        QCOMPARE(document::writeProject(file->project), document::writeProject(doc.project()));
        QCOMPARE(file->recoveryOf, QString(""));
    }

    void collectsChangesWithinTheIntervalIntoOneWrite() {
        Document doc;
        Autosaver autosaver(doc, recovery(), 200ms);
        QSignalSpy written(&autosaver, &Autosaver::recoveryWritten);
        drawFigure(doc);  // six changes, well within 200 ms
        QVERIFY(written.wait(5000));
        QTest::qWait(300);
        QCOMPARE(written.count(), 1);
    }

    void writesNothingWithoutChanges() {
        Document doc;
        Autosaver autosaver(doc, recovery(), 10ms);
        QSignalSpy written(&autosaver, &Autosaver::recoveryWritten);
        QTest::qWait(100);
        QCOMPARE(written.count(), 0);
        QVERIFY(!QFile::exists(recovery()));
    }

    void savingRemovesTheRecoveryFile() {
        Document doc;
        Autosaver autosaver(doc, recovery(), 10ms);
        QSignalSpy written(&autosaver, &Autosaver::recoveryWritten);
        drawFigure(doc);
        QVERIFY(written.wait(5000));
        QVERIFY(QFile::exists(recovery()));
        QVERIFY(doc.save(m_dir.filePath("saved.inkrig")));
        QVERIFY(!QFile::exists(recovery()));
        // The next change writes it again, naming the saved file.
        QVERIFY(doc.resetPose() && doc.setJointSensitivity(2.0));
        QVERIFY(written.wait(5000));
        QCOMPARE(document::loadProjectFile(recovery())->recoveryOf, m_dir.filePath("saved.inkrig"));
    }

    void undoingBackToTheSavedStateRemovesIt() {
        Document doc;
        drawFigure(doc);
        QVERIFY(doc.save(m_dir.filePath("undo.inkrig")));
        Autosaver autosaver(doc, recovery(), 10ms);
        QSignalSpy written(&autosaver, &Autosaver::recoveryWritten);
        QVERIFY(doc.setJointSensitivity(2.0));
        QVERIFY(written.wait(5000));
        doc.undoStack().undo();
        QVERIFY(!QFile::exists(recovery()));
    }

    void discardRemovesIt() {
        Document doc;
        Autosaver autosaver(doc, recovery(), 10ms);
        QSignalSpy written(&autosaver, &Autosaver::recoveryWritten);
        drawFigure(doc);
        QVERIFY(written.wait(5000));
        autosaver.discard();
        QVERIFY(!QFile::exists(recovery()));
        QVERIFY(doc.setJointSensitivity(2.0));
        QTest::qWait(50);
        QVERIFY(!QFile::exists(recovery()));
    }

    void aFailedWriteIsReported() {
        Document doc;
        Autosaver autosaver(doc, "/proc/inkrig-no-such-place/doc.inkrig-recovery", 10ms);
        QSignalSpy failed(&autosaver, &Autosaver::recoveryFailed);
        drawFigure(doc);
        QVERIFY(failed.wait(5000));
        QVERIFY(failed.at(0).at(0).toString().contains("cannot save"));
    }

    void crashLeavesARecoveryFileThatRestores() {
        const QString path = recovery("crashed.inkrig-recovery");
        QProcess child;
        child.start(QCoreApplication::applicationFilePath(), {"--crash-after-autosave", path});
        QVERIFY(child.waitForFinished(30000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        const QStringList found = Autosaver::findRecoveryFiles(m_dir.path());
        QCOMPARE(found, QStringList{path});

        Document doc;
        const auto restored = doc.restoreRecovery(found[0]);
        QVERIFY2(restored, restored ? "" : restored.error().message.c_str());
        Document expected;
        drawFigure(expected);
        QCOMPARE(test::fingerprint(doc.state()), test::fingerprint(expected.state()));
        QCOMPARE(doc.filePath(), QString("/somewhere/figure.inkrig"));
        QVERIFY(!doc.undoStack().isClean());  // its changes were never saved
    }
};

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    if (argc == 3 && QByteArray(argv[1]) == "--crash-after-autosave")
        crashAfterAutosave(QString::fromLocal8Bit(argv[2]));
    AutosaveTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_autosave.moc"
