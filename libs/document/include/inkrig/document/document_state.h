#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <QFlags>

#include "inkrig/base/error.h"
#include "inkrig/document/project.h"
#include "inkrig/geometry/build_model.h"
#include "inkrig/rig/build_rig.h"

namespace inkrig::document {

/// An immutable part of a document state, shared between the states that have it in common:
/// an undo step holds two states, and they cost only the parts that differ.
template <class T>
using Shared = std::shared_ptr<const T>;

/// The pipeline stages, in order; each one's result depends on the ones before.
enum class Stage : std::uint8_t {
    Surface,   ///< strokes and inflation parameters → model
    Skeleton,  ///< model, joint parameters and joint edits → spine trees and skeletons
    Skin,      ///< skeletons and weight parameters → bindings and weights
    Current,   ///< nothing to do: every stage is up to date
};

/// What a state change touched, so that a view updates only that.
enum class Change : std::uint16_t {
    Strokes = 1 << 0,
    Parameters = 1 << 1,  ///< inflation, joint or weight parameters
    JointEdits = 1 << 2,
    Surface = 1 << 3,    ///< the model (meshes, axes)
    Skeleton = 1 << 4,   ///< joints and bones (their number, places, types or limits)
    Weights = 1 << 5,    ///< bindings and skin weights
    Pose = 1 << 6,       ///< joint rotations, root translation
    Animation = 1 << 7,  ///< the clip
    Stale = 1 << 8,      ///< which stages wait for a rebuild
    Motion = 1 << 9,     ///< the motion source (retarget mapping)
};
Q_DECLARE_FLAGS(Changes, Change)
Q_DECLARE_OPERATORS_FOR_FLAGS(Changes)

/// Everything a document holds at one point of its history: what the user made, and every
/// stage's result derived from it.
///
/// Invariants: every pointer is set. When `stale` is Current, model, rigs, poses and animation
/// are derived from the parts before them exactly as recompute() derives them; otherwise the
/// stages from `stale` on still show an earlier result (live update is off). poses has one
/// entry per rig, with one rotation per joint; the animation has no tracks or one rotation track
/// per joint of the first rig.
struct DocumentState {
    Shared<std::vector<Stroke>> strokes;
    /// Above every stroke id this document has used (Project::nextStrokeId).
    StrokeId nextStrokeId = 1;
    Shared<geometry::InflationParams> inflation;
    Shared<rig::RigParams> rigParams;
    Shared<std::vector<rig::JointEdit>> jointEdits;
    Shared<std::vector<rig::PieceEdit>> pieceEdits;
    Shared<geometry::Model> model;
    Shared<std::vector<rig::ShapeRig>> rigs;
    /// Changes whenever the skeleton stage ran: tells a skeleton change from a weights change.
    std::uint64_t skeletonRevision = 0;
    Shared<std::vector<rig::Pose>> poses;
    Shared<anim::Clip> animation;
    Shared<MotionSource> motion;
    Stage stale = Stage::Current;

    /// An empty document with default parameters.
    static DocumentState empty();
};

/// The parts in which two states differ (by identity: a part is changed when it was replaced).
Changes changesBetween(const DocumentState& before, const DocumentState& after);

/// The state with every stage from `from` on recomputed, and the stale mark cleared when it
/// reaches past it. The skeleton stage applies the joint edits: edits that no longer apply are
/// removed from the state and reported in `dropped` (with their index in the old edit list).
/// Poses and the animation follow the new skeleton: a joint keeps the rotations of the old
/// joint at its place (within half the part's width); other joints start at rest.
/// Fails with the pipeline's error (a message naming the stroke: "outline 2" is the second).
Result<DocumentState> recompute(DocumentState state, Stage from,
                                std::vector<rig::DroppedJointEdit>* dropped = nullptr);

/// The animation sampled at every frame for export (no frames when there is no animation).
rig::SampledClip bakedAnimation(const DocumentState& state);

/// The user's part of a state (what a project file holds).
Project projectOf(const DocumentState& state);

/// A state built from a project, every stage recomputed. Fails when a stroke id repeats, a
/// stroke or a parameter is invalid, or a pose or frame does not fit its joint names. Rotations
/// go to the joints of the same name; a joint with none starts at rest, and rotations of joint
/// names the skeleton does not have are reported in `warnings`. Edits that no longer apply
/// are dropped and reported there too.
Result<DocumentState> stateOfProject(const Project& project,
                                     std::vector<std::string>* warnings = nullptr);

}  // namespace inkrig::document
