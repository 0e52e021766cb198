#pragma once

#include <QImage>
#include <QSize>

#include "inkrig/base/error.h"

namespace inkrig::studio {

class MainWindow;

/// How renderFilmstrip() lays out its pictures.
struct FilmstripParams {
    int frames = 8;              ///< evenly spaced from `from` to `to`, 1 to 64
    double from = 0.0;           ///< seconds
    double to = -1.0;            ///< seconds; below `from`: the animation's end
    QSize tile = QSize(360, 480);  ///< each picture, pixels
    double yawDegrees = 0.0;       ///< the camera's turn about the model's up axis (0: front)
    double pitchDegrees = 0.0;     ///< and its look down
};

/// The open document's animation as a strip of pictures side by side, to judge a motion at a
/// glance: each tile is the 3D view at one time, following the character (View ▸ Follow),
/// with the motion clip's stick figure beside it when the project has a motion source, and
/// the time written under it (the skeleton's joints and the drawing's outlines are not drawn). The window shows only its
/// view meanwhile. Fails with
/// InvalidParameter when `params` are out of range, and EmptyInput when there is no 3D picture
/// (no display) or nothing to show.
Result<QImage> renderFilmstrip(MainWindow& window, const FilmstripParams& params);

}  // namespace inkrig::studio
