#include <QtTest>

#include <QJsonDocument>
#include <QJsonObject>

#include "rig_fixtures.h"

using namespace inkrig;
using namespace inkrig::rig;
using namespace inkrig::test;

// The joints found on the real silhouettes against a table of the limbs a viewer expects
// (tests/rig/data/expected_limbs.json), for the paper's rule and for the default. Per shape
// the true positives are min(found, expected): the table has counts, not positions.
class TestQuality : public QObject {
    Q_OBJECT

    struct Score {
        double truePositives = 0, found = 0, expected = 0;
        double precision() const { return found > 0 ? truePositives / found : 1.0; }
        double recall() const { return expected > 0 ? truePositives / expected : 1.0; }
    };

    QJsonObject m_expected;

    Score score(const JointParams& joints, bool print) {
        Score total;
        for (auto it = m_expected.begin(); it != m_expected.end(); ++it) {
            RigParams params;
            params.joints = joints;
            const Rigged r = rigFile(shapePath(it.key()), params);
            int found = 0;
            for (const ShapeRig& rig : r.rigs)
                found += countOrigin(rig.skeleton, JointOrigin::Limb) +
                         countOrigin(rig.skeleton, JointOrigin::Connection);
            const int expected = it.value().toInt();
            total.truePositives += std::min(found, expected);
            total.found += found;
            total.expected += expected;
            if (print)
                qInfo("%-36s expected %2d found %2d", qPrintable(it.key()), expected, found);
        }
        return total;
    }

private slots:
    void initTestCase() {
        QFile file(QString(INKRIG_TEST_DATA_DIR) + "/expected_limbs.json");
        QVERIFY(file.open(QIODevice::ReadOnly));
        m_expected = QJsonDocument::fromJson(file.readAll()).object()["limbs"].toObject();
        QCOMPARE(m_expected.size(), 37);
    }

    void defaultBeatsThePaperRule() {
        const Score paper = score(paperJointRule(), false);
        const Score ours = score(JointParams{}, true);
        qInfo("paper rule: precision %.2f recall %.2f (%g found, %g expected)", paper.precision(),
              paper.recall(), paper.found, paper.expected);
        qInfo("default:    precision %.2f recall %.2f (%g found, %g expected)", ours.precision(),
              ours.recall(), ours.found, ours.expected);
        QVERIFY(ours.precision() > paper.precision());
        QVERIFY(ours.precision() >= 0.7);
        QVERIFY(ours.recall() >= 0.9);
    }
};

QTEST_GUILESS_MAIN(TestQuality)
#include "tst_quality.moc"
