#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "inkrig/anim/track.h"
#include "inkrig/rig/skeleton.h"

// The layering's model of a skeleton (layerLimbsInDepth()): limbs as chains of spheres, posed
// frame by frame, and the turns it gives them.
namespace inkrig::anim::detail {

// A sphere of a limb, in its joint's rest frame.
struct Sphere {
    int joint = -1;
    int limb = -1;
    size_t below = 0;  // the index along its limb's chain of the joint it hangs from
    Eigen::Vector3d local;
    double radius = 0.0, thickness = 0.0;
    bool excluded = false;  // near one of its own limb's joints, or in the body at rest
    // How far from the body's outline it must stay: its radius, or less where it lies closer
    // at rest (limb and body are one surface there).
    double clearance = 0.0;
    // Spheres of other limbs it overlaps at rest, where the two are one surface: no clash
    // between them counts.
    std::vector<size_t> touchingAtRest;
    bool touches(size_t other) const {
        return std::find(touchingAtRest.begin(), touchingAtRest.end(), other) !=
               touchingAtRest.end();
    }
};

// The skeleton as the layering poses it.
struct Model {
    std::vector<int> parents;
    std::vector<Eigen::Quaterniond> restWorld, restLocal;
    std::vector<Eigen::Vector3d> offsetLocal;  // joint position in its parent's rest frame
    Eigen::Vector3d rootPosition = Eigen::Vector3d::Zero();
    std::vector<Sphere> spheres;
    struct Limb {
        std::vector<int> chain;               // its joints, from the one at the body down
        std::vector<std::vector<int>> below;  // per chain joint: it and every joint under it
        std::vector<bool> movable;            // per chain joint: may be turned out of the plane
        Eigen::Vector3d tipLocal;             // the tip, in the last chain joint's rest frame
        std::vector<size_t> spheres;
    };
    std::vector<Limb> limbs;
    const rig::BodyField* body = nullptr;
    // At rest: the centre of the body's cells.
    Eigen::Vector3d bodyCentre = Eigen::Vector3d::Zero();
};

Model modelOf(const rig::Skeleton& skeleton, bool keepHinges);

// One frame posed: joints' world rotations and positions, and the spheres' centres.
struct Posed {
    std::vector<Eigen::Quaterniond> rotation;
    std::vector<Eigen::Vector3d> position;
    std::vector<Eigen::Vector3d> centre;
    std::vector<Eigen::Matrix3d> matrix;  // scratch
};

/// Poses frame `frame` of `keys` (one track per joint, rotations relative to the rest pose);
/// the spheres' centres too unless `spheres` is false.
void pose(const Model& m, const std::vector<std::vector<RotationKey>>& keys, size_t frame,
          Posed& out, bool spheres = true);

/// The unit in-plane direction from chain joint k of a limb to its tip, or false when it
/// points at the viewer. Where the limb folds back on itself below the joint (the tip within
/// 0.8 of the way to the next joint, in the plane), it turns towards the next joint, all the
/// way at 0.4: the tip's direction says nothing about the limb there.
bool chordDirection(const Model::Limb& limb, size_t k, const Posed& posed, Eigen::Vector3d& u);

/// Turns chain joint k of limb l, and all below it, by `turn` (model space, about the joint)
/// in the posed frame.
void turnBelow(const Model& m, size_t l, size_t k, const Eigen::Quaterniond& turn, Posed& posed);

/// A joint's key changed so that the joint (and all below it) turns by `turn`, a rotation in
/// model space about the joint, on top of its posed rotation.
void turnKey(const Model& m, const Posed& posed, int joint, const Eigen::Quaterniond& turn,
             RotationKey& key);

/// How far limb l's part below its second joint points out of the plane: the sine of its
/// chord's angle with the plane (0 for a limb of one joint).
double riseBelowFirst(const Model& m, size_t l, const Posed& posed);

/// Limb l's first joint turned out of the plane by `turn` (posed already): the joints below
/// its second keep their orientation as far as they point out of the plane (`rise`, from
/// riseBelowFirst() before the turn), the second's key turning back, so that a forearm held
/// towards the viewer is carried in depth instead of turning into the drawing, while a limb in
/// the plane turns whole.
void keepBelowFirst(const Model& m, size_t l, const Eigen::Quaterniond& turn, double rise,
                    Posed& posed, std::vector<std::vector<RotationKey>>& keys, size_t frame);

}  // namespace inkrig::anim::detail
