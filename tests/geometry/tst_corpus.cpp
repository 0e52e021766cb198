#include <QtTest>

#include <algorithm>

#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>

#include "inkrig/geometry/build_model.h"
#include "inkrig/io/read_outlines.h"
#include "mesh_invariants.h"

using namespace inkrig;
using namespace inkrig::geometry;

Q_DECLARE_METATYPE(inkrig::geometry::InflationMode)

// Every bundled sample and every real silhouette in ../shared/data/shapes, in both modes: the
// surface invariants hold for each shape. Bundled samples also keep their golden counts.
class TestCorpus : public QObject {
    Q_OBJECT

    QJsonObject m_golden;
    QJsonObject m_measured;
    const QString m_goldenPath = QString(INKRIG_TEST_DATA_DIR) + "/sample_counts.json";

    static QString modeName(InflationMode mode) {
        return mode == InflationMode::Smooth ? "smooth" : "teddy";
    }

    void addRows(const QString& folder, const QStringList& patterns, const QString& kind) {
        const QFileInfoList files = QDir(folder).entryInfoList(patterns, QDir::Files, QDir::Name);
        if (files.isEmpty())
            QTest::qFail(qPrintable("no files in " + folder), __FILE__, __LINE__);
        for (const QFileInfo& file : files)
            for (InflationMode mode : {InflationMode::Smooth, InflationMode::Teddy})
                QTest::newRow(qPrintable(file.fileName() + " " + modeName(mode)))
                    << file.filePath() << mode << kind;
    }

private slots:
    void initTestCase() {
        QFile file(m_goldenPath);
        if (file.open(QIODevice::ReadOnly))
            m_golden = QJsonDocument::fromJson(file.readAll()).object();
    }

    void meshes_data() {
        QTest::addColumn<QString>("path");
        QTest::addColumn<InflationMode>("mode");
        QTest::addColumn<QString>("kind");
        addRows(QString(INKRIG_RESOURCES_DIR) + "/sketches", {"*.json"}, "sample");
        addRows(QString(INKRIG_SHARED_DATA_DIR) + "/shapes", {"*.gif", "*.svg", "*.png"}, "real");
    }
    void meshes() {
        QFETCH(QString, path);
        QFETCH(InflationMode, mode);
        QFETCH(QString, kind);
        auto file = io::readOutlines(path);
        QVERIFY2(file, file ? "" : file.error().message.c_str());
        InflationParams params;
        params.mode = mode;
        auto model = buildModel(file->outlines, params);
        QVERIFY2(model, model ? "" : model.error().message.c_str());
        QVERIFY(!model->shapes.empty());
        qint64 samples = 0, vertices = 0, triangles = 0, needles = 0;
        for (const ShapeModel& shape : model->shapes) {
            const test::InvariantReport report = test::checkShapeInvariants(shape);
            QVERIFY2(report.ok(), report.problem.c_str());
            samples += shape.triangulation.points.size();
            vertices += shape.surface.positions.size();
            triangles += shape.surface.triangles.size();
            for (const Tri& t : shape.surface.triangles) {
                const Vec3& a = shape.surface.positions[size_t(t[0])];
                const Vec3& b = shape.surface.positions[size_t(t[1])];
                const Vec3& c = shape.surface.positions[size_t(t[2])];
                const double longest =
                    std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
                if ((b - a).cross(c - a).norm() < 0.1 * longest)
                    ++needles;
            }
        }
        if (kind != "sample")
            return;
        // The smooth mesh of a figure has few needles (triangles under a tenth as high as
        // their longest side; 20-34% of them before the short edges between side-by-side
        // rays were merged). A round blob keeps its fan: every ray leaves one node.
        const QString name = QFileInfo(path).completeBaseName();
        if (mode == InflationMode::Smooth && name != "egg")
            QVERIFY2(needles <= triangles * 12 / 100,
                     qPrintable(QString("%1 needles of %2 triangles").arg(needles).arg(triangles)));
        const QString key = QFileInfo(path).completeBaseName() + " " + modeName(mode);
        const QJsonObject counts{{"shapes", qint64(model->shapes.size())},
                                 {"samples", samples},
                                 {"vertices", vertices},
                                 {"triangles", triangles}};
        m_measured[key] = counts;
        QVERIFY2(m_golden.contains(key),
                 qPrintable("no golden counts for " + key + " (written; check and commit them)"));
        QCOMPARE(m_golden[key].toObject(), counts);
    }

    void cleanupTestCase() {
        // A missing baseline is written for a person to check, and the test has failed.
        bool missing = false;
        for (auto it = m_measured.begin(); it != m_measured.end(); ++it)
            missing |= !m_golden.contains(it.key());
        if (!missing)
            return;
        for (auto it = m_golden.begin(); it != m_golden.end(); ++it)
            if (!m_measured.contains(it.key()))
                m_measured[it.key()] = it.value();
        QFile file(m_goldenPath);
        if (file.open(QIODevice::WriteOnly))
            file.write(QJsonDocument(m_measured).toJson());
    }
};

QTEST_GUILESS_MAIN(TestCorpus)
#include "tst_corpus.moc"
