#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Geometry>

namespace inkrig::anim {

/// How the value goes from a key to the next one (the key's own setting, as in Blender).
enum class Interpolation : std::uint8_t {
    Constant,  ///< holds the key's value until the next key
    Linear,    ///< slerp along the shorter arc (rotations), straight line (translations)
    Smooth,    ///< a cubic through the keys (Catmull-Rom tangents): on the quaternion's
               ///< components, normalised, for rotations; for hinge joints a monotone cubic of
               ///< the angle, which never overshoots the keys (so never the joint's limits)
};

template <class T>
struct Key {
    double time = 0.0;  ///< seconds
    T value;
    Interpolation interpolation = Interpolation::Smooth;
};

/// The same key to the bit (a rotation's four coefficients compared, not the rotation it
/// stands for: q and −q differ).
template <typename T>
bool operator==(const Key<T>& a, const Key<T>& b) {
    if constexpr (std::is_same_v<T, Eigen::Quaterniond>)
        return a.time == b.time && a.value.coeffs() == b.value.coeffs() &&
               a.interpolation == b.interpolation;
    else
        return a.time == b.time && a.value == b.value && a.interpolation == b.interpolation;
}

using RotationKey = Key<Eigen::Quaterniond>;
using TranslationKey = Key<Eigen::Vector3d>;

/// The keys of one channel (a joint's rotation, or the root's translation), always valid.
///
/// Invariants (validate() checks them; every editing function keeps them):
/// 1. keys are sorted by time, strictly increasing, all finite and ≥ 0;
/// 2. values are finite; rotations are unit quaternions (|q| = 1 within 1e-9) with w ≥ 0 for
///    the first key and each key on the same side as the previous one (q·p ≥ 0), so that
///    interpolation always takes the shorter arc;
/// 3. the cached interpolation data belongs to the keys: rotations' arcs (for Linear segments)
///    always; the cubic data (tangents, hinge angles and slopes) whenever any key is Smooth,
///    as only Smooth segments read it (a track of Linear and Constant keys goes without).
template <class T>
class Track {
public:
    const std::vector<Key<T>>& keys() const { return m_keys; }
    /// The same keys to the bit (the cubic data follows from them).
    bool operator==(const Track& other) const { return m_keys == other.m_keys; }
    bool empty() const { return m_keys.empty(); }
    size_t size() const { return m_keys.size(); }

    /// Sets a key at `time`: replaces the key already there (within 1e-9 s) or inserts one.
    /// Returns its index.
    size_t setKey(double time, const T& value, Interpolation interpolation = Interpolation::Smooth);
    /// Removes the keys with these indices (any order, repeats allowed).
    void removeKeys(std::span<const size_t> indices);
    /// Moves the keys with these indices by `offset` seconds (clamped so that none goes below
    /// 0); a moved key that lands on a key that did not move replaces it.
    void moveKeys(std::span<const size_t> indices, double offset);
    /// Scales every key time about `pivot` by `factor` > 0.
    void scaleTime(double pivot, double factor);
    void setInterpolation(size_t index, Interpolation interpolation);
    /// The keys in [from, to], with times relative to `from` (for copy and paste).
    std::vector<Key<T>> copyRange(double from, double to) const;
    /// Sets the keys at `time` + their own times (replacing keys at the same times).
    void paste(std::span<const Key<T>> keys, double time);
    /// Replaces all keys (sorted and made valid: later duplicates win).
    void assign(std::vector<Key<T>> keys);

    /// The first broken invariant, or an empty string.
    std::string validate() const;

    /// The value at `time` (held before the first key and after the last). `hinge`: the
    /// rotations turn about z only, and Smooth segments use a monotone cubic of the angle.
    T sample(double time, bool hinge = false) const;

private:
    // Sorts, merges duplicates, fixes signs, rebuilds the cache; `clampTimes`: first makes
    // every time finite and ≥ 0 (non-finite ones 0).
    void normalise(bool clampTimes = false);
    void buildCubics();  // the Smooth segments' cache, from the (normalised) keys
    std::vector<Key<T>> m_keys;
    struct Arc {
        double cosine, angle, inverseSine;  // of the segment from a key to the next
    };
    // The cubic data is empty while no key is Smooth.
    std::vector<T> m_tangents;     // cubic tangents (a rotation's as 4 components)
    std::vector<Arc> m_arcs;       // rotations: each segment's arc, for slerp
    std::vector<double> m_angles;  // rotations: the angle about z of each key, in (−π, π]
    std::vector<double> m_slopes;  // rotations: monotone cubic slopes of the angle
};

using RotationTrack = Track<Eigen::Quaterniond>;
using TranslationTrack = Track<Eigen::Vector3d>;

extern template class Track<Eigen::Quaterniond>;
extern template class Track<Eigen::Vector3d>;

/// Spherical linear interpolation along the shorter arc; exact at u = 0 and u = 1.
Eigen::Quaterniond slerpShorter(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double u);

}  // namespace inkrig::anim
