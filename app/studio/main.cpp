// inkrig-studio: the desktop studio.
#include <cstdio>

#include <QApplication>
#include <QEventLoop>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QTimer>

#include "inkrig/base/tune_allocator.h"
#include "main_window.h"
#include "qt_environment.h"
#include "studio_benchmark.h"
#include "timeline_widget.h"

namespace {

// Without a display the platform would fail to start: fall back to offscreen (no 3D picture,
// every other feature works).
void chooseQtPlatform() {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY") &&
        qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    inkrig::ensureRuntimeDirectory();
}

}  // namespace

int main(int argc, char** argv) {
    QElapsedTimer sinceStart;
    sinceStart.start();
    inkrig::keepFreedMemoryForReuse();
    chooseQtPlatform();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Inkrig");
    QApplication::setApplicationName("Inkrig Studio");

    QCommandLineParser parser;
    parser.setApplicationDescription("Inkrig Studio: sketch a character, rig it, pose it.");
    parser.addHelpOption();
    parser.addPositionalArgument("file", "A project (.inkrig) or an outline file, SVG or image.");
    const QCommandLineOption screenshot(
        "screenshot", "Open <file>, write a picture of the view to <png> and exit.", "png");
    const QCommandLineOption size("size", "Window size for --screenshot (default 1280x800).", "WxH",
                                  "1280x800");
    const QCommandLineOption time("time", "With --screenshot: the timeline's time, seconds.",
                                  "seconds", "0");
    const QCommandLineOption wholeWindow("whole-window",
                                         "With --screenshot: the whole window, not just the view.");
    const QCommandLineOption benchmark("benchmark",
                                       "Measure start-up, stroke-to-view and posing speed, "
                                       "print them and exit.");
    parser.addOptions({screenshot, size, time, wholeWindow, benchmark});
    parser.process(app);
    const QStringList files = parser.positionalArguments();

    inkrig::studio::MainWindow window;
    if (parser.isSet(benchmark))
        return inkrig::studio::runStudioBenchmark(window, sinceStart);
    if (parser.isSet(screenshot)) {
        if (files.size() != 1) {
            std::fprintf(stderr, "inkrig-studio: --screenshot needs one file to show\n");
            return 2;
        }
        const QStringList wh = parser.value(size).split('x');
        window.resize(wh.value(0).toInt() > 0 ? wh.value(0).toInt() : 1280,
                      wh.value(1).toInt() > 0 ? wh.value(1).toInt() : 800);
        window.show();
        if (auto opened = window.openFile(files[0]); !opened) {
            std::fprintf(stderr, "inkrig-studio: %s\n", opened.error().message.c_str());
            return 2;
        }
        // An animated project shows its first frame as scrubbing does (half resolution); the
        // full picture follows once the time has stayed put.
        window.timeline().keys().setCurrentTime(parser.value(time).toDouble());
        QEventLoop settle;
        QTimer::singleShot(300, &settle, &QEventLoop::quit);
        settle.exec();
        window.viewport().frameAll();
        window.viewport().renderNow();
        const QPixmap picture =
            parser.isSet(wholeWindow) ? window.grab() : window.viewport().grab();
        if (!picture.save(parser.value(screenshot))) {
            std::fprintf(stderr, "inkrig-studio: cannot write %s\n",
                         qPrintable(parser.value(screenshot)));
            return 1;
        }
        std::printf("wrote %s (%dx%d%s)\n", qPrintable(parser.value(screenshot)), picture.width(),
                    picture.height(),
                    window.viewport().has3D() ? "" : ", no display: no 3D picture");
        return 0;
    }
    window.show();
    if (!files.isEmpty()) {
        if (auto opened = window.openFile(files[0]); !opened)
            std::fprintf(stderr, "inkrig-studio: %s\n", opened.error().message.c_str());
    } else {
        window.viewport().frameAll();
    }
    QTimer::singleShot(0, &window, &inkrig::studio::MainWindow::offerRecovery);
    return app.exec();
}
