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

    // Runs the studio on the X display (not offscreen, which has no OpenGL) with its settings
    // and recovery files in the test's folder.
    void runStudio(const QStringList& arguments) {
        QProcess studio;
        QStringList environment = QProcess::systemEnvironment();
        environment.removeIf([](const QString& v) { return v.startsWith("QT_QPA_PLATFORM="); });
        environment << "XDG_CONFIG_HOME=" + m_dir.filePath("config")
                    << "INKRIG_RECOVERY_DIR=" + m_dir.filePath("recovery");
        studio.setEnvironment(environment);
        studio.start(INKRIG_STUDIO_PATH, arguments);
        QVERIFY(studio.waitForFinished(120000));
        QVERIFY2(studio.exitCode() == 0, studio.readAllStandardError().constData());
        QVERIFY2(!studio.readAllStandardOutput().contains("no 3D picture"),
                 "the studio found no OpenGL on this display");
    }

    // Share of a region's pixels that are the clay colour of the mesh (red well above blue),
    // not the blue-grey background, the white stick figure or the grid.
    static double clayShare(const QImage& picture, const QRect& region) {
        int clay = 0;
        for (int y = region.top(); y <= region.bottom(); ++y)
            for (int x = region.left(); x <= region.right(); ++x) {
                const QColor c = picture.pixelColor(x, y);
                clay += c.red() > c.blue() + 15 && c.red() > 80;
            }
        return double(clay) / double(region.width() * region.height());
    }

private slots:
    void dollFrontViewMatchesTheBaseline() {
        if (qEnvironmentVariableIsEmpty("DISPLAY"))
            QSKIP("no X display: run under xvfb-run for the rendering test");
        const QString out = m_dir.filePath("doll.png");
        runStudio({"--screenshot", out, "--size", "1000x700",
                   QString(INKRIG_RESOURCES_DIR) + "/sketches/doll.json"});
        if (QTest::currentTestFailed())
            return;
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

    // The doll walking the bundled walk, as a filmstrip: one tile per frame (and a line of
    // time under them), the character in every tile though the walk travels (the filmstrip
    // follows it), and its pose changing from tile to tile.
    void filmstripShowsTheWalkFrameByFrame() {
        if (qEnvironmentVariableIsEmpty("DISPLAY"))
            QSKIP("no X display: run under xvfb-run for the rendering test");
        const QString project = m_dir.filePath("walk.inkrig");
        QProcess cli;
        cli.start(INKRIG_CLI_PATH,
                  {"retarget", QString(INKRIG_RESOURCES_DIR) + "/sketches/doll.json",
                   QString(INKRIG_RESOURCES_DIR) + "/motions/walk.bvh", "-o", project});
        QVERIFY(cli.waitForFinished(60000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());

        const QString out = m_dir.filePath("walk.png");
        const int frames = 4, width = 240, height = 320;
        runStudio({"--filmstrip", out, "--frames", QString::number(frames), "--tile",
                   QString("%1x%2").arg(width).arg(height), project});
        if (QTest::currentTestFailed())
            return;
        const QImage strip = QImage(out).convertToFormat(QImage::Format_RGB32);
        QVERIFY(!strip.isNull());
        QCOMPARE(strip.width(), frames * width);
        QVERIFY(strip.height() > height && strip.height() < height + 60);  // the times below

        QList<QImage> tiles;
        for (int k = 0; k < frames; ++k) {
            const QRect tile(k * width, 0, width, height);
            const double share = clayShare(strip, tile.adjusted(1, 0, 0, 0));
            qInfo("tile %d: %.1f%% clay", k, 100.0 * share);
            QVERIFY2(share > 0.03, qPrintable(QString("tile %1 has no character").arg(k)));
            tiles << strip.copy(tile.adjusted(1, 0, 0, 0));
        }
        for (int k = 1; k < frames; ++k) {
            int changed = 0;
            for (int y = 0; y < tiles[k].height(); ++y)
                for (int x = 0; x < tiles[k].width(); ++x) {
                    const QColor a = tiles[k].pixelColor(x, y), b = tiles[k - 1].pixelColor(x, y);
                    changed += std::abs(a.red() - b.red()) + std::abs(a.blue() - b.blue()) > 60;
                }
            const double share = double(changed) / double(tiles[k].width() * tiles[k].height());
            qInfo("tile %d against %d: %.1f%% of pixels changed", k, k - 1, 100.0 * share);
            QVERIFY2(share > 0.005, "the pose does not change from tile to tile");
        }
    }

    // View ▸ Show Weights, from the command line: the skin coloured by one joint's weights,
    // the weighted part warm, the rest deep blue where the clay was; a joint the drawing lacks
    // is refused, naming the ones it has, and nothing is written.
    void weightsOfAJointColourTheSkin() {
        if (qEnvironmentVariableIsEmpty("DISPLAY"))
            QSKIP("no X display: run under xvfb-run for the rendering test");
        const QString doll = QString(INKRIG_RESOURCES_DIR) + "/sketches/doll.json";
        const QString clay = m_dir.filePath("clay.png"), weights = m_dir.filePath("weights.png");
        runStudio({"--screenshot", clay, "--size", "800x700", doll});
        runStudio(
            {"--screenshot", weights, "--size", "800x700", "--weights", "limb_2_joint_1", doll});
        if (QTest::currentTestFailed())
            return;
        const auto count = [](const QImage& picture, auto&& is) {
            int n = 0;
            for (int y = 0; y < picture.height(); ++y)
                for (int x = 0; x < picture.width(); ++x)
                    n += is(picture.pixelColor(x, y));
            return double(n) / double(picture.width() * picture.height());
        };
        const auto deepBlue = [](const QColor& c) {
            return c.blue() > c.red() + 60 && c.blue() > c.green() + 40;
        };
        const auto warm = [](const QColor& c) {
            return c.red() > c.blue() + 80 && c.green() > c.blue();
        };
        const QImage before(clay), after(weights);
        QVERIFY(!before.isNull() && !after.isNull());
        const QRect all = before.rect();
        const double clayBefore = clayShare(before, all), clayAfter = clayShare(after, all);
        const double blue = count(after, deepBlue), hot = count(after, warm);
        qInfo("clay %.1f%% → %.1f%%; deep blue %.1f%%, warm %.2f%%", 100.0 * clayBefore,
              100.0 * clayAfter, 100.0 * blue, 100.0 * hot);
        QVERIFY(clayBefore > 0.08);
        QVERIFY(blue > 0.5 * clayBefore);  // most of the body is not the shoulder's
        QVERIFY(hot > 0.002);              // the upper arm is
        QVERIFY(count(before, deepBlue) < 0.01);

        QProcess studio;
        const QString refused = m_dir.filePath("refused-weights.png");
        studio.start(INKRIG_STUDIO_PATH,
                     {"--screenshot", refused, "--weights", "no_such_joint", doll});
        QVERIFY(studio.waitForFinished(60000));
        QCOMPARE(studio.exitCode(), 2);
        const QByteArray error = studio.readAllStandardError();
        QVERIFY2(
            error.contains("no joint named \"no_such_joint\"") && error.contains("limb_2_joint_1"),
            error.constData());
        QVERIFY(!QFile::exists(refused));
    }

    // Bad arguments are refused with the reason, and no file is written.
    void filmstripRefusesBadArguments() {
        const QString out = m_dir.filePath("refused.png");
        for (const QStringList& bad :
             {QStringList{"--frames", "0"}, QStringList{"--frames", "65"},
              QStringList{"--tile", "10x10"}, QStringList{"--tile", "wide"}}) {
            QProcess studio;
            studio.start(INKRIG_STUDIO_PATH,
                         QStringList{"--filmstrip", out} + bad +
                             QStringList{QString(INKRIG_RESOURCES_DIR) + "/sketches/doll.json"});
            QVERIFY(studio.waitForFinished(60000));
            QVERIFY2(studio.exitCode() != 0, qPrintable(bad.join(' ')));
            QVERIFY2(!studio.readAllStandardError().isEmpty(), qPrintable(bad.join(' ')));
            QVERIFY(!QFile::exists(out));
        }
    }
};

QTEST_GUILESS_MAIN(ScreenshotTest)
#include "tst_screenshot.moc"
