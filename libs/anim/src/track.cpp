#include "inkrig/anim/track.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

namespace inkrig::anim {
namespace {

using Quaternion = Eigen::Quaterniond;
using Vector = Eigen::Vector3d;

constexpr double kSameTime = 1e-9;

// Slerp without choosing the shorter arc (the keys are already on one side).
Quaternion slerpDirect(const Quaternion& a, const Quaternion& b, double u) {
    const double dot = std::clamp(a.dot(b), -1.0, 1.0);
    if (dot > 0.9995) {  // nearly equal: a normalised lerp is exact enough and stable
        Quaternion q(a.coeffs() + u * (b.coeffs() - a.coeffs()));
        return q.normalized();
    }
    const double theta = std::acos(dot);
    const double s = std::sin(theta);
    const double wa = std::sin((1.0 - u) * theta) / s, wb = std::sin(u * theta) / s;
    return Quaternion(wa * a.coeffs() + wb * b.coeffs());
}

// A quaternion's squared norm this close to 1 counts as unit: what one division by the norm
// leaves (a few units in the last place).
constexpr double kUnitSquaredNorm = 4 * std::numeric_limits<double>::epsilon();

// Makes `q` a unit quaternion (a zero one stays zero), as a fixed point: normalising the result
// again changes no bit, so a saved and reloaded clip keeps its keys to the bit. Dividing by the
// norm until it is exactly 1 is not enough alone: 0.5 % of random keys do not get there in a
// few divisions and would be divided again at the next load (the project fuzzer found such a
// file). So a key is first brought within kUnitSquaredNorm (scaled by its largest component,
// so that tiny and huge keys neither underflow nor overflow, then divided by its norm), and
// then takes the exact unit a few more divisions reach, or stays as it is when they reach none.
void makeUnit(Quaternion& q) {
    // Exactly unit: a squared norm of 1, or one whose square root rounds to 1 (those are 1 and
    // 1 + 2^-52 alone), tested without the root.
    const auto exactlyUnit = [](double norm2) { return norm2 >= 1.0 && norm2 <= 1.0 + 0x1p-52; };
    double norm2 = q.squaredNorm();
    if (exactlyUnit(norm2))
        return;  // most keys
    if (!(std::abs(norm2 - 1.0) <= kUnitSquaredNorm)) {
        const double largest = q.coeffs().cwiseAbs().maxCoeff();
        if (!(largest > 0.0))
            return;
        q.coeffs() /= largest;
        for (int pass = 0; pass < 3 && !(std::abs(q.squaredNorm() - 1.0) <= kUnitSquaredNorm);
             ++pass)
            q.coeffs() /= std::sqrt(q.squaredNorm());
        norm2 = q.squaredNorm();
    }
    Quaternion exact = q;
    for (int pass = 0; pass < 4; ++pass) {
        exact.coeffs() /= std::sqrt(norm2);
        norm2 = exact.squaredNorm();
        if (exactlyUnit(norm2)) {
            q = exact;
            return;
        }
    }
    // No exact unit within reach: q stays as it is.
}

double hingeAngle(const Quaternion& q) {
    return 2.0 * std::atan2(q.z(), q.w());
}

// Cubic Hermite basis.
struct Hermite {
    double h00, h10, h01, h11;
    explicit Hermite(double u) {
        const double u2 = u * u, u3 = u2 * u;
        h00 = 2 * u3 - 3 * u2 + 1;
        h10 = u3 - 2 * u2 + u;
        h01 = -2 * u3 + 3 * u2;
        h11 = u3 - u2;
    }
};

// Linear interpolation data of the segment from the unit quaternion a to b (on its side).
struct ArcData {
    double cosine, angle, inverseSine;
};
ArcData arcBetween(const Quaternion& a, const Quaternion& b) {
    const double dot = std::clamp(a.dot(b), -1.0, 1.0);
    // A short arc (a key every frame) from its chord, x = sin(θ/2) = |b − a| / 2, which is also
    // more accurate there than acos(a·b): for θ < 0.1, θ = 2 asin x and sin θ = 2x √(1 − x²) by
    // series in x² to rounding, in Estrin's form (short dependency chains, so that the keys'
    // arcs overlap).
    const double x2 = 0.25 * (b.coeffs() - a.coeffs()).squaredNorm();
    if (x2 < 0.0025) {
        const double x = std::sqrt(x2), y2 = x2 * x2, y4 = y2 * y2;
        const double asinOverX = (1.0 + x2 * (1.0 / 6)) + y2 * (3.0 / 40 + x2 * (5.0 / 112)) +
                                 y4 * (35.0 / 1152 + x2 * (63.0 / 2816));
        const double cosHalf = (1.0 - x2 * 0.5) - y2 * (1.0 / 8 + x2 * (1.0 / 16)) -
                               y4 * (5.0 / 128 + x2 * (7.0 / 256));
        const double theta = 2.0 * x * asinOverX;
        return {dot, theta, theta > 1e-6 ? 1.0 / (2.0 * x * cosHalf) : 0.0};
    }
    const double theta = std::acos(dot);
    // sin(acos(dot)) without the sine: the arc's sine from its cosine.
    return {dot, theta, theta > 1e-6 ? 1.0 / std::sqrt(1.0 - dot * dot) : 0.0};
}

template <class T>
bool finite(const T& value) {
    if constexpr (std::is_same_v<T, Quaternion>)
        return value.coeffs().allFinite();
    else
        return value.allFinite();
}

}  // namespace

Quaternion slerpShorter(const Quaternion& a, const Quaternion& b, double u) {
    return slerpDirect(a, a.dot(b) < 0.0 ? Quaternion(-b.coeffs()) : b, u);
}

template <class T>
void Track<T>::normalise(bool clampTimes) {
    // Keys made in order (a retargeted clip, a bake) need neither the sort nor the copy: one
    // pass over the times (clamping them first if asked) finds both whether they are in order
    // and whether any repeats.
    bool sorted = true, duplicates = false;
    for (size_t i = 0; i < m_keys.size(); ++i) {
        if (clampTimes) {
            double& time = m_keys[i].time;
            time = std::isfinite(time) ? std::max(time, 0.0) : 0.0;
        }
        if (i == 0)
            continue;
        sorted = sorted && !(m_keys[i].time < m_keys[i - 1].time);
        duplicates = duplicates || m_keys[i].time - m_keys[i - 1].time <= kSameTime;
    }
    if (!sorted) {
        std::stable_sort(m_keys.begin(), m_keys.end(),
                         [](const Key<T>& a, const Key<T>& b) { return a.time < b.time; });
        duplicates = false;
        for (size_t i = 1; i < m_keys.size() && !duplicates; ++i)
            duplicates = m_keys[i].time - m_keys[i - 1].time <= kSameTime;
    }
    if (duplicates) {
        // Later duplicates win: keep the last of each run of equal times.
        std::vector<Key<T>> unique;
        for (const Key<T>& key : m_keys) {
            if (!unique.empty() && key.time - unique.back().time <= kSameTime)
                unique.back() = key;
            else
                unique.push_back(key);
        }
        m_keys = std::move(unique);
    }
    const size_t n = m_keys.size();
    bool smooth = false;
    if constexpr (std::is_same_v<T, Quaternion>) {
        // One pass: each key made a unit quaternion on the previous key's side, and the arc of
        // the segment that ends at it (its angle's cosine, and 1 / its sine) for slerp.
        m_arcs.resize(n);
        for (size_t i = 0; i < n; ++i) {
            Quaternion& q = m_keys[i].value;
            makeUnit(q);
            const bool flip = i == 0 ? q.w() < 0.0 : q.dot(m_keys[i - 1].value) < 0.0;
            if (flip)
                q.coeffs() = -q.coeffs();
            smooth = smooth || m_keys[i].interpolation == Interpolation::Smooth;
            if (i == 0)
                continue;
            const ArcData arc = arcBetween(m_keys[i - 1].value, q);
            m_arcs[i - 1] = {arc.cosine, arc.angle, arc.inverseSine};
        }
        if (n > 0)
            m_arcs[n - 1] = {1.0, 0.0, 0.0};
    } else {
        for (const Key<T>& key : m_keys)
            smooth = smooth || key.interpolation == Interpolation::Smooth;
    }
    // Only Smooth segments read the cubic data: a track of Linear and Constant keys (a
    // retargeted clip, a bake) goes without it until setInterpolation() makes a key Smooth.
    if (smooth) {
        buildCubics();
    } else {
        m_tangents.clear();
        m_angles.clear();
        m_slopes.clear();
    }
}

template <class T>
void Track<T>::buildCubics() {
    const size_t n = m_keys.size();
    m_tangents.assign(n, T{});
    if constexpr (std::is_same_v<T, Quaternion>) {
        // Tangents of the cubic through the keys, on the quaternions' components (the keys are
        // on one side of each other, so this is the shorter way): Catmull-Rom for uneven times,
        // one-sided at the ends. The curve is normalised when sampled.
        for (size_t i = 0; i < n && n > 1; ++i) {
            auto secant = [&](size_t k) {
                return Eigen::Vector4d((m_keys[k + 1].value.coeffs() - m_keys[k].value.coeffs()) /
                                       (m_keys[k + 1].time - m_keys[k].time));
            };
            const Eigen::Vector4d tangent =
                i == 0       ? secant(0)
                : i + 1 == n ? secant(n - 2)
                             : Eigen::Vector4d(0.5 * (secant(i - 1) + secant(i)));
            m_tangents[i].coeffs() = tangent;
        }
        // Hinge angles and their monotone (Fritsch–Butland) slopes: zero at a turning point, so
        // that no segment goes past its keys (and so past the joint's limits).
        m_angles.assign(n, 0.0);
        m_slopes.assign(n, 0.0);
        // Each key's angle in (−π, π], not unwrapped: a hinge's limits lie within that range,
        // and going between two keys the short way round could pass outside them.
        for (size_t i = 0; i < n; ++i) {
            // 2·atan2 lies in [−2π, 2π]: one wrap is std::remainder's result, without its cost.
            double angle = hingeAngle(m_keys[i].value);
            if (angle > std::numbers::pi)
                angle -= 2 * std::numbers::pi;
            else if (angle < -std::numbers::pi)
                angle += 2 * std::numbers::pi;
            m_angles[i] = angle;
        }
        for (size_t i = 0; i < n; ++i) {
            if (n < 2)
                break;
            auto secant = [&](size_t k) {
                return (m_angles[k + 1] - m_angles[k]) / (m_keys[k + 1].time - m_keys[k].time);
            };
            if (i == 0 || i + 1 == n) {
                m_slopes[i] = 0.0;  // the ends ease in and out, as Blender's clamped handles
            } else {
                const double d0 = secant(i - 1), d1 = secant(i);
                const double h0 = m_keys[i].time - m_keys[i - 1].time,
                             h1 = m_keys[i + 1].time - m_keys[i].time;
                m_slopes[i] = d0 * d1 <= 0.0
                                  ? 0.0
                                  : 3.0 * (h0 + h1) / ((2.0 * h1 + h0) / d0 + (h1 + 2.0 * h0) / d1);
            }
        }
    } else {
        for (size_t i = 0; i < n; ++i) {
            if (n < 2)
                break;
            auto secant = [&](size_t k) {
                return Vector((m_keys[k + 1].value - m_keys[k].value) /
                              (m_keys[k + 1].time - m_keys[k].time));
            };
            m_tangents[i] = i == 0       ? secant(0)
                            : i + 1 == n ? secant(n - 2)
                                         : Vector(0.5 * (secant(i - 1) + secant(i)));
        }
    }
}

template <class T>
size_t Track<T>::setKey(double time, const T& value, Interpolation interpolation) {
    m_keys.push_back({std::max(time, 0.0), value, interpolation});
    normalise();
    size_t best = 0;
    for (size_t i = 1; i < m_keys.size(); ++i)
        if (std::abs(m_keys[i].time - time) < std::abs(m_keys[best].time - time))
            best = i;
    return best;
}

template <class T>
void Track<T>::removeKeys(std::span<const size_t> indices) {
    const std::set<size_t> gone(indices.begin(), indices.end());
    std::vector<Key<T>> kept;
    for (size_t i = 0; i < m_keys.size(); ++i)
        if (!gone.contains(i))
            kept.push_back(m_keys[i]);
    m_keys = std::move(kept);
    normalise();
}

template <class T>
void Track<T>::moveKeys(std::span<const size_t> indices, double offset) {
    const std::set<size_t> moving(indices.begin(), indices.end());
    double earliest = std::numeric_limits<double>::infinity();
    for (size_t i : moving)
        if (i < m_keys.size())
            earliest = std::min(earliest, m_keys[i].time);
    if (!std::isfinite(earliest))
        return;
    offset = std::max(offset, -earliest);
    std::vector<Key<T>> still, moved;
    for (size_t i = 0; i < m_keys.size(); ++i) {
        Key<T> key = m_keys[i];
        if (moving.contains(i)) {
            key.time += offset;
            moved.push_back(key);
        } else {
            still.push_back(key);
        }
    }
    // Moved keys after the others, so that they win where they land on one.
    still.insert(still.end(), moved.begin(), moved.end());
    m_keys = std::move(still);
    normalise();
}

template <class T>
void Track<T>::scaleTime(double pivot, double factor) {
    if (!(factor > 0.0) || !std::isfinite(factor))
        return;
    for (Key<T>& key : m_keys)
        key.time = std::max(0.0, pivot + (key.time - pivot) * factor);
    normalise();
}

template <class T>
void Track<T>::setInterpolation(size_t index, Interpolation interpolation) {
    if (index >= m_keys.size())
        return;
    m_keys[index].interpolation = interpolation;
    if (interpolation == Interpolation::Smooth && m_tangents.size() != m_keys.size())
        buildCubics();  // the track's first Smooth key
}

template <class T>
std::vector<Key<T>> Track<T>::copyRange(double from, double to) const {
    std::vector<Key<T>> copied;
    for (const Key<T>& key : m_keys)
        if (key.time >= from - kSameTime && key.time <= to + kSameTime) {
            copied.push_back(key);
            copied.back().time = std::max(0.0, key.time - from);
        }
    return copied;
}

template <class T>
void Track<T>::paste(std::span<const Key<T>> keys, double time) {
    for (const Key<T>& key : keys) {
        m_keys.push_back(key);
        m_keys.back().time = std::max(0.0, key.time + time);
    }
    normalise();
}

template <class T>
void Track<T>::assign(std::vector<Key<T>> keys) {
    m_keys = std::move(keys);
    normalise(true);
}

template <class T>
std::string Track<T>::validate() const {
    for (size_t i = 0; i < m_keys.size(); ++i) {
        const Key<T>& key = m_keys[i];
        const std::string at = "key " + std::to_string(i);
        if (!std::isfinite(key.time) || key.time < 0.0)
            return at + ": time must be finite and ≥ 0";
        if (i > 0 && !(key.time > m_keys[i - 1].time))
            return at + ": times must increase";
        if (!finite(key.value))
            return at + ": value is not finite";
        if constexpr (std::is_same_v<T, Quaternion>) {
            if (std::abs(key.value.norm() - 1.0) > 1e-9)
                return at + ": rotation is not a unit quaternion";
            if (i == 0 ? key.value.w() < 0.0 : key.value.dot(m_keys[i - 1].value) < 0.0)
                return at + ": rotation is not on the shorter arc from the previous key";
        }
    }
    const bool smooth = std::any_of(m_keys.begin(), m_keys.end(), [](const Key<T>& key) {
        return key.interpolation == Interpolation::Smooth;
    });
    bool cached = !smooth || m_tangents.size() == m_keys.size();
    if constexpr (std::is_same_v<T, Quaternion>)
        cached =
            cached && m_arcs.size() == m_keys.size() &&
            (!smooth || (m_angles.size() == m_keys.size() && m_slopes.size() == m_keys.size()));
    if (!cached)
        return "the interpolation cache does not match the keys";
    return {};
}

template <class T>
T Track<T>::sample(double time, bool hinge) const {
    const size_t n = m_keys.size();
    if (n == 0) {
        if constexpr (std::is_same_v<T, Quaternion>)
            return Quaternion::Identity();
        else
            return Vector::Zero();
    }
    if (time <= m_keys.front().time)
        return m_keys.front().value;
    if (time >= m_keys.back().time)
        return m_keys.back().value;
    const auto next = std::upper_bound(m_keys.begin(), m_keys.end(), time,
                                       [](double t, const Key<T>& key) { return t < key.time; });
    const size_t k = static_cast<size_t>(next - m_keys.begin()) - 1;
    const Key<T>& a = m_keys[k];
    const Key<T>& b = m_keys[k + 1];
    const double h = b.time - a.time;
    const double u = (time - a.time) / h;
    switch (a.interpolation) {
        case Interpolation::Constant:
            return a.value;
        case Interpolation::Linear:
            if constexpr (std::is_same_v<T, Quaternion>) {
                // sin((1 − u)θ) = sin θ cos uθ − cos θ sin uθ: one sine and cosine a sample.
                const Arc& arc = m_arcs[k];
                if (arc.inverseSine == 0.0)
                    return Quaternion((a.value.coeffs() + u * (b.value.coeffs() - a.value.coeffs()))
                                          .normalized());
                const double c = std::cos(u * arc.angle), s = std::sin(u * arc.angle);
                return Quaternion((c - arc.cosine * s * arc.inverseSine) * a.value.coeffs() +
                                  (s * arc.inverseSine) * b.value.coeffs());
            } else {
                return a.value + u * (b.value - a.value);
            }
        case Interpolation::Smooth:
            break;
    }
    const Hermite w(u);
    if constexpr (std::is_same_v<T, Quaternion>) {
        if (hinge) {
            const double angle = w.h00 * m_angles[k] + w.h10 * h * m_slopes[k] +
                                 w.h01 * m_angles[k + 1] + w.h11 * h * m_slopes[k + 1];
            return Quaternion(std::cos(0.5 * angle), 0.0, 0.0, std::sin(0.5 * angle));
        }
        const Eigen::Vector4d q = w.h00 * a.value.coeffs() + w.h10 * h * m_tangents[k].coeffs() +
                                  w.h01 * b.value.coeffs() + w.h11 * h * m_tangents[k + 1].coeffs();
        return Quaternion(q.normalized());
    } else {
        return w.h00 * a.value + w.h10 * h * m_tangents[k] + w.h01 * b.value +
               w.h11 * h * m_tangents[k + 1];
    }
}

template class Track<Eigen::Quaterniond>;
template class Track<Eigen::Vector3d>;

}  // namespace inkrig::anim
