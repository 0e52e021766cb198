#include "find_foreground.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <unordered_map>

namespace inkrig::io {
namespace {

// Below this share of transparent pixels the alpha channel is incidental (anti-aliased
// corners of a backdrop), and the colours decide.
constexpr double kMinTransparentFraction = 0.01;
constexpr int kOpaqueAlpha = 128;

int channelDistance(QRgb a, QRgb b) {
    return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                     std::abs(qBlue(a) - qBlue(b))});
}

QRgb blendOver(QRgb pixel, QRgb background) {
    const int alpha = qAlpha(pixel);
    if (alpha == 255)
        return pixel;
    auto mix = [alpha](int front, int back) {
        return (front * alpha + back * (255 - alpha) + 127) / 255;
    };
    return qRgb(mix(qRed(pixel), qRed(background)), mix(qGreen(pixel), qGreen(background)),
                mix(qBlue(pixel), qBlue(background)));
}

template <class Visit>
void forEachBorderPixel(const QImage& image, Visit visit) {
    const int w = image.width();
    const int h = image.height();
    auto row = [&](int y) { return reinterpret_cast<const QRgb*>(image.constScanLine(y)); };
    for (int x = 0; x < w; ++x) {
        visit(row(0)[x]);
        if (h > 1)
            visit(row(h - 1)[x]);
    }
    for (int y = 1; y + 1 < h; ++y) {
        visit(row(y)[0]);
        if (w > 1)
            visit(row(y)[w - 1]);
    }
}

// The most common colour along the border, found on a coarse grid (JPEG noise spreads one
// colour over neighbouring values) and then averaged over the border pixels close to it.
QRgb findBorderColour(const QImage& image, int tolerance) {
    auto bucketOf = [](QRgb c) {
        return ((qRed(c) >> 3) << 10) | ((qGreen(c) >> 3) << 5) | (qBlue(c) >> 3);
    };
    std::unordered_map<int, int> counts;
    bool anyOpaque = false;
    forEachBorderPixel(image, [&](QRgb c) {
        if (qAlpha(c) < kOpaqueAlpha)
            return;
        anyOpaque = true;
        ++counts[bucketOf(blendOver(c, qRgb(255, 255, 255)))];
    });
    if (!anyOpaque)
        return qRgb(255, 255, 255);
    const auto mode = std::max_element(counts.begin(), counts.end(), [](auto& a, auto& b) {
                          return a.second < b.second || (a.second == b.second && a.first > b.first);
                      })->first;
    const QRgb centre =
        qRgb(((mode >> 10) << 3) + 4, (((mode >> 5) & 31) << 3) + 4, ((mode & 31) << 3) + 4);
    long sum[3] = {0, 0, 0};
    long n = 0;
    forEachBorderPixel(image, [&](QRgb c) {
        if (qAlpha(c) < kOpaqueAlpha)
            return;
        const QRgb opaque = blendOver(c, qRgb(255, 255, 255));
        if (channelDistance(opaque, centre) > std::max(tolerance / 2, 4))
            return;
        sum[0] += qRed(opaque);
        sum[1] += qGreen(opaque);
        sum[2] += qBlue(opaque);
        ++n;
    });
    if (n == 0)
        return centre;
    return qRgb(static_cast<int>(sum[0] / n), static_cast<int>(sum[1] / n),
                static_cast<int>(sum[2] / n));
}

}  // namespace

ForegroundField findForeground(const QImage& source, const ReadOptions& options) {
    const QImage image = source.convertToFormat(QImage::Format_ARGB32);
    ForegroundField field;
    field.width = image.width();
    field.height = image.height();
    field.values.resize(static_cast<size_t>(field.width) * field.height);

    std::int64_t transparent = 0;
    if (image.hasAlphaChannel()) {
        for (int y = 0; y < field.height; ++y) {
            const auto* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
            for (int x = 0; x < field.width; ++x)
                transparent += qAlpha(row[x]) < kOpaqueAlpha;
        }
    }
    const auto total = static_cast<double>(field.values.size());
    if (transparent >= kMinTransparentFraction * total) {
        field.rule = ForegroundField::Rule::Opacity;
        field.threshold = kOpaqueAlpha - 0.5;
        for (int y = 0; y < field.height; ++y) {
            const auto* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
            std::uint8_t* out = field.values.data() + static_cast<size_t>(y) * field.width;
            for (int x = 0; x < field.width; ++x)
                out[x] = static_cast<std::uint8_t>(qAlpha(row[x]));
        }
    } else {
        const int tolerance = static_cast<int>(std::floor(options.backgroundTolerance * 255.0));
        field.rule = ForegroundField::Rule::BackgroundColour;
        field.threshold = tolerance + 0.5;
        field.background = findBorderColour(image, tolerance);
        // Distances saturate at twice the threshold, so between a background pixel and a
        // solid figure pixel the boundary falls halfway: on the pixel edge, as for the alpha
        // rule.
        const int saturation = std::min(255, 2 * tolerance + 1);
        for (int y = 0; y < field.height; ++y) {
            const auto* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
            std::uint8_t* out = field.values.data() + static_cast<size_t>(y) * field.width;
            for (int x = 0; x < field.width; ++x)
                out[x] = static_cast<std::uint8_t>(std::min(
                    saturation,
                    channelDistance(blendOver(row[x], field.background), field.background)));
        }
    }
    field.figurePixels = std::count_if(field.values.begin(), field.values.end(),
                                       [&](std::uint8_t v) { return v > field.threshold; });
    return field;
}

}  // namespace inkrig::io
