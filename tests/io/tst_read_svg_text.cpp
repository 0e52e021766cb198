#include <QGuiApplication>
#include <QtTest>

#include "inkrig/io/read_svg.h"
#include "io_test_support.h"

using namespace inkrig::io::test;

// With a QGuiApplication (the offscreen platform is enough) SVG text has fonts and is traced.
class TestReadSvgText : public QObject {
    Q_OBJECT

private slots:
    void textIsTraced() {
        QVERIFY(qobject_cast<QGuiApplication*>(QCoreApplication::instance()));
        const QByteArray data =
            "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 200 100\">"
            "<text x=\"10\" y=\"80\" font-size=\"80\">HI</text></svg>";
        const auto read = inkrig::io::readSvg(data);
        QVERIFY2(read, read ? "" : read.error().message.c_str());
        QVERIFY(countPieces(*read) >= 2);  // H and I
        QCOMPARE(checkTracedOutlines(*read), QString());
    }
};

QTEST_MAIN(TestReadSvgText)
#include "tst_read_svg_text.moc"
