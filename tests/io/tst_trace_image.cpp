#include <cmath>
#include <numbers>

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QRandomGenerator>
#include <QtTest>

#include "inkrig/io/trace_image.h"
#include "io_test_support.h"

using inkrig::ErrorCode;
using inkrig::WarningCode;
using inkrig::geometry::Vec2;
using inkrig::io::OutlineFile;
using inkrig::io::ReadOptions;
using inkrig::io::traceImage;
using namespace inkrig::io::test;

namespace {

constexpr double kPi = std::numbers::pi;

QImage canvas(int width, int height, QColor background,
              QImage::Format format = QImage::Format_RGB32) {
    QImage image(width, height, format);
    image.fill(background);
    return image;
}

void drawDisc(QImage& image, QPointF centre, double radius, QColor colour) {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(Qt::NoPen);
    painter.setBrush(colour);
    painter.drawEllipse(centre, radius, radius);
}

void fillRect(QImage& image, QRect rect, QColor colour) {
    QPainter painter(&image);
    painter.fillRect(rect, colour);
}

QString messageOf(const inkrig::Result<OutlineFile>& result) {
    return result ? QString("(no error)") : QString::fromStdString(result.error().message);
}

Vec2 centroid(const std::vector<Vec2>& points) {
    Vec2 sum(0, 0);
    for (const Vec2& p : points)
        sum += p;
    return sum / static_cast<double>(points.size());
}

double distanceToPolygon(const Vec2& p, const std::vector<Vec2>& polygon) {
    double best = INFINITY;
    for (size_t i = 0; i < polygon.size(); ++i) {
        const Vec2& a = polygon[i];
        const Vec2& b = polygon[(i + 1) % polygon.size()];
        const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        best = std::min(best, (p - (a + t * (b - a))).norm());
    }
    return best;
}

}  // namespace

class TestTraceImage : public QObject {
    Q_OBJECT

private slots:
    void singleColourHasNoFigure_data() {
        QTest::addColumn<QImage>("image");
        QTest::newRow("white") << canvas(64, 48, Qt::white);
        QTest::newRow("black") << canvas(64, 48, Qt::black);
        QTest::newRow("grey") << canvas(64, 48, QColor(120, 130, 140));
        QTest::newRow("transparent") << canvas(64, 48, Qt::transparent, QImage::Format_ARGB32);
        QTest::newRow("opaque with alpha channel")
            << canvas(64, 48, Qt::red, QImage::Format_ARGB32);
        QTest::newRow("one pixel") << canvas(1, 1, Qt::white);
    }

    void singleColourHasNoFigure() {
        QFETCH(QImage, image);
        const auto traced = traceImage(image);
        QVERIFY(!traced);
        QCOMPARE(traced.error().code, ErrorCode::NoForeground);
        QVERIFY2(messageOf(traced).contains("the image has no figure"),
                 qPrintable(messageOf(traced)));
    }

    void backgroundColourIsNamed() {
        const auto traced = traceImage(canvas(10, 10, QColor(0x12, 0x34, 0x56)));
        QVERIFY(!traced);
        QVERIFY2(messageOf(traced).contains("every pixel matches the background colour #123456"),
                 qPrintable(messageOf(traced)));
    }

    void nullImage() {
        const auto traced = traceImage(QImage());
        QVERIFY(!traced);
        QCOMPARE(traced.error().code, ErrorCode::EmptyInput);
    }

    void invalidOptions_data() {
        QTest::addColumn<int>("rasterSize");
        QTest::addColumn<double>("minSpeckFraction");
        QTest::addColumn<double>("simplifyTolerance");
        QTest::addColumn<double>("backgroundTolerance");
        QTest::addColumn<QString>("field");
        QTest::newRow("raster too small") << 8 << 0.001 << 0.7 << 0.2 << "rasterSize";
        QTest::newRow("raster too large") << 100000 << 0.001 << 0.7 << 0.2 << "rasterSize";
        QTest::newRow("negative speck") << 1024 << -0.1 << 0.7 << 0.2 << "minSpeckFraction";
        QTest::newRow("speck fraction 1") << 1024 << 1.0 << 0.7 << 0.2 << "minSpeckFraction";
        QTest::newRow("NaN tolerance")
            << 1024 << 0.001 << double(NAN) << 0.2 << "simplifyTolerance";
        QTest::newRow("negative tolerance") << 1024 << 0.001 << -1.0 << 0.2 << "simplifyTolerance";
        QTest::newRow("background 0") << 1024 << 0.001 << 0.7 << 0.0 << "backgroundTolerance";
        QTest::newRow("background 1") << 1024 << 0.001 << 0.7 << 1.0 << "backgroundTolerance";
    }

    void invalidOptions() {
        QFETCH(int, rasterSize);
        QFETCH(double, minSpeckFraction);
        QFETCH(double, simplifyTolerance);
        QFETCH(double, backgroundTolerance);
        QFETCH(QString, field);
        ReadOptions options;
        options.rasterSize = rasterSize;
        options.minSpeckFraction = minSpeckFraction;
        options.simplifyTolerance = simplifyTolerance;
        options.backgroundTolerance = backgroundTolerance;
        QImage image = canvas(50, 50, Qt::white);
        drawDisc(image, {25, 25}, 10, Qt::black);
        const auto traced = traceImage(image, options);
        QVERIFY(!traced);
        QCOMPARE(traced.error().code, ErrorCode::InvalidParameter);
        QVERIFY2(messageOf(traced).startsWith(field), qPrintable(messageOf(traced)));
    }

    // A black disc on white: one counter-clockwise piece of the right size and place, y up.
    void discOnWhite() {
        QImage image = canvas(400, 300, Qt::white);
        drawDisc(image, {150, 100}, 80, Qt::black);
        const auto traced = traceImage(image);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QCOMPARE(traced->outlines.size(), size_t(1));
        QVERIFY(traced->warnings.empty());
        QCOMPARE(checkTracedOutlines(*traced), QString());
        QVERIFY(std::abs(filledArea(*traced) - kPi * 80 * 80) < 0.01 * kPi * 80 * 80);
        const Vec2 c = centroid(traced->outlines[0].points);
        QVERIFY2((c - Vec2(150, 300 - 100)).norm() < 1.0,
                 qPrintable(QString("%1 %2").arg(c.x()).arg(c.y())));
    }

    void discWithSpecks() {
        QImage image = canvas(400, 400, Qt::white);
        drawDisc(image, {200, 200}, 150, Qt::black);
        image.setPixel(10, 10, qRgb(0, 0, 0));
        image.setPixel(390, 20, qRgb(0, 0, 0));
        image.setPixel(20, 385, qRgb(0, 0, 0));
        const auto traced = traceImage(image);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QCOMPARE(countPieces(*traced), 1);
        QCOMPARE(countHoles(*traced), 0);
        QCOMPARE(traced->warnings.size(), size_t(1));
        QCOMPARE(traced->warnings[0].code, WarningCode::SpecksDropped);
        const QString message = QString::fromStdString(traced->warnings[0].message);
        QVERIFY2(message.contains("dropped 3 specks"), qPrintable(message));
    }

    void largerSpecksKeptOnRequest() {
        QImage image = canvas(400, 400, Qt::white);
        drawDisc(image, {200, 200}, 150, Qt::black);
        fillRect(image, QRect(5, 5, 5, 5), Qt::black);
        QCOMPARE(countPieces(traceImage(image).value()), 1);
        ReadOptions keepAll;
        keepAll.minSpeckFraction = 0.0;
        const auto traced = traceImage(image, keepAll);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QCOMPARE(countPieces(*traced), 2);
        QVERIFY(traced->warnings.empty());
    }

    void tinyHolesAreFilled() {
        QImage image = canvas(300, 300, Qt::white);
        drawDisc(image, {150, 150}, 120, Qt::black);
        image.setPixel(150, 150, qRgb(255, 255, 255));
        const auto traced = traceImage(image);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QCOMPARE(traced->outlines.size(), size_t(1));
        QVERIFY(hasWarning(*traced, WarningCode::SpecksDropped));
        QVERIFY(traced->warnings[0].message.find("1 tiny hole") != std::string::npos);
    }

    // Opacity decides when the background is transparent, whatever the colours.
    void discWithAlpha_data() {
        QTest::addColumn<QColor>("colour");
        QTest::newRow("red") << QColor(Qt::red);
        QTest::newRow("black") << QColor(Qt::black);
        QTest::newRow("white") << QColor(Qt::white);
    }

    void discWithAlpha() {
        QFETCH(QColor, colour);
        QImage image = canvas(300, 300, Qt::transparent, QImage::Format_ARGB32);
        drawDisc(image, {150, 150}, 100, colour);
        const auto traced = traceImage(image);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QCOMPARE(traced->outlines.size(), size_t(1));
        QCOMPARE(checkTracedOutlines(*traced), QString());
        QVERIFY(std::abs(filledArea(*traced) - kPi * 100 * 100) < 0.01 * kPi * 100 * 100);
    }

    void faintShadowIsNotFigure() {
        QImage image = canvas(300, 300, Qt::transparent, QImage::Format_ARGB32);
        drawDisc(image, {160, 160}, 110, QColor(0, 0, 0, 60));  // a soft drop shadow
        drawDisc(image, {150, 150}, 100, Qt::blue);
        const auto traced = traceImage(image);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QCOMPARE(traced->outlines.size(), size_t(1));
        QVERIFY(std::abs(filledArea(*traced) - kPi * 100 * 100) < 0.01 * kPi * 100 * 100);
    }

    void jpegDisc() {
        QImage image = canvas(320, 320, Qt::white);
        drawDisc(image, {160, 160}, 120, QColor(20, 40, 160));
        QBuffer buffer;
        buffer.open(QIODevice::WriteOnly);
        QVERIFY(image.save(&buffer, "JPEG", 40));
        QImage jpeg;
        QVERIFY(jpeg.loadFromData(buffer.data(), "JPEG"));
        const auto traced = traceImage(jpeg);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QCOMPARE(countPieces(*traced), 1);
        QCOMPARE(countHoles(*traced), 0);
        QCOMPARE(checkTracedOutlines(*traced), QString());
        QVERIFY(std::abs(filledArea(*traced) - kPi * 120 * 120) < 0.02 * kPi * 120 * 120);
    }

    // Icons often paint a full background square first: the figure is what is drawn on it.
    void figureOnBackgroundSquare_data() {
        QTest::addColumn<QImage::Format>("format");
        QTest::newRow("RGB32") << QImage::Format_RGB32;
        QTest::newRow("ARGB32, all opaque") << QImage::Format_ARGB32;
        QTest::newRow("indexed") << QImage::Format_Indexed8;
    }

    void figureOnBackgroundSquare() {
        QFETCH(QImage::Format, format);
        QImage image = canvas(512, 512, Qt::black, QImage::Format_ARGB32);
        fillRect(image, QRect(100, 200, 300, 100), Qt::white);
        if (format == QImage::Format_Indexed8)
            image = image.convertToFormat(format, Qt::ThresholdDither);
        else
            image = image.convertToFormat(format);
        const auto traced = traceImage(image);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QCOMPARE(traced->outlines.size(), size_t(1));
        QVERIFY2(std::abs(filledArea(*traced) - 300 * 100) < 300,
                 qPrintable(QString::number(filledArea(*traced))));
    }

    // A backdrop with transparent rounded corners: the few transparent pixels do not make
    // the backdrop the figure.
    void roundedBackdrop() {
        QImage image = canvas(200, 200, Qt::transparent, QImage::Format_ARGB32);
        {
            QPainter painter(&image);
            painter.setRenderHint(QPainter::Antialiasing);
            painter.setPen(Qt::NoPen);
            painter.setBrush(QColor(30, 90, 200));
            painter.drawRoundedRect(QRectF(0, 0, 200, 200), 6, 6);
        }
        drawDisc(image, {100, 100}, 50, Qt::white);
        const auto traced = traceImage(image);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QCOMPARE(countPieces(*traced), 1);
        QVERIFY2(std::abs(filledArea(*traced) - kPi * 50 * 50) < 0.02 * kPi * 50 * 50,
                 qPrintable(QString::number(filledArea(*traced))));
    }

    void ringHasHole() {
        QImage image = canvas(300, 300, Qt::white);
        drawDisc(image, {150, 150}, 120, Qt::black);
        drawDisc(image, {150, 150}, 60, Qt::white);
        const auto traced = traceImage(image);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QCOMPARE(traced->outlines.size(), size_t(2));
        QVERIFY(!traced->outlines[0].hole);
        QVERIFY(traced->outlines[1].hole);
        QCOMPARE(checkTracedOutlines(*traced), QString());
        const double expected = kPi * (120 * 120 - 60 * 60);
        QVERIFY(std::abs(filledArea(*traced) - expected) < 0.01 * expected);
    }

    // Each hole follows the piece it is cut into, pieces largest first.
    void islandInsideHole() {
        QImage image = canvas(400, 300, Qt::white);
        drawDisc(image, {150, 150}, 140, Qt::black);
        drawDisc(image, {150, 150}, 90, Qt::white);
        drawDisc(image, {150, 150}, 40, Qt::black);
        fillRect(image, QRect(320, 20, 60, 60), Qt::black);
        const auto traced = traceImage(image);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QCOMPARE(traced->outlines.size(), size_t(4));
        QCOMPARE(countHoles(*traced), 1);
        QVERIFY(!traced->outlines[0].hole);
        QVERIFY(traced->outlines[1].hole);
        QVERIFY(std::abs(areaOf(traced->outlines[0]) - kPi * 140 * 140) < 0.01 * kPi * 140 * 140);
        QVERIFY(std::abs(areaOf(traced->outlines[2]) - kPi * 40 * 40) < 0.02 * kPi * 40 * 40);
        QVERIFY(std::abs(areaOf(traced->outlines[3]) - 3600) < 60);
        QCOMPARE(checkTracedOutlines(*traced), QString());
    }

    // A figure that fills the image up to its border is closed along the border.
    void figureTouchingBorder() {
        QImage image = canvas(300, 100, Qt::white);  // the border is mostly white
        fillRect(image, QRect(0, 0, 100, 100), Qt::black);
        const auto traced = traceImage(image);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QCOMPARE(traced->outlines.size(), size_t(1));
        QVERIFY2(std::abs(filledArea(*traced) - 100 * 100) < 100,
                 qPrintable(QString::number(filledArea(*traced))));
        for (const Vec2& p : traced->outlines[0].points) {
            QVERIFY2(p.x() >= -1e-9 && p.x() <= 100 + 1e-9, qPrintable(QString::number(p.x())));
            QVERIFY(p.y() >= -1e-9 && p.y() <= 100 + 1e-9);
        }
    }

    // Sketch units are pixels with y up: the top-left corner of the image is (0, height).
    void pixelsMapToSketchUnitsYUp() {
        QImage image = canvas(100, 80, Qt::white);
        fillRect(image, QRect(10, 5, 20, 10), Qt::black);  // columns 10..29, rows 5..14
        ReadOptions exact;
        exact.simplifyTolerance = 0.0;
        const auto traced = traceImage(image, exact);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        Eigen::AlignedBox2d box;
        for (const Vec2& p : traced->outlines[0].points)
            box.extend(p);
        // The boundary sits between pixel centres, slightly inside the pixel squares.
        QVERIFY(std::abs(box.min().x() - 10) < 0.5 && std::abs(box.max().x() - 30) < 0.5);
        QVERIFY(std::abs(box.min().y() - (80 - 15)) < 0.5 &&
                std::abs(box.max().y() - (80 - 5)) < 0.5);
    }

    // Figure pixels touching at a corner are one piece.
    void diagonalNeighboursJoin() {
        QImage image = canvas(60, 60, Qt::white);
        fillRect(image, QRect(10, 10, 20, 20), Qt::black);
        fillRect(image, QRect(30, 30, 20, 20), Qt::black);
        const auto traced = traceImage(image);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QCOMPARE(traced->outlines.size(), size_t(1));
        QCOMPARE(checkTracedOutlines(*traced), QString());
    }

    // Pieces one pixel apart stay apart after simplification.
    void narrowGapsSurviveSimplification() {
        QImage image = canvas(200, 200, Qt::white);
        {
            QPainter painter(&image);
            painter.setRenderHint(QPainter::Antialiasing);
            painter.setPen(Qt::NoPen);
            painter.setBrush(Qt::black);
            painter.drawEllipse(QPointF(70, 100), 60, 60);
            painter.drawEllipse(QPointF(131.2, 100), 0.6, 0.6);  // a dot in the gap
            painter.drawEllipse(QPointF(192.5, 100), 60, 60);
        }
        ReadOptions options;
        options.simplifyTolerance = 3.0;  // coarse on purpose
        options.minSpeckFraction = 0.0;
        const auto traced = traceImage(image, options);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QVERIFY(countPieces(*traced) >= 2);
        QCOMPARE(checkTracedOutlines(*traced), QString());
    }

    // Random pixels: saddles everywhere, pieces and holes one pixel apart. The outlines
    // must still be simple, disjoint, oriented and nested.
    void noiseStaysSimple_data() {
        QTest::addColumn<double>("tolerance");
        QTest::newRow("exact") << 0.0;
        QTest::newRow("default") << ReadOptions{}.simplifyTolerance;
        QTest::newRow("coarse") << 2.0;
    }

    void noiseStaysSimple() {
        QFETCH(double, tolerance);
        QImage image = canvas(120, 100, Qt::white);
        QRandomGenerator random(7);
        for (int y = 10; y < 90; ++y)
            for (int x = 10; x < 110; ++x)
                if (random.bounded(100) < 45)
                    image.setPixel(x, y, qRgb(0, 0, 0));
        ReadOptions options;
        options.simplifyTolerance = tolerance;
        options.minSpeckFraction = 0.0;
        const auto traced = traceImage(image, options);
        QVERIFY2(traced, qPrintable(messageOf(traced)));
        QVERIFY(countPieces(*traced) > 10);
        QVERIFY(countHoles(*traced) > 10);
        QCOMPARE(checkTracedOutlines(*traced), QString());
    }

    // A 500 px blob is a few hundred points, and the simplified outline stays within the
    // tolerance of the exact one.
    void simplificationBoundsError() {
        QImage image = canvas(600, 600, Qt::white);
        drawDisc(image, {300, 300}, 250, Qt::black);
        QPainter(&image).fillRect(QRect(280, 20, 40, 100), Qt::white);  // a notch
        ReadOptions exact;
        exact.simplifyTolerance = 0.0;
        const auto raw = traceImage(image, exact);
        const auto simplified = traceImage(image);
        QVERIFY(raw && simplified);
        QCOMPARE(simplified->outlines.size(), size_t(1));
        const int points = countPoints(*simplified);
        qInfo("500 px disc with a notch: %d points exact, %d simplified", countPoints(*raw),
              points);
        QVERIFY2(points >= 16 && points <= 400, qPrintable(QString::number(points)));
        double worst = 0;
        for (const Vec2& p : raw->outlines[0].points)
            worst = std::max(worst, distanceToPolygon(p, simplified->outlines[0].points));
        QVERIFY2(worst <= ReadOptions{}.simplifyTolerance + 1e-9,
                 qPrintable(QString::number(worst)));
    }
};

QTEST_APPLESS_MAIN(TestTraceImage)
#include "tst_trace_image.moc"
