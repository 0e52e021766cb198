#include "filmstrip.h"

#include <cmath>

#include <QDockWidget>
#include <QEventLoop>
#include <QMenuBar>
#include <QPainter>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>

#include "main_window.h"
#include "timeline_widget.h"

namespace inkrig::studio {
namespace {

// Lets the window lay itself out and the view finish its full-resolution picture (scrubbing
// renders fast pictures first, then the full one once the time stays put).
void settle(int milliseconds) {
    QEventLoop loop;
    QTimer::singleShot(milliseconds, &loop, &QEventLoop::quit);
    loop.exec();
}

}  // namespace

Result<QImage> renderFilmstrip(MainWindow& window, const FilmstripParams& params) {
    if (params.frames < 1 || params.frames > 64)
        return fail(ErrorCode::InvalidParameter,
                    "a filmstrip has 1 to 64 frames, not " + std::to_string(params.frames));
    if (params.tile.width() < 32 || params.tile.height() < 32 || params.tile.width() > 4096 ||
        params.tile.height() > 4096)
        return fail(ErrorCode::InvalidParameter, "a filmstrip's tiles are 32 to 4096 pixels a side");
    ViewportWidget& view = window.viewport();
    if (!view.has3D())
        return fail(ErrorCode::EmptyInput,
                    "no 3D picture here (no display): run under a desktop or xvfb-run");
    if (window.document().model().shapes.empty())
        return fail(ErrorCode::EmptyInput, "the document has no model to show");

    // Only the view, at the tile's size.
    window.menuBar()->hide();
    window.statusBar()->hide();
    for (QDockWidget* dock : window.findChildren<QDockWidget*>())
        dock->hide();
    for (QToolBar* bar : window.findChildren<QToolBar*>())
        bar->hide();
    view.setFixedSize(params.tile);
    window.adjustSize();
    const bool skeleton = view.skeletonVisible();
    view.setSkeletonVisible(false);
    // The drawing's outlines stay where they were drawn while the character walks off them:
    // a pose tool shows the model alone.
    const Tool tool = view.tool();
    view.setTool(Tool::Pose);
    settle(100);

    TimelineWidget& timeline = window.timeline();
    const double from = params.from;
    const double to = params.to >= from ? params.to : window.document().animation().length;
    const bool follow = view.following();
    timeline.keys().setCurrentTime(0.0);
    settle(50);
    view.camera().yaw = params.yawDegrees * M_PI / 180.0;
    view.camera().pitch = params.pitchDegrees * M_PI / 180.0;
    view.frameAll();
    view.camera().zoom(1.0);  // a little closer: frameAll() leaves room for the whole sphere
    view.setFollow(true);

    const QSize tile = view.size();
    const int label = 22;
    QImage strip(tile.width() * params.frames, tile.height() + label, QImage::Format_RGB32);
    strip.fill(QColor(40, 42, 48));
    QPainter painter(&strip);
    painter.setPen(QColor(220, 222, 228));
    QFont font = painter.font();
    font.setPixelSize(14);
    painter.setFont(font);
    for (int k = 0; k < params.frames; ++k) {
        const double time = params.frames > 1 ? from + (to - from) * k / (params.frames - 1) : from;
        timeline.keys().setCurrentTime(time);
        settle(220);
        view.renderNow();
        const QImage picture = view.grab().toImage();
        const int x = k * tile.width();
        painter.drawImage(QRect(x, 0, tile.width(), tile.height()), picture);
        if (k > 0)
            painter.fillRect(QRect(x, 0, 1, tile.height() + label), QColor(20, 20, 24));
        painter.drawText(QRect(x, tile.height(), tile.width(), label), Qt::AlignCenter,
                         QString("%1 s").arg(time, 0, 'f', 2));
    }
    painter.end();
    view.setFollow(follow);
    view.setSkeletonVisible(skeleton);
    view.setTool(tool);
    view.setMinimumSize(0, 0);
    view.setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
    return strip;
}

}  // namespace inkrig::studio
