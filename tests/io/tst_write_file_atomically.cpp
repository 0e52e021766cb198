#include <QtTest>

#include "file_size_limit.h"
#include "inkrig/io/read_whole_file.h"
#include "inkrig/io/write_file_atomically.h"

using namespace inkrig;

// Every output file of Inkrig is written by writeFileAtomically(): the old file or the whole
// new one, never a part.
class TestWriteFileAtomically : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

    QString existing(const QString& name, const QByteArray& content) {
        const QString path = m_dir.filePath(name);
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly) || file.write(content) != content.size())
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }
    QStringList filesIn(const QString& folder) const {
        return QDir(folder).entryList(QDir::Files | QDir::Hidden, QDir::Name);
    }

private slots:
    void writesAndReplaces() {
        const QString path = existing("replace.bin", "old");
        const QByteArray bytes(100000, 'x');
        QVERIFY(io::writeFileAtomically(path, bytes));
        QCOMPARE(*io::readWholeFile(path, "replace.bin"), bytes);
    }

    // A full disk (here a file size limit, which fails writes the same way): the write fails,
    // says so, and the old file is whole.
    void shortWriteFailsAndKeepsTheOldFile_data() {
        QTest::addColumn<int>("size");
        QTest::newRow("bigger than a write buffer") << 1000000;
        QTest::newRow("smaller than a write buffer") << 9000;
    }
    void shortWriteFailsAndKeepsTheOldFile() {
        QFETCH(int, size);
        QTemporaryDir folder;
        const QString path = folder.filePath("keep.glb");
        {
            QFile file(path);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write("precious");
        }
        Result<void> written;
        {
            const test::FileSizeLimit limit(4096);
            written = io::writeFileAtomically(path, QByteArray(size, 'y'));
        }
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::WriteFailed);
        QVERIFY2(written.error().message.starts_with("cannot write '" + path.toStdString() + "': "),
                 written.error().message.c_str());
        QCOMPARE(*io::readWholeFile(path, "keep.glb"), QByteArray("precious"));
        QCOMPARE(filesIn(folder.path()), QStringList{"keep.glb"});
    }

    void missingFolderFails() {
        const auto written = io::writeFileAtomically(m_dir.filePath("no/such/folder/x"), "x");
        QVERIFY(!written);
        QCOMPARE(written.error().code, ErrorCode::WriteFailed);
    }

    void failingStepBeforeReplaceKeepsTheOldFile() {
        QTemporaryDir folder;
        const QString path = folder.filePath("project.inkrig");
        {
            QFile file(path);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write("old");
        }
        bool ran = false;
        io::AtomicWriteOptions options;
        options.verb = "save";
        options.beforeReplace = [&]() -> Result<void> {
            ran = true;
            return fail(ErrorCode::WriteFailed, "no backup");
        };
        const auto written = io::writeFileAtomically(path, "new", options);
        QVERIFY(ran);
        QVERIFY(!written);
        QCOMPARE(written.error().message, std::string("no backup"));
        QCOMPARE(*io::readWholeFile(path, "p"), QByteArray("old"));
        QCOMPARE(filesIn(folder.path()), QStringList{"project.inkrig"});
        // The verb names what failed.
        const auto refused =
            io::writeFileAtomically(folder.filePath("none/x.inkrig"), "x", {.verb = "save"});
        QVERIFY(refused.error().message.starts_with("cannot save '"));
    }

    void readingSaysWhatIsWrong() {
        QCOMPARE(io::readWholeFile(m_dir.filePath("none"), "none").error().code,
                 ErrorCode::FileNotFound);
        QCOMPARE(io::readWholeFile(m_dir.path(), "folder").error().code, ErrorCode::FileUnreadable);
        QCOMPARE(*io::readWholeFile(existing("empty", ""), "empty"), QByteArray());
    }
};

QTEST_APPLESS_MAIN(TestWriteFileAtomically)
#include "tst_write_file_atomically.moc"
