#pragma once

#include <cstdint>
#include <vector>

#include <QImage>
#include <QRgb>

#include "inkrig/io/outline_file.h"

namespace inkrig::io {

/// How "figure-like" each pixel is: a pixel is figure when its value is above threshold.
/// The values vary linearly across anti-aliased edges, so marching squares can place the
/// boundary between pixels.
struct ForegroundField {
    enum class Rule { Opacity, BackgroundColour };
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> values;  ///< width * height, row by row, top row first
    double threshold = 127.5;          ///< never a whole number, so no value equals it
    Rule rule = Rule::Opacity;
    QRgb background = 0;            ///< the background colour (BackgroundColour rule), opaque
    std::int64_t figurePixels = 0;  ///< pixels above threshold
};

/// Decides which pixels are figure (see traceImage() for the rule) and grades them. The
/// image must not be null.
ForegroundField findForeground(const QImage& image, const ReadOptions& options);

}  // namespace inkrig::io
