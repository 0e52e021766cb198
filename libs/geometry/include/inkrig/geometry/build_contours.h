#pragma once

#include <span>
#include <string>
#include <vector>

#include "inkrig/base/error.h"
#include "inkrig/geometry/inflation_params.h"
#include "inkrig/geometry/types.h"

namespace inkrig::geometry {

/// One connected region of the sketch plane, ready to triangulate.
///
/// Invariants:
/// 1. loops is not empty; loops[0] is the outer boundary, counter-clockwise; the others are
///    holes, clockwise, each inside loops[0].
/// 2. Every loop has at least kMinLoopSamples points, about `spacing` apart, none repeated.
/// 3. The loops are simple and pairwise disjoint.
/// 4. sampleSource has the shape of loops; each entry indexes sources.
/// 5. sources is not empty and lists each input outline at most once.
struct Shape {
    struct Source {
        int outline = 0;            ///< index of the input outline
        std::vector<Vec2> polygon;  ///< that outline cleaned: no repeats, its own orientation
    };
    std::vector<std::vector<Vec2>> loops;        ///< resampled boundary loops, sketch plane
    std::vector<std::vector<int>> sampleSource;  ///< per loop, per sample: index into sources
    std::vector<Source> sources;                 ///< the input outlines united into this shape
    double spacing = 0.0;                        ///< sample spacing used, sketch units

    /// Indices into sources of the outlines containing p (on the boundary counts as inside).
    std::vector<int> sourcesContaining(const Vec2& p) const;
};

constexpr int kMinLoopSamples = 8;
/// Samples allowed over all loops; a spacing that would need more is rejected.
/// (A shape of 176 000 samples, a 2 000-tooth comb, made 3.7 million vertices and took 26 s to
/// rig; real drawings use a few hundred to a few thousand.)
constexpr int kMaxContourSamples = 60000;

/// Outline coordinates lie within ±kMaxSketchCoordinate sketch units (a drawing in pixels is
/// within ±10^5): beyond, squared lengths overflow and the glTF's float coordinates lose the
/// shape.
constexpr double kMaxSketchCoordinate = 1e7;

/// A drawing has at most kMaxOutlines outlines with kMaxOutlinePoints points in all; they make
/// at most kMaxShapes separate shapes (a character with its separately drawn pieces) with at
/// most kMaxDrawingSamples contour samples in all. Each shape is sampled relative to its own
/// size, so the work and the memory grow with the number of shapes: about 9 ms and 1 MB each,
/// 30 µs and 5 KB a sample (1 000 pieces: 197 000 samples). Past the bounds they grow with no use
/// (a damaged image traced into thousands of pieces, a file of specks, a thousand zigzags).
constexpr int kMaxOutlines = 10000;
constexpr long long kMaxOutlinePoints = 1'000'000;
constexpr int kMaxShapes = 1000;
constexpr int kMaxDrawingSamples = 300'000;
/// Uniting overlapping outlines costs their points times how many lie on top of each other
/// (the edges a horizontal line through each point crosses, summed): at most this, about 5 s.
/// A drawing of 1 000 separate pieces makes 1.5e6, the doll 2e3.
constexpr double kMaxUnionWork = 5e8;

/// Fails with InvalidParameter, naming the parameter, when one is outside its documented range.
Result<void> validateInflationParams(const InflationParams& params);

/// The checks buildContours() makes on each outline alone, with `name` ("the stroke") in the
/// message: at least 3 distinct finite points within ±kMaxSketchCoordinate, some area, no
/// self-crossing.
Result<void> checkOutline(const Outline& outline, const std::string& name);

/// The outlines of a sketch, cleaned, united and resampled.
struct ContourSet {
    std::vector<Shape> shapes;  ///< disjoint shapes, largest area first
    Warnings warnings;
};

/// Cleans every outline (drops repeated points, orients it), checks it, unites overlapping
/// outlines, splits disjoint ones into shapes and resamples each boundary uniformly (the
/// automatic spacing is relative to each shape's own size).
/// Fails with EmptyInput (no outlines), TooFewPoints (< 3 distinct points), ZeroArea (all
/// points on a line), SelfIntersection (an outline crosses itself; the message says where),
/// OutlineTooThin (an explicit spacing is too coarse for a thin part) or InvalidParameter.
Result<ContourSet> buildContours(std::span<const Outline> outlines, const InflationParams& params);

}  // namespace inkrig::geometry
