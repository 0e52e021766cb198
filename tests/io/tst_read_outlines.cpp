#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QPainter>
#include <QTemporaryDir>
#include <QtTest>

#include "inkrig/io/read_outlines.h"
#include "inkrig/io/write_outline_json.h"
#include "io_test_support.h"

using inkrig::ErrorCode;
using inkrig::geometry::Outline;
using inkrig::io::OutlineFile;
using inkrig::io::readOutlines;
using namespace inkrig::io::test;

namespace {

QString messageOf(const inkrig::Result<OutlineFile>& result) {
    return result ? QString("(no error)") : QString::fromStdString(result.error().message);
}

QByteArray pngOfDisc() {
    QImage image(100, 100, QImage::Format_RGB32);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(Qt::NoPen);
        painter.setBrush(Qt::black);
        painter.drawEllipse(QPointF(50, 50), 30, 30);
    }
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return buffer.data();
}

const QByteArray kSquareJson = R"({"outlines": [[[0, 0], [4, 0], [4, 4], [0, 4]]]})";
const QByteArray kCircleSvg =
    R"(<?xml version="1.0"?><svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">)"
    R"(<circle cx="50" cy="50" r="30"/></svg>)";
// Bytes that are no known format.
const QByteArray kGarbage = QByteArray::fromHex("00ff13a7c0de5b2f9911e4") + QByteArray(200, '\x07');

}  // namespace

class TestReadOutlines : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

    QString writeFile(const QString& name, const QByteArray& data) {
        const QString path = m_dir.filePath(name);
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly))
            qFatal("cannot write %s", qPrintable(path));
        file.write(data);
        return path;
    }

    void expectFailure(const QString& path, ErrorCode code, const QString& text) {
        const auto read = readOutlines(path);
        QVERIFY2(!read, "the file was accepted");
        QCOMPARE(read.error().code, code);
        QVERIFY2(messageOf(read).startsWith(QDir::toNativeSeparators(path)),
                 qPrintable(messageOf(read)));
        QVERIFY2(messageOf(read).contains(text), qPrintable(messageOf(read)));
    }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    // Each supported type, by content and extension agreeing; then with a misleading name.
    void readsByContent_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("data");
        QTest::addColumn<double>("area");
        QTest::newRow("json") << "square.json" << kSquareJson << 16.0;
        QTest::newRow("svg") << "circle.svg" << kCircleSvg << 2827.4;
        QTest::newRow("png") << "disc.png" << pngOfDisc() << 2827.4;
        QTest::newRow("PNG upper case") << "DISC.PNG" << pngOfDisc() << 2827.4;
        QTest::newRow("png named .json") << "disc.json" << pngOfDisc() << 2827.4;
        QTest::newRow("png named .jpg") << "disc.jpg" << pngOfDisc() << 2827.4;
        QTest::newRow("json named .png") << "square.png" << kSquareJson << 16.0;
        QTest::newRow("svg named .txt") << "circle.txt" << kCircleSvg << 2827.4;
        QTest::newRow("no extension") << "square" << kSquareJson << 16.0;
        QTest::newRow("json with BOM") << "bom.json" << ("\xef\xbb\xbf" + kSquareJson) << 16.0;
    }

    void readsByContent() {
        QFETCH(QString, name);
        QFETCH(QByteArray, data);
        QFETCH(double, area);
        const auto read = readOutlines(writeFile(name, data));
        QVERIFY2(read, qPrintable(messageOf(read)));
        QCOMPARE(read->outlines.size(), size_t(1));
        QVERIFY2(std::abs(filledArea(*read) - area) < 0.01 * area,
                 qPrintable(QString::number(filledArea(*read))));
    }

    void readsGifAndJpegFiles_data() {
        QTest::addColumn<QByteArray>("format");
        QTest::newRow("gif") << QByteArray("GIF");
        QTest::newRow("jpeg") << QByteArray("JPEG");
    }

    void readsGifAndJpegFiles() {
        QFETCH(QByteArray, format);
        QImage image;
        QVERIFY(image.loadFromData(pngOfDisc(), "PNG"));
        QBuffer buffer;
        buffer.open(QIODevice::WriteOnly);
        if (format == "GIF")
            image = image.convertToFormat(QImage::Format_Indexed8);
        if (!image.save(&buffer, format.constData()))
            QSKIP("this Qt cannot write " + format + "; reading it is covered by the shape corpus");
        const auto read = readOutlines(writeFile("disc." + format.toLower(), buffer.data()));
        QVERIFY2(read, qPrintable(messageOf(read)));
        QCOMPARE(countPieces(*read), 1);
    }

    // The same readers on bytes in memory: the name's extension decides only when the content
    // does not, and starts the messages.
    void readsDataInMemory() {
        const auto png = inkrig::io::readOutlineData(pngOfDisc(), "disc.json");
        QVERIFY2(png, qPrintable(messageOf(png)));
        QCOMPARE(countPieces(*png), 1);
        const auto json = inkrig::io::readOutlineData(kSquareJson, "square");
        QVERIFY2(json, qPrintable(messageOf(json)));
        QCOMPARE(filledArea(*json), 16.0);
        const auto garbage = inkrig::io::readOutlineData(kGarbage, "pasted.gif");
        QVERIFY(!garbage);
        QCOMPARE(garbage.error().code, ErrorCode::ParseError);
        QVERIFY2(messageOf(garbage).startsWith("pasted.gif: not a readable GIF image"),
                 qPrintable(messageOf(garbage)));
        const auto empty = inkrig::io::readOutlineData({}, "nothing.svg");
        QCOMPARE(empty.error().code, ErrorCode::EmptyInput);
    }

    void jsonWrittenAndReadBack() {
        const std::vector<Outline> outlines = {{{{0, 0}, {3, 0}, {0, 3}}, {}, false}};
        const QString path = writeFile("written.json", inkrig::io::writeOutlineJson(outlines));
        const auto read = readOutlines(path);
        QVERIFY2(read, qPrintable(messageOf(read)));
        QCOMPARE(read->outlines[0].points, outlines[0].points);
    }

    void missingFile() {
        expectFailure(m_dir.filePath("no-such-file.png"), ErrorCode::FileNotFound, "no such file");
        const auto read = readOutlines(QString());
        QVERIFY(!read);
        QCOMPARE(read.error().code, ErrorCode::FileNotFound);
    }

    void emptyFile() {
        expectFailure(writeFile("empty.json", {}), ErrorCode::EmptyInput, "the file is empty");
        expectFailure(writeFile("empty.png", {}), ErrorCode::EmptyInput, "the file is empty");
    }

    void directory() {
        QVERIFY(QDir(m_dir.path()).mkpath("folder.svg"));
        expectFailure(m_dir.filePath("folder.svg"), ErrorCode::FileUnreadable, "is a folder");
    }

    void noPermission() {
        const QString path = writeFile("locked.json", kSquareJson);
        QVERIFY(QFile::setPermissions(path, QFileDevice::Permissions()));
        QFile probe(path);
        if (probe.open(QIODevice::ReadOnly))
            QSKIP("running with rights that read any file (root); permissions cannot be tested");
        expectFailure(path, ErrorCode::FileUnreadable, "cannot be read");
    }

    void garbageWithUnknownName() {
        const QString path = writeFile("garbage.bin", kGarbage);
        expectFailure(path, ErrorCode::UnsupportedFormat, "not a file type Inkrig reads");
        expectFailure(path, ErrorCode::UnsupportedFormat, "(.json)");
        expectFailure(path, ErrorCode::UnsupportedFormat, ".png, .gif, .jpg, .jpeg");
        expectFailure(writeFile("notes.txt", "just some words\n"), ErrorCode::UnsupportedFormat,
                      "Inkrig reads outline files (.json), SVG drawings (.svg)");
    }

    // Garbage under a known name is handed to that reader, which says what it expected.
    void garbageWithKnownName_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("text");
        QTest::newRow("png") << "garbage.png"
                             << "not a readable PNG image";
        QTest::newRow("gif") << "garbage.gif"
                             << "not a readable GIF image";
        QTest::newRow("jpeg") << "garbage.jpeg"
                              << "not a readable JPEG image";
        QTest::newRow("svg") << "garbage.svg"
                             << "not a valid SVG drawing";
        QTest::newRow("json") << "garbage.json"
                              << "line 1, column 1";
    }

    void garbageWithKnownName() {
        QFETCH(QString, name);
        QFETCH(QString, text);
        expectFailure(writeFile(name, kGarbage), ErrorCode::ParseError, text);
    }

    void truncatedPng() {
        const QByteArray png = pngOfDisc();
        expectFailure(writeFile("truncated.png", png.left(png.size() / 3)), ErrorCode::ParseError,
                      "not a readable PNG image");
    }

    void readerErrorsNameTheFile() {
        const QString path = writeFile("bad.json", "{\"outlines\": []}");
        expectFailure(path, ErrorCode::EmptyInput, "outlines: the file has no outlines");
        expectFailure(writeFile("blank.png",
                                [] {
                                    QImage image(20, 20, QImage::Format_RGB32);
                                    image.fill(Qt::white);
                                    QBuffer buffer;
                                    buffer.open(QIODevice::WriteOnly);
                                    image.save(&buffer, "PNG");
                                    return buffer.data();
                                }()),
                      ErrorCode::NoForeground, "the image has no figure");
    }
};

QTEST_APPLESS_MAIN(TestReadOutlines)
#include "tst_read_outlines.moc"
