#pragma once

#include <QByteArray>

#include "inkrig/base/error.h"
#include "inkrig/io/outline_file.h"

namespace inkrig::io {

/// The numbers an SVG's path data (`d`) and polygons (`points`) may hold: about 5 000 line
/// segments, 23 times what the largest real drawing here uses (425 numbers). Qt's rasteriser
/// takes some 2 ms a segment on long crossing ones (40 000 numbers: 41 s), so the bound keeps
/// a hostile file's rendering near 10 s.
constexpr long long kMaxSvgPathNumbers = 10'000;

/// Reads the silhouette of an SVG drawing: renders it (Qt SVG, SVG Tiny 1.2) on a
/// transparent image options.rasterSize pixels on its long side, keeping the viewBox's
/// aspect, traces that image with traceImage() and maps the outlines back to viewBox units:
/// x as in the SVG, y mirrored inside the viewBox (y = 2 minY + height - ySvg), so for a
/// viewBox "0 0 w h" the bottom-left corner is (0, 0) and y = h - ySvg.
///
/// A drawing on a transparent background gives its filled shapes; a drawing that first
/// paints a full background square (game-icons.net) gives the figure drawn on top of it.
/// The simplify tolerance and speck sizes are in rendered pixels. Needs no application
/// object, except for text: fonts exist only inside a QGuiApplication (any platform,
/// offscreen included), and without one a drawing with text is refused.
///
/// An `<image>` that names a file is left out with a warning (LinkedFileIgnored), never read.
///
/// Fails with EmptyInput (no data), ParseError (not a valid SVG document), UnsupportedFormat
/// (gzip-compressed SVG; text without a QGuiApplication), NoForeground (nothing is drawn),
/// TooLarge (path data past kMaxSvgPathNumbers) or InvalidParameter (options.validate()).
Result<OutlineFile> readSvg(const QByteArray& data, const ReadOptions& options = {});

}  // namespace inkrig::io
