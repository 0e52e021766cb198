#include "inkrig/io/trace_image.h"

#include <cstdio>
#include <string>

#include "find_foreground.h"
#include "march_squares.h"
#include "nest_loops.h"
#include "simplify_loops.h"

namespace inkrig::io {
namespace {

// Loops under this many square pixels are dust whatever the size of the figure.
constexpr double kMinPieceAreaPixels = 2.0;

std::string colourName(QRgb colour) {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", qRed(colour), qGreen(colour),
                  qBlue(colour));
    return buffer;
}

std::string percentText(double fraction) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g %%", 100.0 * fraction);
    return buffer;
}

std::string speckMessage(const NestedLoops& nested, double minSpeckFraction) {
    std::string parts;
    if (nested.piecesDropped > 0)
        parts = std::to_string(nested.piecesDropped) +
                (nested.piecesDropped == 1 ? " tiny piece" : " tiny pieces");
    if (nested.holesDropped > 0)
        parts += (parts.empty() ? "" : " and ") + std::to_string(nested.holesDropped) +
                 (nested.holesDropped == 1 ? " tiny hole" : " tiny holes");
    const int total = nested.piecesDropped + nested.holesDropped;
    return "dropped " + std::to_string(total) + (total == 1 ? " speck (" : " specks (") + parts +
           ", each under " + percentText(minSpeckFraction) +
           " of the largest piece's area); lower minSpeckFraction to keep them";
}

}  // namespace

Result<OutlineFile> traceImage(const QImage& image, const ReadOptions& options) {
    if (auto valid = options.validate(); !valid)
        return std::unexpected(valid.error());
    if (image.isNull() || image.width() == 0 || image.height() == 0)
        return fail(ErrorCode::EmptyInput, "the image is empty (no pixels)");

    const ForegroundField field = findForeground(image, options);
    if (field.figurePixels == 0) {
        if (field.rule == ForegroundField::Rule::Opacity)
            return fail(ErrorCode::NoForeground,
                        "the image has no figure: every pixel is transparent or nearly so");
        return fail(ErrorCode::NoForeground,
                    "the image has no figure: every pixel matches the background colour " +
                        colourName(field.background) +
                        "; draw the shape in a different colour or on a transparent background");
    }

    std::vector<std::vector<geometry::Vec2>> loops = marchSquares(field);
    const double height = field.height;
    for (auto& loop : loops)
        for (geometry::Vec2& p : loop)
            p.y() = height - p.y();

    NestedLoops nested = nestLoops(std::move(loops), options.minSpeckFraction, kMinPieceAreaPixels);
    if (nested.loops.empty())
        return fail(ErrorCode::NoForeground,
                    "the image has no figure: only " + std::to_string(nested.piecesDropped) +
                        " specks of a few pixels differ from the background");
    const auto simplified = simplifyLoops(nested.loops, options.simplifyTolerance);

    OutlineFile file;
    file.outlines.reserve(simplified.size());
    for (size_t i = 0; i < simplified.size(); ++i)
        file.outlines.push_back({simplified[i], {}, nested.isHole[i]});
    if (nested.piecesDropped + nested.holesDropped > 0)
        file.warnings.push_back(
            {WarningCode::SpecksDropped, speckMessage(nested, options.minSpeckFraction)});
    return file;
}

}  // namespace inkrig::io
