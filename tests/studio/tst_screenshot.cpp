#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

// The studio's picture under an X display (Xvfb in CI): `inkrig-studio --screenshot` of a
// bundled sample, compared with a baseline image within a tolerance (Mesa's llvmpipe renders
// the same picture on every run, but a driver update may shift edges by a pixel).
class ScreenshotTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

private slots:
    void dollFrontViewMatchesTheBaseline() {
        if (qEnvironmentVariableIsEmpty("DISPLAY"))
            QSKIP("no X display: run under xvfb-run for the rendering test");
        const QString out = m_dir.filePath("doll.png");
        QProcess studio;
        QStringList environment = QProcess::systemEnvironment();
        environment.removeIf([](const QString& v) { return v.startsWith("QT_QPA_PLATFORM="); });
        environment << "XDG_CONFIG_HOME=" + m_dir.filePath("config")
                    << "INKRIG_RECOVERY_DIR=" + m_dir.filePath("recovery");
        studio.setEnvironment(environment);
        studio.start(INKRIG_STUDIO_PATH, {"--screenshot", out, "--size", "1000x700",
                                          QString(INKRIG_RESOURCES_DIR) + "/sketches/doll.json"});
        QVERIFY(studio.waitForFinished(60000));
        QVERIFY2(studio.exitCode() == 0, studio.readAllStandardError().constData());
        QVERIFY2(!studio.readAllStandardOutput().contains("no 3D picture"),
                 "the studio found no OpenGL on this display");
        const QImage picture = QImage(out).convertToFormat(QImage::Format_RGB32);
        QVERIFY(!picture.isNull());
        const QString baselinePath = QString(INKRIG_TEST_DATA_DIR) + "/doll-front.png";
        if (qEnvironmentVariableIsSet("INKRIG_REGENERATE_FIXTURES"))
            QVERIFY(picture.save(baselinePath));
        const QImage baseline = QImage(baselinePath).convertToFormat(QImage::Format_RGB32);
        QVERIFY2(!baseline.isNull(), qPrintable(baselinePath));
        QCOMPARE(picture.size(), baseline.size());

        // The mesh is there: the chest (above the root joint) is clay-coloured, not background
        // (beside the spine's line, which the skeleton overlay draws white).
        const QColor middle =
            picture.pixelColor(picture.width() / 2 + 14, picture.height() * 42 / 100);
        QVERIFY2(middle.red() > middle.blue() + 20, qPrintable(middle.name()));

        qint64 total = 0;
        int different = 0;
        for (int y = 0; y < picture.height(); ++y) {
            const auto* a = reinterpret_cast<const QRgb*>(picture.constScanLine(y));
            const auto* b = reinterpret_cast<const QRgb*>(baseline.constScanLine(y));
            for (int x = 0; x < picture.width(); ++x) {
                const int d = std::max({std::abs(qRed(a[x]) - qRed(b[x])),
                                        std::abs(qGreen(a[x]) - qGreen(b[x])),
                                        std::abs(qBlue(a[x]) - qBlue(b[x]))});
                total += d;
                different += d > 32;
            }
        }
        const double pixels = double(picture.width()) * picture.height();
        const double mean = total / pixels, fraction = different / pixels;
        qInfo("mean difference %.3f, %.3f%% of pixels differ by more than 32", mean,
              100 * fraction);
        QVERIFY2(mean < 2.0 && fraction < 0.005, "the picture differs from the baseline");
    }
};

QTEST_GUILESS_MAIN(ScreenshotTest)
#include "tst_screenshot.moc"
