#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "inkrig/rig/build_spine_tree.h"
#include "inkrig/rig/skeleton.h"

namespace inkrig::rig {

enum class WeightMethod {
    /// Bone heat: each joint's weight diffuses over the surface (the cotangent Laplacian) from
    /// its bones' curved centre lines, seen along the spine tree. Smooth across the whole
    /// limb's width, with no crease. The default.
    Heat,
    /// Falloff along the spine: a smoothstep across a zone around each joint as wide as the
    /// part there, by arc length along the spine alone.
    Smooth,
    /// The paper's rule: near a joint, weights from the 2D distances to the two bones meeting
    /// there (equal distances give 0.5 each); bound rigidly elsewhere.
    Paper,
};

struct WeightParams {
    WeightMethod method = WeightMethod::Heat;
    /// Smooth and Paper: half-width of the blend zone around a joint, as a multiple of the
    /// part's radius there. Never more than half the distance to the next joint. In (0, 4].
    double blend = 1.0;

    bool operator==(const WeightParams&) const = default;
};

constexpr int kMaxInfluences = 4;  ///< glTF's limit

/// Skin weights of a surface.
///
/// Invariants (validate() checks them): one entry per vertex; joint indices valid; weights
/// ≥ 0, sorted by decreasing weight, summing to exactly 1 in float; unused slots have weight
/// 0 and joint 0.
struct SkinWeights {
    std::vector<std::array<std::uint16_t, kMaxInfluences>> joints;
    std::vector<std::array<float, kMaxInfluences>> weights;

    std::string validate(int jointCount) const;
    /// Each vertex's weight of joint `joint` (0 where it has none), for showing one joint's
    /// influence on the skin.
    std::vector<float> of(int joint) const;
};

/// Where a vertex is bound: the spine node it projects to and its arc-length position along
/// the tree (sketch units from the root), and the joint whose bone carries it.
struct Binding {
    int node = -1;
    double arc = 0.0;
    int joint = 0;
};

/// Binds every surface vertex to the spine: its sketch-plane projection's closest point on
/// the axis edges around the node it was made from (contour samples take the nearest node
/// they are joined to). Cannot fail.
std::vector<Binding> bindToSpine(const geometry::ShapeModel& shape, const SpineTree& tree,
                                 const Skeleton& skeleton);

/// The factorised bone-heat system of a surface and its binding to the spine, which do not
/// depend on the joints: kept with a rig so that binding its skin again after a joint edit
/// skips the factorisation.
struct HeatSystem;

/// Weights from the bindings. Cannot fail. `heat`: where bone heat keeps its system between
/// calls (see HeatSystem); null, it is made for this call alone.
SkinWeights computeWeights(const geometry::ShapeModel& shape, const SpineTree& tree,
                           const Skeleton& skeleton, const std::vector<Binding>& bindings,
                           const WeightParams& params,
                           std::shared_ptr<const HeatSystem>* heat = nullptr);

/// How sharply weights change across a surface: per edge, the weight jump is half the L1
/// distance between its two vertices' weight vectors (0: the same weights, 1: wholly different
/// joints). A jump near 1 shows as a tear or a crease when the joint bends.
struct WeightJumps {
    double largest = 0.0;
    int edges = 0;           ///< edges measured, each once
    int overHalf = 0;        ///< edges whose jump is above 0.5
    int overNineTenths = 0;  ///< above 0.9
};

/// The weight jumps over the edges of `triangles` (vertex indices into `weights`).
WeightJumps measureWeightJumps(const std::vector<geometry::Tri>& triangles,
                               const SkinWeights& weights);

}  // namespace inkrig::rig
