#include "studio_benchmark.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include <QApplication>
#include <QFile>
#include <QMouseEvent>
#include <QThread>

#include "example_files.h"
#include "main_window.h"
#include "timeline_widget.h"

namespace inkrig::studio {
namespace {

// Milliseconds since the process was created (from /proc: its start time in clock ticks
// after boot, and the time since boot), or -1 where /proc is not there.
double millisecondsSinceProcessStart() {
    QFile stat("/proc/self/stat"), uptime("/proc/uptime");
    if (!stat.open(QIODevice::ReadOnly) || !uptime.open(QIODevice::ReadOnly))
        return -1.0;
    const QByteArray line = stat.readAll();
    const QList<QByteArray> fields = line.mid(line.lastIndexOf(')') + 2).split(' ');
    const double ticks = fields.value(19).toDouble();  // field 22 of the whole line
    const double boot = uptime.readAll().split(' ').value(0).toDouble();
    return (boot - ticks / 100.0) * 1000.0;  // USER_HZ is 100 on Linux
}

QString sample(const char* name) {
    return findResourceDirectory() + "/sketches/" + name + ".json";
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

}  // namespace

int runStudioBenchmark(MainWindow& window, const QElapsedTimer& sinceMain) {
    ViewportWidget& view = window.viewport();
    window.resize(1280, 800);
    window.show();
    while (view.renderedFrames() == 0 && view.has3D())
        QApplication::processEvents(QEventLoop::AllEvents, 5);
    QApplication::processEvents();
    const double sinceProcess = millisecondsSinceProcessStart();
    std::printf("display            %s\n",
                view.has3D() ? "yes: the 3D view renders (VTK, offscreen)" : "no: no 3D picture");
    std::printf("cold start         %.0f ms to the first painted window (%.0f ms after main)\n",
                sinceProcess, double(sinceMain.elapsed()));

    document::Document& doc = window.document();
    if (auto opened = window.openFile(sample("doll")); !opened) {
        std::fprintf(stderr, "inkrig-studio: %s\n", opened.error().message.c_str());
        return 2;
    }
    const geometry::Outline doll = doc.strokes().front().outline;
    std::vector<double> strokeTimes;
    for (int k = 0; k < 20; ++k) {
        (void)doc.eraseStroke(doc.strokes().front().id);
        view.repaint();
        QElapsedTimer timer;
        timer.start();
        (void)doc.addStroke(doll);
        view.repaint();  // rendered and painted before it returns
        strokeTimes.push_back(timer.nsecsElapsed() / 1e6);
    }
    std::printf(
        "stroke to view     %.1f ms median (doll: %zu vertices; stroke added, every stage "
        "re-run, view painted)\n",
        median(strokeTimes), doc.model().shapes.front().surface.positions.size());

    if (auto opened = window.openFile(sample("lobster")); !opened) {
        std::fprintf(stderr, "inkrig-studio: %s\n", opened.error().message.c_str());
        return 2;
    }
    size_t triangles = 0;
    for (const auto& shape : doc.model().shapes)
        triangles += shape.surface.triangles.size();
    // A real drag with the Pose tool: press on a joint, move round it, release.
    view.setTool(Tool::Pose);
    const int joint = std::min<int>(2, static_cast<int>(doc.rigs()[0].skeleton.joints.size()) - 1);
    const QPointF centre = *view.jointOnScreen({0, joint});
    auto send = [&](QEvent::Type type, const QPointF& at, Qt::MouseButton button,
                    Qt::MouseButtons buttons) {
        QMouseEvent event(type, at, view.mapToGlobal(at), button, buttons, Qt::NoModifier);
        QApplication::sendEvent(&view, &event);
    };
    const QPointF arm(6, 0);
    send(QEvent::MouseButtonPress, centre + arm, Qt::LeftButton, Qt::LeftButton);
    for (double scale : {0.5, 1.0}) {
        view.setInteractiveScale(scale);
        constexpr int kSteps = 200;
        const int before = view.renderedFrames();
        double renderMs = 0.0;
        QElapsedTimer timer;
        timer.start();
        for (int k = 1; k <= kSteps; ++k) {
            const double a = 0.6 * std::sin(k * 0.05);
            send(QEvent::MouseMove,
                 centre + 10 * QPointF(arm.x() * std::cos(a), arm.x() * std::sin(a)), Qt::NoButton,
                 Qt::LeftButton);
            view.repaint();
            renderMs += view.lastRenderMilliseconds();
        }
        const double seconds = timer.nsecsElapsed() / 1e9;
        const int rendered = view.renderedFrames() - before;
        std::printf(
            "posing drag        %.0f frames/s at %.0f%% resolution (lobster: %zu triangles, "
            "%d steps, %d rendered, %.1f ms a render)\n",
            kSteps / seconds, 100 * scale, triangles, kSteps, rendered,
            rendered ? renderMs / rendered : 0.0);
    }
    send(QEvent::MouseButtonRelease, centre + arm, Qt::LeftButton, Qt::NoButton);
    view.setInteractiveScale(0.0);

    // Scrubbing: a key on every joint at 0 s and 2 s, then the cursor moved frame by frame:
    // each step samples the clip, skins the model and renders and paints the view.
    std::vector<int> everyJoint;
    for (int j = 0; j < static_cast<int>(doc.rigs()[0].skeleton.joints.size()); ++j)
        everyJoint.push_back(j);
    (void)doc.resetPose();
    (void)doc.insertKeys(everyJoint, true, 0.0);
    (void)doc.poseJoint(0, joint,
                        Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ())));
    (void)doc.insertKeys(everyJoint, true, 2.0);
    KeyArea& keys = window.timeline().keys();
    std::vector<double> scrubTimes, poseTimes, renderTimes, paintTimes, timelineTimes;
    for (int f = 0; f <= 60; ++f) {
        QElapsedTimer step;
        step.start();
        keys.setCurrentTime(f / 30.0);  // samples the clip and skins the model
        const qint64 posed = step.nsecsElapsed();
        view.repaint();
        const qint64 painted = step.nsecsElapsed();
        keys.repaint();
        const qint64 done = step.nsecsElapsed();
        scrubTimes.push_back(done / 1e6);
        poseTimes.push_back(posed / 1e6);
        renderTimes.push_back(view.lastRenderMilliseconds());
        paintTimes.push_back((painted - posed) / 1e6 - view.lastRenderMilliseconds());
        timelineTimes.push_back((done - painted) / 1e6);
    }
    std::printf(
        "scrubbing          %.1f ms median a frame (lobster: sample %zu joints, skin, render, "
        "paint, timeline; 61 frames)\n"
        "                   of which pose + skin %.2f ms, render %.2f ms, view paint %.2f ms, "
        "timeline paint %.2f ms\n",
        median(scrubTimes), everyJoint.size(), median(poseTimes), median(renderTimes),
        median(paintTimes), median(timelineTimes));
    window.document().undoStack().setClean();  // nothing to save on the way out
    return 0;
}

}  // namespace inkrig::studio
