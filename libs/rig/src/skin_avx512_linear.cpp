// Linear blend skinning with AVX-512. This file is compiled with the AVX-512 flags: see
// skin_kernels.h for what it may include.

#include "skin_avx512.h"

namespace inkrig::rig::kernels {
namespace {

// The padded rows of influence k's joint, the joints packed as by jointsOf().
[[gnu::always_inline]] inline __m512 jointRows(const PaddedMatrix* table, std::uint64_t joints,
                                               int k) {
    return _mm512_load_ps(table[(joints >> (16 * k)) & 0xffff].values);
}

// Row sums of four vertices' products, each register a vertex: row r of every vertex lands in
// 128-bit lane r, vertex i in its element i (so lane 0 holds x0 x1 x2 x3, and so on).
[[gnu::always_inline]] inline __m512 rowSums(const __m512 (&q)[4]) {
    const __m512 a01 =
        _mm512_add_ps(_mm512_unpacklo_ps(q[0], q[1]), _mm512_unpackhi_ps(q[0], q[1]));
    const __m512 a23 =
        _mm512_add_ps(_mm512_unpacklo_ps(q[2], q[3]), _mm512_unpackhi_ps(q[2], q[3]));
    return _mm512_add_ps(_mm512_shuffle_ps(a01, a23, 0x44), _mm512_shuffle_ps(a01, a23, 0xee));
}

// Rows in lanes to x y z per vertex: element 3i + r is element 4r + i.
[[gnu::always_inline]] inline __m512i lanesToPoints() {
    return _mm512_setr_epi32(0, 4, 8, 1, 5, 9, 2, 6, 10, 3, 7, 11, 0, 0, 0, 0);
}

// Four vertices by linear blend skinning: the moved points as rowSums() leaves them and, when
// kNormals, the turned (not yet normalised) normals likewise. Reads 4 floats at each vertex's
// position and normal, so the fourth vertex must not be the array's last.
template <bool kNormals>
[[gnu::always_inline]] inline void skinLinearFour(const PaddedMatrix* table,
                                                  const std::uint16_t* joints, const float* weights,
                                                  const float* positions, const float* normals,
                                                  __m512& moved, __m512& turned) {
    __m512 q[4], nq[4];
    for (int i = 0; i < 4; ++i) {
        const std::uint64_t j = jointsOf(joints + 4 * i);
        const float* w = weights + 4 * i;
        // The weights: three spread from one load, the fourth broadcast from memory (the load
        // ports and the shuffle units are both close to their limits).
        const __m512 spread = _mm512_broadcast_f32x4(_mm_loadu_ps(w));
        const __m512 w0 = _mm512_permute_ps(spread, 0x00), w1 = _mm512_permute_ps(spread, 0x55),
                     w2 = _mm512_permute_ps(spread, 0xaa), w3 = _mm512_set1_ps(w[3]);
        // Two independent pairs, then their sum: a shorter dependency chain than four in a row.
        // Unused slots have weight 0 and joint 0: blending them is cheaper than a branch.
        const __m512 m01 =
            _mm512_fmadd_ps(w1, jointRows(table, j, 1), _mm512_mul_ps(w0, jointRows(table, j, 0)));
        const __m512 m23 =
            _mm512_fmadd_ps(w3, jointRows(table, j, 3), _mm512_mul_ps(w2, jointRows(table, j, 2)));
        const __m512 m = _mm512_add_ps(m01, m23);
        // Each row times (x, y, z) with its translation kept in the fourth element: the row sums
        // are the moved point. (The fourth float read is the next vertex's x; it is masked off.)
        const __m512 p = _mm512_broadcast_f32x4(_mm_loadu_ps(positions + 3 * i));
        q[i] = _mm512_mask_mul_ps(m, 0x7777, m, p);
        if constexpr (kNormals) {
            const __m512 n = _mm512_broadcast_f32x4(_mm_loadu_ps(normals + 3 * i));
            nq[i] = _mm512_maskz_mul_ps(0x7777, m, n);
        }
    }
    moved = rowSums(q);
    if constexpr (kNormals)
        turned = rowSums(nq);
}

// Sixteen vertices by linear blend skinning, with the reads of skinLinearFour(): writes the 48
// floats of moved points, and leaves the turned normals as four skinLinearFour() results.
template <bool kNormals>
[[gnu::always_inline]] inline void skinLinearSixteen(const PaddedMatrix* table,
                                                     const std::uint16_t* joints,
                                                     const float* weights, const float* positions,
                                                     const float* normals, float* positionsOut,
                                                     __m512 (&turned)[4]) {
    for (int g = 0; g < 4; ++g) {
        __m512 moved;
        skinLinearFour<kNormals>(table, joints + 16 * g, weights + 16 * g, positions + 12 * g,
                                 kNormals ? normals + 12 * g : nullptr, moved, turned[g]);
        _mm512_mask_storeu_ps(positionsOut + 12 * g, 0x0fff,
                              _mm512_permutexvar_ps(lanesToPoints(), moved));
    }
}

// Sixteen vectors (one register per coordinate) scaled to unit length.
[[gnu::always_inline]] inline void normalise(__m512 (&a)[3]) {
    const __m512 length2 = _mm512_max_ps(
        _mm512_fmadd_ps(a[0], a[0], _mm512_fmadd_ps(a[1], a[1], _mm512_mul_ps(a[2], a[2]))),
        _mm512_set1_ps(1e-30f));
    // 1/√ to 14 bits, then one Newton step: to within a few units in the last place.
    const __m512 estimate = _mm512_rsqrt14_ps(length2);
    const __m512 inverse = _mm512_mul_ps(
        estimate, _mm512_fnmadd_ps(_mm512_mul_ps(_mm512_set1_ps(0.5f), length2),
                                   _mm512_mul_ps(estimate, estimate), _mm512_set1_ps(1.5f)));
    for (int c = 0; c < 3; ++c)
        a[c] = _mm512_mul_ps(a[c], inverse);
}

// Sixteen turned normals, as skinLinearSixteen() leaves them, normalised: 48 floats.
[[gnu::always_inline]] inline void storeNormals(const __m512 (&n)[4], float* normalsOut) {
    // The four groups' x lanes to one register, and so for y and z: all 16 lanes busy.
    const __m512 t01 = _mm512_shuffle_f32x4(n[0], n[1], 0x44),
                 t23 = _mm512_shuffle_f32x4(n[2], n[3], 0x44);
    const __m512 z01 = _mm512_shuffle_f32x4(n[0], n[1], 0xaa),
                 z23 = _mm512_shuffle_f32x4(n[2], n[3], 0xaa);
    __m512 a[3] = {_mm512_shuffle_f32x4(t01, t23, 0x88), _mm512_shuffle_f32x4(t01, t23, 0xdd),
                   _mm512_shuffle_f32x4(z01, z23, 0x88)};
    normalise(a);
    storePoints(normalsOut, kInOrderPoints, a);
}

// Sixteen vertices by linear blend skinning with the joints' matrices in `table`: reads and
// writes exactly the sixteen vertices' data.
template <bool kNormals>
[[gnu::always_inline]] inline void skinLinearFewSixteen(
    const TransposedMatrices& table, const std::uint16_t* joints, const float* weights,
    const float* positions, const float* normals, float* positionsOut, float* normalsOut) {
    __m512i index[4];
    __m512 w[4];
    loadInfluences(joints, weights, index, w);
    __m512 p[3], n[3], moved[3], turned[3];
    loadPoints(positions, kInfluencePoints, p);
    if constexpr (kNormals)
        loadPoints(normals, kInfluencePoints, n);
    for (int r = 0; r < 3; ++r) {
        __m512 m[4];
        for (int c = 0; c < 4; ++c) {
            const float* element = table.values[4 * r + c];
            const __m512 low = _mm512_load_ps(element), high = _mm512_load_ps(element + 16);
            // Unused slots have weight 0 and joint 0: blending them is cheaper than a branch.
            m[c] = _mm512_add_ps(
                _mm512_fmadd_ps(w[1], _mm512_permutex2var_ps(low, index[1], high),
                                _mm512_mul_ps(w[0], _mm512_permutex2var_ps(low, index[0], high))),
                _mm512_fmadd_ps(w[3], _mm512_permutex2var_ps(low, index[3], high),
                                _mm512_mul_ps(w[2], _mm512_permutex2var_ps(low, index[2], high))));
        }
        moved[r] = _mm512_fmadd_ps(m[0], p[0],
                                   _mm512_fmadd_ps(m[1], p[1], _mm512_fmadd_ps(m[2], p[2], m[3])));
        if constexpr (kNormals)
            turned[r] =
                _mm512_fmadd_ps(m[0], n[0], _mm512_fmadd_ps(m[1], n[1], _mm512_mul_ps(m[2], n[2])));
    }
    storePoints(positionsOut, kInfluencePoints, moved);
    if constexpr (kNormals) {
        normalise(turned);
        storePoints(normalsOut, kInfluencePoints, turned);
    }
}

template <bool kNormals>
void skinLinearFewJoints(const SkinArrays& mesh, const TransposedMatrices& table,
                         float* positionsOut, float* normalsOut) {
    const auto [count, positions, normals, joints, weights] = mesh;
    const size_t blocks = count / 16;
    for (size_t b = 0; b < blocks; ++b)
        skinLinearFewSixteen<kNormals>(table, joints + 64 * b, weights + 64 * b, positions + 48 * b,
                                       kNormals ? normals + 48 * b : nullptr, positionsOut + 48 * b,
                                       kNormals ? normalsOut + 48 * b : nullptr);
    if (16 * blocks == count)
        return;
    TailBlock tail(mesh, 16 * blocks, kNormals);
    skinLinearFewSixteen<kNormals>(table, tail.joints, tail.weights, tail.positions, tail.normals,
                                   tail.positionsOut, tail.normalsOut);
    tail.put(positionsOut, normalsOut);
}

template <bool kNormals>
void skinLinearManyJoints(const SkinArrays& mesh, const PaddedMatrix* table, float* positionsOut,
                          float* normalsOut) {
    const auto [count, positions, normals, joints, weights] = mesh;
    if (count == 0)
        return;
    // Blocks of sixteen whose 16-byte reads stay inside the arrays: all but the last vertex.
    // A block's normals are finished after the next block's blending is under way: their long
    // chain of dependent steps then hides behind independent work.
    const size_t blocks = (count - 1) / 16;
    __m512 turned[4], pending[4];
    for (size_t b = 0; b < blocks; ++b) {
        skinLinearSixteen<kNormals>(table, joints + 64 * b, weights + 64 * b, positions + 48 * b,
                                    kNormals ? normals + 48 * b : nullptr, positionsOut + 48 * b,
                                    turned);
        if constexpr (kNormals) {
            if (b > 0)
                storeNormals(pending, normalsOut + 48 * (b - 1));
            for (int g = 0; g < 4; ++g)
                pending[g] = turned[g];
        }
    }
    if constexpr (kNormals)
        if (blocks > 0)
            storeNormals(pending, normalsOut + 48 * (blocks - 1));
    TailBlock tail(mesh, 16 * blocks, kNormals);
    skinLinearSixteen<kNormals>(table, tail.joints, tail.weights, tail.positions, tail.normals,
                                tail.positionsOut, turned);
    if constexpr (kNormals)
        storeNormals(turned, tail.normalsOut);
    tail.put(positionsOut, normalsOut);
}

}  // namespace

void skinLinearAvx512(const SkinArrays& mesh, const PaddedMatrix* rows, float* positionsOut,
                      float* normalsOut) {
    if (normalsOut)
        skinLinearManyJoints<true>(mesh, rows, positionsOut, normalsOut);
    else
        skinLinearManyJoints<false>(mesh, rows, positionsOut, nullptr);
}

void skinLinearAvx512FewJoints(const SkinArrays& mesh, const TransposedMatrices& table,
                               float* positionsOut, float* normalsOut) {
    if (normalsOut)
        skinLinearFewJoints<true>(mesh, table, positionsOut, normalsOut);
    else
        skinLinearFewJoints<false>(mesh, table, positionsOut, nullptr);
}

}  // namespace inkrig::rig::kernels
