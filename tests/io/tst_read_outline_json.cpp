#include <limits>
#include <vector>

#include <QtTest>

#include "inkrig/io/read_outline_json.h"
#include "inkrig/io/write_outline_json.h"

using inkrig::ErrorCode;
using inkrig::geometry::Outline;
using inkrig::geometry::Vec2;
using Outlines = std::vector<Outline>;

Q_DECLARE_METATYPE(Outlines)

namespace {

QString messageOf(const inkrig::Result<inkrig::io::OutlineFile>& result) {
    return result ? QString("(no error)") : QString::fromStdString(result.error().message);
}

// Reads `json` and checks that it fails with `code` and a message containing `place`.
void expectFailure(const QByteArray& json, ErrorCode code, const QString& place) {
    const auto result = inkrig::io::readOutlineJson(json);
    QVERIFY2(!result, "the outline file was accepted");
    QCOMPARE(result.error().code, code);
    QVERIFY2(messageOf(result).contains(place), qPrintable(messageOf(result)));
}

bool sameOutlines(const Outlines& a, const Outlines& b) {
    if (a.size() != b.size())
        return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (a[i].points != b[i].points || a[i].pressure != b[i].pressure || a[i].hole != b[i].hole)
            return false;
    return true;
}

}  // namespace

class TestReadOutlineJson : public QObject {
    Q_OBJECT

private slots:
    void roundTrip_data() {
        QTest::addColumn<Outlines>("outlines");
        const Outline square{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {}, false};
        QTest::newRow("one square") << Outlines{square};
        QTest::newRow("piece and hole")
            << Outlines{square, Outline{{{2, 2}, {2, 8}, {8, 8}, {8, 2}}, {}, true}};
        QTest::newRow("pressure") << Outlines{
            Outline{{{0, 0}, {4, 0}, {2, 3}}, {0.0, 0.5, 1.0}, false}};
        QTest::newRow("hole with pressure")
            << Outlines{Outline{{{0, 0}, {4, 0}, {2, 3}}, {0.25, 0.125, 0.75}, true}};
        QTest::newRow("awkward doubles")
            << Outlines{Outline{{{0.1, -0.0},
                                 {1e-300, 1.7976931348623157e308},
                                 {-123456.789012345678, 3.0000000000000004},
                                 {std::numeric_limits<double>::denorm_min(), 2.0 / 3.0}},
                                {},
                                false}};
        QTest::newRow("degenerate outlines pass through")
            << Outlines{Outline{{{1, 1}, {2, 2}}, {}, false}, Outline{{}, {}, false}};
    }

    void roundTrip() {
        QFETCH(Outlines, outlines);
        const QByteArray json = inkrig::io::writeOutlineJson(outlines);
        const auto read = inkrig::io::readOutlineJson(json);
        QVERIFY2(read, qPrintable(messageOf(read)));
        QVERIFY2(sameOutlines(read->outlines, outlines), json.constData());
        QVERIFY(read->warnings.empty());
        // Written files carry the version, so a later reader can tell them apart.
        QVERIFY(json.contains("\"version\": 1"));
    }

    void readsEveryOutlineForm() {
        const QByteArray json = R"({
            "version": 1,
            "comment": "unknown keys are ignored",
            "outlines": [
                [[0, 0], [3, 0], [0, 3]],
                [[0, 0, 0.5], [3, 0, 1], [0, 3, 0]],
                {"points": [[5, 5], [6, 5], [5, 6]], "hole": true},
                {"points": [[1, 1], [2, 1], [1, 2]], "pressure": [0.1, 0.2, 0.3]},
                {"points": [[7, 7], [8, 7], [7, 8]], "hole": false}
            ]
        })";
        const auto read = inkrig::io::readOutlineJson(json);
        QVERIFY2(read, qPrintable(messageOf(read)));
        QCOMPARE(read->outlines.size(), size_t(5));
        QCOMPARE(read->outlines[0].points[1], Vec2(3, 0));
        QVERIFY(read->outlines[0].pressure.empty());
        QCOMPARE(read->outlines[1].pressure, (std::vector<double>{0.5, 1.0, 0.0}));
        QVERIFY(read->outlines[2].hole);
        QCOMPARE(read->outlines[3].pressure, (std::vector<double>{0.1, 0.2, 0.3}));
        QVERIFY(!read->outlines[4].hole);
    }

    void versionIsOptional() {
        const auto read =
            inkrig::io::readOutlineJson(R"({"outlines": [[[0, 0], [1, 0], [0, 1]]]})");
        QVERIFY2(read, qPrintable(messageOf(read)));
        QCOMPARE(read->outlines.size(), size_t(1));
    }

    void emptyData() {
        expectFailure("", ErrorCode::EmptyInput, "empty");
        expectFailure("  \n\t ", ErrorCode::EmptyInput, "empty");
    }

    void unterminatedString() {
        expectFailure("{\n  \"outlines\": [\n    [[0, 0], \"abc\n    [1, 2]]\n  ]\n}\n",
                      ErrorCode::ParseError, "line 3, column 14: unterminated string");
    }

    void trailingComma() {
        expectFailure("{\n  \"outlines\": [\n    [[0, 0], [1, 0],]\n  ]\n}\n",
                      ErrorCode::ParseError, "line 3, column 21");
    }

    void missingComma() {
        expectFailure("{\"outlines\": [[[0, 0] [1, 0]]]}", ErrorCode::ParseError,
                      "line 1, column 23: missing value separator");
    }

    void garbageAfterDocument() {
        expectFailure("{\"outlines\": [[[0, 0]]]}\n}", ErrorCode::ParseError,
                      "line 2, column 1: garbage at the end");
    }

    void nonFiniteNumber() {
        // JSON has no NaN or Infinity, and Qt refuses literals that overflow a double.
        expectFailure("{\n\"outlines\": [[[0, 0], [1e999, 0]]]\n}", ErrorCode::ParseError,
                      "line 2, column 24: illegal number");
        expectFailure("{\"outlines\": [[[0, 0], [NaN, 0]]]}", ErrorCode::ParseError,
                      "line 1, column");
    }

    void topLevelNotObject() {
        expectFailure("[[[0, 0], [1, 0], [0, 1]]]", ErrorCode::ParseError,
                      "expected an object {\"outlines\": [...]} at the top level, found an array");
    }

    void missingOutlines() {
        expectFailure(R"({"outline": []})", ErrorCode::ParseError, "no \"outlines\"");
    }

    void outlinesNotArray() {
        expectFailure(R"({"outlines": {"a": 1}})", ErrorCode::ParseError,
                      "outlines: expected an array of outlines, found an object");
    }

    void emptyOutlines() {
        expectFailure(R"({"outlines": []})", ErrorCode::EmptyInput,
                      "outlines: the file has no outlines");
    }

    void outlineWrongType() {
        expectFailure(R"({"outlines": [[[0, 0], [1, 0], [0, 1]], 7]})", ErrorCode::ParseError,
                      "outlines[1]: expected an outline");
    }

    void pointIsString() {
        expectFailure(R"({"outlines": [
            [[0, 0], [1, 0], [0, 1]],
            [[0, 0], [1, 0], [0, 1]],
            [[0, 0], [1, 0], [1, 1], [0, 1], [0, 2], "5,6"]]})",
                      ErrorCode::ParseError, "outlines[2][5]: expected [x, y], found a string");
    }

    void pointWrongSize() {
        expectFailure(
            R"({"outlines": [[[0, 0], [1], [0, 1]]]})", ErrorCode::ParseError,
            "outlines[0][1]: expected [x, y] or [x, y, pressure], found an array of 1 value");
        expectFailure(R"({"outlines": [[[0, 0], [1, 2, 0.5, 4], [0, 1]]]})", ErrorCode::ParseError,
                      "outlines[0][1]: expected [x, y] or [x, y, pressure], found an array of 4");
    }

    void coordinateNotNumber() {
        expectFailure(R"({"outlines": [[[0, 0], [1, null], [0, 1]]]})", ErrorCode::ParseError,
                      "outlines[0][1][1]: expected a number, found null");
        expectFailure(R"({"outlines": [[[0, 0], ["1", 0], [0, 1]]]})", ErrorCode::ParseError,
                      "outlines[0][1][0]: expected a number, found a string");
    }

    void pressureOnSomePointsOnly() {
        expectFailure(R"({"outlines": [[[0, 0, 0.5], [1, 0], [0, 1, 0.5]]]})",
                      ErrorCode::ParseError, "outlines[0]: 2 of 3 points have a pressure");
    }

    void pressureArrayCountMismatch() {
        expectFailure(R"({"outlines": [{"points": [[0, 0], [1, 0], [0, 1]], "pressure": [1, 1]}]})",
                      ErrorCode::ParseError,
                      "outlines[0].pressure: expected 3 pressures (one per point), found 2");
    }

    void pressureGivenTwice() {
        expectFailure(
            R"({"outlines": [{"points": [[0, 0, 1], [1, 0, 1], [0, 1, 1]], "pressure": [1, 1, 1]}]})",
            ErrorCode::ParseError, "outlines[0].pressure: pressure is given both");
    }

    void pressureOutOfRange() {
        expectFailure(R"({"outlines": [[[0, 0, 0.5], [1, 0, 1.5], [0, 1, 0.5]]]})",
                      ErrorCode::ParseError, "outlines[0][1][2]: pressure must be between 0 and 1");
        expectFailure(
            R"({"outlines": [{"points": [[0, 0], [1, 0], [0, 1]], "pressure": [1, -1, 1]}]})",
            ErrorCode::ParseError, "outlines[0].pressure[1]: pressure must be between 0 and 1");
    }

    void outlineObjectWithoutPoints() {
        expectFailure(R"({"outlines": [{"hole": true}]})", ErrorCode::ParseError,
                      "outlines[0]: the outline object has no \"points\"");
    }

    void holeNotBool() {
        expectFailure(R"({"outlines": [{"points": [[0, 0], [1, 0], [0, 1]], "hole": 1}]})",
                      ErrorCode::ParseError,
                      "outlines[0].hole: expected true or false, found a number");
    }

    void versionTooNew() {
        expectFailure(R"({"version": 2, "outlines": [[[0, 0], [1, 0], [0, 1]]]})",
                      ErrorCode::UnsupportedFormat, "version 2 outline file");
    }

    void versionInvalid() {
        expectFailure(R"({"version": "1", "outlines": [[[0, 0], [1, 0], [0, 1]]]})",
                      ErrorCode::ParseError, "version: expected a whole number");
        expectFailure(R"({"version": 1.5, "outlines": [[[0, 0], [1, 0], [0, 1]]]})",
                      ErrorCode::ParseError, "version: expected a whole number");
        expectFailure(R"({"version": 0, "outlines": [[[0, 0], [1, 0], [0, 1]]]})",
                      ErrorCode::ParseError, "version: expected a whole number");
    }
};

QTEST_APPLESS_MAIN(TestReadOutlineJson)
#include "tst_read_outline_json.moc"
