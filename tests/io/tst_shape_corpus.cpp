#include <algorithm>
#include <cmath>

#include <QDir>
#include <QImageReader>
#include <QtTest>

#include "inkrig/io/read_outlines.h"
#include "io_test_support.h"

using inkrig::geometry::Vec2;
using inkrig::io::OutlineFile;
using inkrig::io::readOutlines;
using namespace inkrig::io::test;

namespace {

QString shapesDir() {
    return QString(INKRIG_SHARED_DATA_DIR) + "/shapes";
}

struct Expected {
    const char* file;
    int pieces;
    int holes;
};

// From shared/data/SOURCES.md: pieces and holes counted on the rasterised shape.
constexpr Expected kCorpus[] = {
    {"mpeg7_horse-1.gif", 1, 0},
    {"mpeg7_cattle-1.gif", 1, 0},
    {"mpeg7_camel-1.gif", 1, 0},
    {"mpeg7_dog-1.gif", 1, 0},
    {"mpeg7_elephant-1.gif", 1, 0},
    {"mpeg7_lizzard-1.gif", 1, 0},
    {"mpeg7_frog-1.gif", 1, 0},
    {"mpeg7_butterfly-1.gif", 1, 0},
    {"mpeg7_octopus-1.gif", 1, 0},
    {"mpeg7_children-1.gif", 1, 0},
    {"mpeg7_device0-1.gif", 1, 0},
    {"mpeg7_device1-1.gif", 1, 0},
    {"mpeg7_Heart-1.gif", 1, 0},
    {"mpeg7_apple-1.gif", 1, 0},
    {"mpeg7_bell-1.gif", 1, 0},
    {"mpeg7_Glas-1.gif", 1, 0},
    {"mpeg7_cup-1.gif", 1, 0},
    {"mpeg7_hammer-1.gif", 1, 0},
    {"mpeg7_pencil-1.gif", 1, 0},
    {"mpeg7_teddy-01.gif", 1, 0},
    {"mpeg7_Bone-1.gif", 1, 0},
    {"gameicons_lorc_gecko.svg", 1, 0},
    {"gameicons_delapouite_kangaroo.svg", 1, 1},
    {"gameicons_lorc_scorpion.svg", 1, 0},
    {"gameicons_delapouite_person.svg", 1, 0},
    {"gameicons_lorc_sprint.svg", 1, 0},
    {"gameicons_lorc_hand.svg", 1, 0},
    {"gameicons_delapouite_palm-tree.svg", 1, 0},
    {"gameicons_lorc_anchor.svg", 1, 1},
    {"gameicons_delapouite_bed-lamp.svg", 3, 0},
    {"fontawesome_hand.svg", 1, 0},
    {"fontawesome_spider.svg", 1, 0},
    {"fontawesome_star.svg", 1, 0},
    {"fontawesome_person.svg", 2, 0},
    {"fontawesome_ring.svg", 1, 2},
    {"fontawesome_horse.svg", 1, 1},
    {"fontawesome_kiwi-bird.svg", 1, 1},
};

// The extent of the file's canvas in sketch units: the image in pixels, or the viewBox.
QSizeF canvasSize(const QString& path) {
    if (path.endsWith(".svg")) {
        QFile file(path);
        file.open(QIODevice::ReadOnly);
        const QByteArray text = file.readAll();
        const int at = text.indexOf("viewBox=\"");
        const auto numbers = text.mid(at + 9, text.indexOf('"', at + 9) - at - 9).split(' ');
        return {numbers[2].toDouble(), numbers[3].toDouble()};
    }
    return QImageReader(path).size();
}

}  // namespace

class TestShapeCorpus : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        if (!QDir(shapesDir()).exists())
            QSKIP("the shared shapes folder is not beside the checkout");
    }

    // A file added to the folder without an expectation here would go untested.
    void everyFileIsListed() {
        const QStringList files =
            QDir(shapesDir()).entryList({"*.gif", "*.svg", "*.png", "*.jpg"}, QDir::Files);
        QStringList listed;
        for (const Expected& e : kCorpus)
            listed << e.file;
        for (const QString& file : files)
            QVERIFY2(listed.contains(file), qPrintable(file + " is not listed"));
        QCOMPARE(files.size(), qsizetype(std::size(kCorpus)));
    }

    void loads_data() {
        QTest::addColumn<QString>("path");
        QTest::addColumn<int>("pieces");
        QTest::addColumn<int>("holes");
        for (const Expected& e : kCorpus)
            QTest::newRow(e.file) << shapesDir() + "/" + e.file << e.pieces << e.holes;
    }

    // Every shape has the documented pieces and holes; the outlines are simple, disjoint,
    // correctly oriented and nested, inside the canvas, with a sane number of points.
    void loads() {
        QFETCH(QString, path);
        QFETCH(int, pieces);
        QFETCH(int, holes);
        const auto read = readOutlines(path);
        QVERIFY2(read, read ? "" : read.error().message.c_str());
        const int points = countPoints(*read);
        QString speckNote;
        for (const auto& warning : read->warnings)
            speckNote += " [" + QString::fromStdString(warning.message) + "]";
        double largest = 0.0;
        double smallest = INFINITY;
        for (const auto& outline : read->outlines) {
            largest = std::max(largest, areaOf(outline));
            smallest = std::min(smallest, areaOf(outline));
        }
        qInfo("%s: %d pieces, %d holes, %d points, smallest outline %.2g of the largest%s",
              qPrintable(QFileInfo(path).fileName()), countPieces(*read), countHoles(*read), points,
              smallest / largest, qPrintable(speckNote));
        QCOMPARE(countPieces(*read), pieces);
        QCOMPARE(countHoles(*read), holes);
        QCOMPARE(checkTracedOutlines(*read), QString());

        const QSizeF canvas = canvasSize(path);
        QVERIFY(!canvas.isEmpty());
        for (const auto& outline : read->outlines)
            for (const Vec2& p : outline.points)
                QVERIFY2(
                    p.x() >= -1e-6 && p.y() >= -1e-6 && p.x() <= canvas.width() + 1e-6 &&
                        p.y() <= canvas.height() + 1e-6,
                    qPrintable(QString("(%1, %2) lies outside the canvas").arg(p.x()).arg(p.y())));
        // The figure is not the canvas (the game-icons background square is not a figure).
        const double canvasArea = canvas.width() * canvas.height();
        const double maxShare = QFileInfo(path).fileName().startsWith("gameicons") ? 0.6 : 0.75;
        QVERIFY2(filledArea(*read) < maxShare * canvasArea,
                 qPrintable(QString("area %1 of %2").arg(filledArea(*read)).arg(canvasArea)));
        QVERIFY(filledArea(*read) > 0.02 * canvasArea);
        // A few hundred points for a figure a few hundred pixels across, never thousands.
        for (const auto& outline : read->outlines)
            QVERIFY2(outline.points.size() >= 4 && outline.points.size() <= 1500,
                     qPrintable(QString::number(outline.points.size())));
    }
};

QTEST_APPLESS_MAIN(TestShapeCorpus)
#include "tst_shape_corpus.moc"
