#pragma once

#include <vector>

#include "inkrig/base/error.h"
#include "inkrig/geometry/types.h"

namespace inkrig::io {

/// What a reader found in a file: the outlines, in sketch units with y up, and anything the
/// user should know about how they were obtained (specks dropped, ...).
///
/// Traced outlines (images, SVG) are ordered piece by piece, largest piece first: each outer
/// outline (counter-clockwise, hole = false) is followed by the holes inside it (clockwise,
/// hole = true). Outlines read from JSON keep the file's order and orientation.
struct OutlineFile {
    std::vector<geometry::Outline> outlines;
    Warnings warnings;
};

/// How images and SVG drawings are turned into outlines. JSON files ignore these.
///
/// Invariants (validate() checks exactly these):
/// 1. 16 <= rasterSize <= 16384.
/// 2. 0 <= minSpeckFraction < 1.
/// 3. 0 <= simplifyTolerance <= 10.
/// 4. 0 < backgroundTolerance < 1.
struct ReadOptions {
    /// Size of the long side, in pixels, of the image an SVG drawing is rendered to before
    /// tracing. Larger is more precise and slower.
    int rasterSize = 1024;
    /// Separate pieces (and holes) whose area is below this fraction of the largest piece's
    /// area are dropped, with a SpecksDropped warning. 0.0005 removes dust and JPEG noise
    /// but keeps the pin-prick eye of a game-icons.net kangaroo (0.0015 of its body).
    double minSpeckFraction = 0.0005;
    /// Douglas–Peucker tolerance in pixels (of the image, or of the rendered SVG). The traced
    /// outlines stay within this distance of the pixel-exact boundary; 0 keeps every point.
    double simplifyTolerance = 0.7;
    /// Without a transparent background, a pixel belongs to the figure when one of its
    /// channels differs from the background colour by more than this fraction of full
    /// intensity. 0.2 (51 of 255) ignores JPEG noise.
    double backgroundTolerance = 0.2;

    /// Fails with InvalidParameter naming the first field that breaks an invariant.
    Result<void> validate() const;
};

}  // namespace inkrig::io
