#pragma once

namespace inkrig::geometry {

/// How the flat shape is given depth.
enum class InflationMode {
    /// Height ∝ √h with −Δh = 1 on the shape and h = 0 on the contour: an exact round
    /// cross-section on a long strip, no creases. The default (README explains why).
    Smooth,
    /// The paper's (and Teddy's) method: axis nodes elevated to their distance from the
    /// contour, joined to the contour by quarter ovals.
    Teddy,
};

/// Every parameter of the outline → mesh pipeline, with the defaults `inkrig mesh` uses.
struct InflationParams {
    /// Distance between contour samples, sketch units. 0 picks relativeSpacing × each shape's
    /// bounding-box diagonal (and refines it where a part is too thin).
    double spacing = 0.0;
    /// Automatic spacing as a fraction of the bounding-box diagonal. Used when spacing == 0.
    double relativeSpacing = 0.011;
    /// Taubin smoothing passes over the resampled contour (0 = none). Each pass removes
    /// jitter a few samples long without shrinking the outline.
    int smoothingPasses = 2;
    /// Samples per quarter cross-section, from the contour to the top (≥ 2). In smooth mode
    /// it sets the interior density: the widest part gets about this many rings.
    int rings = 4;
    /// Height scale: 1 gives round cross-sections on limbs, 0.5 a flatter model. In (0, 10].
    double amount = 1.0;
    /// Teddy's pruning of small axis branches (on by default; off keeps every branch).
    bool prune = true;
    InflationMode mode = InflationMode::Smooth;
    /// Fill holes (inner outlines, and areas enclosed by overlapping strokes) and warn.
    /// When false, holes are kept and the surface gets a tunnel through each of them.
    bool fillHoles = true;

    bool operator==(const InflationParams&) const = default;
};

}  // namespace inkrig::geometry
