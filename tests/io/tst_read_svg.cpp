#include <cmath>
#include <numbers>

#include <QtTest>

#include <QBuffer>
#include <QImage>

#include "inkrig/io/read_svg.h"
#include "io_test_support.h"

using inkrig::ErrorCode;
using inkrig::geometry::Vec2;
using inkrig::io::OutlineFile;
using inkrig::io::ReadOptions;
using inkrig::io::readSvg;
using namespace inkrig::io::test;

namespace {

constexpr double kPi = std::numbers::pi;

QString messageOf(const inkrig::Result<OutlineFile>& result) {
    return result ? QString("(no error)") : QString::fromStdString(result.error().message);
}

Eigen::AlignedBox2d boundsOf(const OutlineFile& file) {
    Eigen::AlignedBox2d box;
    for (const auto& outline : file.outlines)
        for (const Vec2& p : outline.points)
            box.extend(p);
    return box;
}

QByteArray svg(const QByteArray& viewBox, const QByteArray& body) {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" + viewBox + "\">" + body +
           "</svg>";
}

}  // namespace

class TestReadSvg : public QObject {
    Q_OBJECT

private slots:
    // Outlines are in viewBox units, whatever the raster size.
    void circleInViewBoxUnits_data() {
        QTest::addColumn<int>("rasterSize");
        QTest::newRow("256") << 256;
        QTest::newRow("1024") << 1024;
        QTest::newRow("2048") << 2048;
    }

    void circleInViewBoxUnits() {
        QFETCH(int, rasterSize);
        ReadOptions options;
        options.rasterSize = rasterSize;
        const auto read =
            readSvg(svg("0 0 100 100", "<circle cx=\"50\" cy=\"50\" r=\"40\"/>"), options);
        QVERIFY2(read, qPrintable(messageOf(read)));
        QCOMPARE(read->outlines.size(), size_t(1));
        QCOMPARE(checkTracedOutlines(*read), QString());
        const double expected = kPi * 40 * 40;
        QVERIFY2(std::abs(filledArea(*read) - expected) < 0.01 * expected,
                 qPrintable(QString::number(filledArea(*read))));
        const auto box = boundsOf(*read);
        QVERIFY((box.min() - Vec2(10, 10)).norm() < 0.5);
        QVERIFY((box.max() - Vec2(90, 90)).norm() < 0.5);
    }

    // y is mirrored: something at the top of the drawing has large y.
    void yPointsUp() {
        const auto read =
            readSvg(svg("0 0 100 100", "<rect x=\"20\" y=\"0\" width=\"30\" height=\"10\"/>"));
        QVERIFY2(read, qPrintable(messageOf(read)));
        const auto box = boundsOf(*read);
        QVERIFY2(std::abs(box.min().y() - 90) < 0.2 && std::abs(box.max().y() - 100) < 0.2,
                 qPrintable(QString("%1 %2").arg(box.min().y()).arg(box.max().y())));
        QVERIFY(std::abs(box.min().x() - 20) < 0.2 && std::abs(box.max().x() - 50) < 0.2);
    }

    // The raster keeps the viewBox's aspect and its origin: the viewBox maps onto itself.
    void viewBoxAspectAndOrigin_data() {
        QTest::addColumn<QByteArray>("viewBox");
        QTest::addColumn<double>("cx");
        QTest::addColumn<double>("cy");
        QTest::addColumn<double>("r");
        QTest::newRow("wide") << QByteArray("0 0 576 512") << 500.0 << 100.0 << 60.0;
        QTest::newRow("tall") << QByteArray("0 0 320 512") << 160.0 << 400.0 << 100.0;
        QTest::newRow("offset origin") << QByteArray("-50 -50 100 100") << 10.0 << 20.0 << 15.0;
    }

    void viewBoxAspectAndOrigin() {
        QFETCH(QByteArray, viewBox);
        QFETCH(double, cx);
        QFETCH(double, cy);
        QFETCH(double, r);
        const QByteArray circle =
            QString("<circle cx=\"%1\" cy=\"%2\" r=\"%3\"/>").arg(cx).arg(cy).arg(r).toUtf8();
        const auto read = readSvg(svg(viewBox, circle));
        QVERIFY2(read, qPrintable(messageOf(read)));
        QCOMPARE(read->outlines.size(), size_t(1));
        const auto numbers = viewBox.split(' ');
        const double minY = numbers[1].toDouble();
        const double height = numbers[3].toDouble();
        const Vec2 expectedCentre(cx, 2 * minY + height - cy);
        const auto box = boundsOf(*read);
        QVERIFY2((box.center() - expectedCentre).norm() < 0.3,
                 qPrintable(QString("%1 %2").arg(box.center().x()).arg(box.center().y())));
        QVERIFY2(std::abs(box.sizes().x() - 2 * r) < 0.5 && std::abs(box.sizes().y() - 2 * r) < 0.5,
                 "the circle is not round: the aspect was lost");
    }

    void sizeFromWidthAndHeight() {
        const QByteArray data =
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"60\" height=\"30\">"
            "<rect x=\"10\" y=\"5\" width=\"20\" height=\"10\"/></svg>";
        const auto read = readSvg(data);
        QVERIFY2(read, qPrintable(messageOf(read)));
        QVERIFY(std::abs(filledArea(*read) - 200) < 2);
    }

    // Like the game-icons files: a full black square, then the white figure.
    void figureOnBackgroundSquare() {
        const auto read = readSvg(svg("0 0 512 512",
                                      "<path d=\"M0 0h512v512H0z\"/>"
                                      "<path fill=\"#fff\" d=\"M100 100h200v100H100z\"/>"));
        QVERIFY2(read, qPrintable(messageOf(read)));
        QCOMPARE(read->outlines.size(), size_t(1));
        QVERIFY2(std::abs(filledArea(*read) - 200 * 100) < 100,
                 qPrintable(QString::number(filledArea(*read))));
    }

    // Like Font Awesome: holes come from opposite winding.
    void holeFromWinding() {
        const auto read =
            readSvg(svg("0 0 100 100", "<path d=\"M10 10h80v80H10z M30 30v40h40V30z\"/>"));
        QVERIFY2(read, qPrintable(messageOf(read)));
        QCOMPARE(countPieces(*read), 1);
        QCOMPARE(countHoles(*read), 1);
        QVERIFY(std::abs(filledArea(*read) - (6400 - 1600)) < 20);
    }

    void emptyData() {
        const auto read = readSvg("");
        QVERIFY(!read);
        QCOMPARE(read.error().code, ErrorCode::EmptyInput);
    }

    void invalidSvg_data() {
        QTest::addColumn<QByteArray>("data");
        QTest::newRow("garbage") << QByteArray("garbage <<< not xml");
        QTest::newRow("broken xml")
            << QByteArray("<svg xmlns=\"http://www.w3.org/2000/svg\"><rect");
        QTest::newRow("not svg") << QByteArray("<?xml version=\"1.0\"?><html><body/></html>");
    }

    void invalidSvg() {
        QFETCH(QByteArray, data);
        const auto read = readSvg(data);
        QVERIFY(!read);
        QCOMPARE(read.error().code, ErrorCode::ParseError);
        QVERIFY2(messageOf(read).contains("not a valid SVG"), qPrintable(messageOf(read)));
    }

    void drawsNothing() {
        const auto read = readSvg(svg("0 0 10 10", ""));
        QVERIFY(!read);
        QCOMPARE(read.error().code, ErrorCode::NoForeground);
        QVERIFY2(messageOf(read).contains("no figure"), qPrintable(messageOf(read)));
    }

    // Without a QGuiApplication Qt has no fonts and would abort on text: it is refused. The
    // fuzzer's find: an attribute with an undeclared prefix stopped the namespace-aware look
    // for text at the <svg> element, while Qt's renderer (which reads without namespaces) went
    // on, laid the text out and aborted. The looks read as the renderer does; where the XML
    // itself breaks off, any text tag counts.
    void textWithoutGuiApplication_data() {
        QTest::addColumn<QByteArray>("data");
        QTest::addColumn<int>("line");
        QTest::newRow("text")
            << QByteArray(
                   "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">\n"
                   "<rect width=\"10\" height=\"10\"/>\n"
                   "<text x=\"10\" y=\"50\" font-size=\"40\">Hi</text></svg>")
            << 3;
        QTest::newRow("behind an undeclared prefix (the fuzzer's input)")
            << QByteArray(
                   "<svg xmlns=\"http://www.w3.org/2000/svg\" w:dth=\"10\" "
                   "height=\"10\"><text x=\"1\" y=\"8\">A</text><rect width=\"4\" "
                   "height=\"4\"/></svg>")
            << 1;
        QTest::newRow("broken XML after the text")
            << QByteArray(
                   "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" "
                   "height=\"10\"><rect width=\"4\" height=\"4\"/>\n<text x=\"1\" "
                   "y=\"8\">A</text><rect width=\"4\" height=\"4\" & /></svg>")
            << 2;
    }
    void textWithoutGuiApplication() {
        QFETCH(QByteArray, data);
        QFETCH(int, line);
        const auto read = readSvg(data);
        QVERIFY(!read);
        QCOMPARE(read.error().code, ErrorCode::UnsupportedFormat);
        QVERIFY2(messageOf(read).contains(QString("line %1: the drawing contains text").arg(line)),
                 qPrintable(messageOf(read)));
    }

    void compressedSvg() {
        const auto read = readSvg(QByteArray("\x1f\x8b\x08\x00rest of a gzip stream"));
        QVERIFY(!read);
        QCOMPARE(read.error().code, ErrorCode::UnsupportedFormat);
    }

    // The same prefix must not hide a linked image from the look for them either.
    void linkedImageBehindAnUndeclaredPrefixIsNotRead() {
        const QByteArray data =
            "<svg xmlns=\"http://www.w3.org/2000/svg\" "
            "xmlns:xlink=\"http://www.w3.org/1999/xlink\" w:dth=\"100\" height=\"100\" "
            "viewBox=\"0 0 100 100\">\n<rect x=\"20\" y=\"20\" width=\"60\" height=\"60\"/>\n"
            "<image xlink:href=\"/etc/hostname\" width=\"100\" height=\"100\"/></svg>";
        const auto read = readSvg(data);
        QVERIFY2(read, qPrintable(messageOf(read)));
        bool dropped = false;
        for (const inkrig::Warning& warning : read->warnings)
            dropped = dropped || warning.code == inkrig::WarningCode::LinkedFileIgnored;
        QVERIFY(dropped);
    }

    // An <image> that names a file is left out with a warning, never read: a drawing from
    // someone else must not make us open files on this machine. A data: URL is traced.
    void linkedImagesAreNeverRead_data() {
        QTest::addColumn<QByteArray>("attribute");
        QTest::addColumn<bool>("traced");
        QImage figure(40, 40, QImage::Format_RGB32);
        figure.fill(Qt::black);
        QBuffer png;
        png.open(QIODevice::WriteOnly);
        QVERIFY(figure.save(&png, "PNG"));
        static QTemporaryDir files;
        const QString path = files.filePath("figure.png");
        QVERIFY(figure.save(path));
        QTest::newRow("xlink:href, absolute path")
            << QByteArray("xlink:href=\"" + path.toUtf8() + "\"/>") << false;
        QTest::newRow("href, file URL, with content")
            << QByteArray("href=\"file://" + path.toUtf8() + "\"><title>t</title></image>")
            << false;
        QTest::newRow("data: URL")
            << QByteArray("xlink:href=\"data:image/png;base64," + png.data().toBase64() + "\"/>")
            << true;
    }
    void linkedImagesAreNeverRead() {
        QFETCH(QByteArray, attribute);
        QFETCH(bool, traced);
        const QByteArray data =
            "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\""
            " viewBox=\"0 0 100 40\">\n<circle cx=\"20\" cy=\"20\" r=\"15\"/>\n"
            "<image x=\"60\" y=\"0\" width=\"40\" height=\"40\" " +
            attribute + "\n</svg>";
        const auto read = readSvg(data);
        QVERIFY2(read, qPrintable(messageOf(read)));
        QCOMPARE(read->outlines.size(), size_t(traced ? 2 : 1));
        QCOMPARE(boundsOf(*read).max().x() > 60.0, traced);
        const bool warned = !read->warnings.empty() &&
                            read->warnings.front().code == inkrig::WarningCode::LinkedFileIgnored;
        QCOMPARE(warned, !traced);
        if (warned)
            QVERIFY2(read->warnings.front().message.starts_with("line 3: the <image> of \""),
                     read->warnings.front().message.c_str());
    }

    // Path data is bounded before Qt renders it (a scribble of 20 000 long segments took 40 s):
    // refused at the line where it passes the bound; a drawing just under it is read.
    void tooMuchPathDataIsRefused() {
        const auto scribble = [](int segments) {
            QByteArray d = "M 0 0";
            for (int i = 0; i < segments; ++i)
                d += " L " + QByteArray::number((i * 37) % 100) + " " +
                     QByteArray::number((i * 61) % 100);
            return svg("0 0 100 100", "\n<path d=\"" + d + " Z\"/>");
        };
        const auto refused = readSvg(scribble(5000));
        QVERIFY(!refused);
        QCOMPARE(refused.error().code, ErrorCode::TooLarge);
        QVERIFY2(refused.error().message.starts_with("line 2: the drawing's path data has more "
                                                     "than 10000 numbers"),
                 qPrintable(messageOf(refused)));
        QVERIFY(readSvg(svg("0 0 100 100", "<path d=\"M10 10h80v80H10z\"/>")));
        QVERIFY(readSvg(scribble(200)));
    }

    void invalidOptions() {
        ReadOptions options;
        options.rasterSize = 0;
        const auto read = readSvg(svg("0 0 10 10", "<circle cx=\"5\" cy=\"5\" r=\"3\"/>"), options);
        QVERIFY(!read);
        QCOMPARE(read.error().code, ErrorCode::InvalidParameter);
    }
};

QTEST_APPLESS_MAIN(TestReadSvg)
#include "tst_read_svg.moc"
