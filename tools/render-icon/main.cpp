// inkrig-render-icon <icon.svg> <out.png> <size>: renders the project's SVG icon as a square PNG
// of <size> pixels (the PNG sizes of the desktop icon are made from the SVG at build time).
#include <cstdio>

#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    const QStringList arguments = app.arguments();
    bool ok = false;
    const int size = arguments.value(3).toInt(&ok);
    if (arguments.size() != 4 || !ok || size < 1 || size > 4096) {
        std::fprintf(stderr, "usage: inkrig-render-icon <icon.svg> <out.png> <size>\n");
        return 2;
    }
    QSvgRenderer renderer(arguments[1]);
    if (!renderer.isValid()) {
        std::fprintf(stderr, "inkrig-render-icon: cannot read %s\n", qPrintable(arguments[1]));
        return 2;
    }
    QImage image(size, size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    renderer.render(&painter);
    painter.end();
    if (!image.save(arguments[2])) {
        std::fprintf(stderr, "inkrig-render-icon: cannot write %s\n", qPrintable(arguments[2]));
        return 1;
    }
    return 0;
}
