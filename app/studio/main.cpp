// inkrig-studio: the desktop studio.
#include <cstdio>
#include <exception>
#include <new>

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QIcon>
#include <QMessageBox>
#include <QTimer>

#include "filmstrip.h"
#include "inkrig/base/tune_allocator.h"
#include "inkrig/base/version.h"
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

// The one last-resort handler: an exception that reached the event loop (no slot caught it)
// would otherwise be undefined behaviour inside Qt. It keeps the unsaved work in the recovery
// file, says so, and ends the session with exit code 3.
class StudioApplication : public QApplication {
public:
    using QApplication::QApplication;

    void setWindow(inkrig::studio::MainWindow* window) { m_window = window; }

    bool notify(QObject* receiver, QEvent* event) override {
        try {
            return QApplication::notify(receiver, event);
        } catch (const std::bad_alloc&) {
            rescue("out of memory");
        } catch (const std::exception& error) {
            rescue(QStringLiteral("internal error: %1").arg(QString::fromUtf8(error.what())));
        } catch (...) {
            rescue("internal error of an unknown kind");
        }
        return false;
    }

private:
    void rescue(const QString& why) {
        if (m_rescuing)
            return;
        m_rescuing = true;
        const QString kept = m_window ? m_window->rescue(why) : QString();
        if (m_window && platformName() != "offscreen")
            QMessageBox::critical(m_window, QStringLiteral("Inkrig Studio"),
                                  kept.isEmpty()
                                      ? QStringLiteral("Inkrig Studio has to close: %1.").arg(why)
                                      : QStringLiteral("Inkrig Studio has to close: %1. Your "
                                                       "unsaved work is kept and offered at the "
                                                       "next start.")
                                            .arg(why));
        exit(3);
    }

    inkrig::studio::MainWindow* m_window = nullptr;
    bool m_rescuing = false;
};

}  // namespace

int main(int argc, char** argv) {
    QElapsedTimer sinceStart;
    sinceStart.start();
    inkrig::keepFreedMemoryForReuse();
    chooseQtPlatform();
    StudioApplication app(argc, argv);
    QApplication::setOrganizationName("Inkrig");
    QApplication::setApplicationName("Inkrig Studio");
    QApplication::setApplicationVersion(QString::fromLatin1(inkrig::kVersion));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/inkrig.svg")));
    QGuiApplication::setDesktopFileName(QStringLiteral("inkrig-studio"));

    QCommandLineParser parser;
    parser.setApplicationDescription("Inkrig Studio: sketch a character, rig it, pose it.");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("file", "A project (.inkrig) or an outline file, SVG or image.");
    const QCommandLineOption screenshot(
        "screenshot", "Open <file>, write a picture of the view to <png> and exit.", "png");
    const QCommandLineOption size("size", "Window size for --screenshot (default 1280x800).", "WxH",
                                  "1280x800");
    const QCommandLineOption time("time",
                                  "With --screenshot: the timeline's time, seconds; with "
                                  "--filmstrip: the first picture's.",
                                  "seconds", "0");
    const QCommandLineOption wholeWindow("whole-window",
                                         "With --screenshot: the whole window, not just the view.");
    const QCommandLineOption filmstrip(
        "filmstrip",
        "Open <file>, write its animation as a strip of pictures side by side to <png> and exit "
        "(with the motion clip's stick figure when it has one).",
        "png");
    const QCommandLineOption frames("frames", "With --filmstrip: how many pictures (default 8).",
                                    "N", "8");
    const QCommandLineOption tile(
        "tile", "With --filmstrip: each picture's size (default 360x480).", "WxH", "360x480");
    const QCommandLineOption turn(
        "turn",
        "With --screenshot or --filmstrip: look from this yaw and pitch, degrees "
        "(default 0,0: the drawing from the front).",
        "yaw,pitch", "0,0");
    const QCommandLineOption benchmark("benchmark",
                                       "Measure start-up, stroke-to-view and posing speed, "
                                       "print them and exit.");
    const QCommandLineOption weights(
        "weights",
        "With --screenshot or --filmstrip: colour the skin by this joint's weights (its name, "
        "as the Properties panel shows it), blue 0 to red 1.",
        "joint");
    parser.addOptions(
        {screenshot, size, time, wholeWindow, filmstrip, frames, tile, turn, weights, benchmark});
    parser.process(app);
    const QStringList angles = parser.value(turn).split(',');
    const double yawDegrees = angles.value(0).toDouble(), pitchDegrees = angles.value(1).toDouble();
    const QStringList files = parser.positionalArguments();

    inkrig::studio::MainWindow window;
    app.setWindow(&window);
    // --weights, once the file is open.
    const auto showAskedWeights = [&] {
        if (!parser.isSet(weights))
            return true;
        const auto shown = window.showWeightsOf(parser.value(weights));
        if (!shown)
            std::fprintf(stderr, "inkrig-studio: --weights: %s\n", shown.error().message.c_str());
        return bool(shown);
    };
    if (parser.isSet(benchmark))
        return inkrig::studio::runStudioBenchmark(window, sinceStart);
    if (parser.isSet(filmstrip)) {
        if (files.size() != 1) {
            std::fprintf(stderr, "inkrig-studio: --filmstrip needs one file to show\n");
            return 2;
        }
        inkrig::studio::FilmstripParams params;
        params.yawDegrees = yawDegrees;
        if (parser.isSet(time))
            params.from = parser.value(time).toDouble();
        params.pitchDegrees = pitchDegrees;
        bool ok = false;
        params.frames = parser.value(frames).toInt(&ok);
        const QStringList wh = parser.value(tile).split('x');
        params.tile = QSize(wh.value(0).toInt(), wh.value(1).toInt());
        if (!ok || wh.size() != 2) {
            std::fprintf(stderr, "inkrig-studio: --frames takes a number and --tile WxH\n");
            return 2;
        }
        window.show();
        if (auto opened = window.openFile(files[0]); !opened) {
            std::fprintf(stderr, "inkrig-studio: %s\n", opened.error().message.c_str());
            return 2;
        }
        if (!showAskedWeights())
            return 2;
        const auto strip = inkrig::studio::renderFilmstrip(window, params);
        if (!strip) {
            std::fprintf(stderr, "inkrig-studio: %s\n", strip.error().message.c_str());
            return 2;
        }
        if (!strip->save(parser.value(filmstrip))) {
            std::fprintf(stderr, "inkrig-studio: cannot write %s\n",
                         qPrintable(parser.value(filmstrip)));
            return 1;
        }
        std::printf("wrote %s (%d frames, %dx%d)\n", qPrintable(parser.value(filmstrip)),
                    params.frames, strip->width(), strip->height());
        return 0;
    }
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
        if (!showAskedWeights())
            return 2;
        // An animated project shows its first frame as scrubbing does (half resolution); the
        // full picture follows once the time has stayed put.
        window.timeline().keys().setCurrentTime(parser.value(time).toDouble());
        QEventLoop settle;
        QTimer::singleShot(300, &settle, &QEventLoop::quit);
        settle.exec();
        window.viewport().camera().yaw = yawDegrees * M_PI / 180.0;
        window.viewport().camera().pitch = pitchDegrees * M_PI / 180.0;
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
