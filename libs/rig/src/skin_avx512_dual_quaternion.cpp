// Dual-quaternion skinning with AVX-512. This file is compiled with the AVX-512 flags: see
// skin_kernels.h for what it may include.

#include "skin_avx512.h"

namespace inkrig::rig::kernels {
namespace {

// Influence k's dual quaternion from a row of the signed pair table.
[[gnu::always_inline]] inline __m256 jointDualQuaternion(const PaddedDualQuaternion* row,
                                                         std::uint64_t joints, int k) {
    return _mm256_load_ps(row[(joints >> (16 * k)) & 0xffff].values);
}

// a turned by the unit quaternion r, then moved by t: a + 2 r × (r × a + rw a) + t.
[[gnu::always_inline]] inline void rotate(const __m512 (&r)[4], const __m512 (&a)[3],
                                          const __m512* t, __m512 (&out)[3]) {
    const __m512 cx =
        _mm512_fmadd_ps(r[3], a[0], _mm512_fmsub_ps(r[1], a[2], _mm512_mul_ps(r[2], a[1])));
    const __m512 cy =
        _mm512_fmadd_ps(r[3], a[1], _mm512_fmsub_ps(r[2], a[0], _mm512_mul_ps(r[0], a[2])));
    const __m512 cz =
        _mm512_fmadd_ps(r[3], a[2], _mm512_fmsub_ps(r[0], a[1], _mm512_mul_ps(r[1], a[0])));
    const __m512 two = _mm512_set1_ps(2.0f);
    out[0] = _mm512_fmadd_ps(two, _mm512_fmsub_ps(r[1], cz, _mm512_mul_ps(r[2], cy)), a[0]);
    out[1] = _mm512_fmadd_ps(two, _mm512_fmsub_ps(r[2], cx, _mm512_mul_ps(r[0], cz)), a[1]);
    out[2] = _mm512_fmadd_ps(two, _mm512_fmsub_ps(r[0], cy, _mm512_mul_ps(r[1], cx)), a[2]);
    if (t)
        for (int c = 0; c < 3; ++c)
            out[c] = _mm512_add_ps(out[c], t[c]);
}

// Sixteen vertices' blended dual quaternions, unnormalised: register c of r (and of d) holds
// component c of all sixteen, vertex kTransposed[l] in lane l.
[[gnu::always_inline]] inline void blendDualQuaternions(const PaddedDualQuaternion* pairs,
                                                        size_t jointCount,
                                                        const std::uint16_t* joints,
                                                        const float* weights, __m512 (&r)[4],
                                                        __m512 (&d)[4]) {
    // Blend: one 8-float register per vertex, two vertices to a 16-float register.
    __m512 z[8];
    for (int p = 0; p < 8; ++p) {
        __m256 b[2];
        for (int h = 0; h < 2; ++h) {
            const int v = 2 * p + h;
            const std::uint64_t j = jointsOf(joints + 4 * v);
            const PaddedDualQuaternion* row = pairs + (j & 0xffff) * jointCount;
            const float* w = weights + 4 * v;
            const __m256 b01 = _mm256_fmadd_ps(
                _mm256_set1_ps(w[1]), jointDualQuaternion(row, j, 1),
                _mm256_mul_ps(_mm256_set1_ps(w[0]), jointDualQuaternion(row, j, 0)));
            const __m256 b23 = _mm256_fmadd_ps(
                _mm256_set1_ps(w[3]), jointDualQuaternion(row, j, 3),
                _mm256_mul_ps(_mm256_set1_ps(w[2]), jointDualQuaternion(row, j, 2)));
            b[h] = _mm256_add_ps(b01, b23);
        }
        z[p] = _mm512_castpd_ps(_mm512_insertf64x4(_mm512_castps_pd(_mm512_castps256_ps512(b[0])),
                                                   _mm256_castps_pd(b[1]), 1));
    }
    // Transpose: first 4×4 within 128-bit lanes, then the lanes.
    __m512 u[2][4];
    transposeLanes({z[0], z[1], z[2], z[3]}, u[0]);
    transposeLanes({z[4], z[5], z[6], z[7]}, u[1]);
    for (int c = 0; c < 4; ++c) {
        r[c] = _mm512_shuffle_f32x4(u[0][c], u[1][c], 0x88);
        d[c] = _mm512_shuffle_f32x4(u[0][c], u[1][c], 0xdd);
    }
}

// Sixteen vertices moved by their blended dual quaternions, r and d with the vertices in `order`
// (all reads and writes inside the 16).
template <bool kNormals>
[[gnu::always_inline]] inline void moveByDualQuaternions(__m512 (&r)[4], __m512 (&d)[4],
                                                         const PointShuffles& order,
                                                         const float* positions,
                                                         const float* normals, float* positionsOut,
                                                         float* normalsOut) {
    // Normalise by the real part's length (exact square root: skinning must not drift).
    __m512 norm2 = _mm512_mul_ps(r[0], r[0]);
    for (int c = 1; c < 4; ++c)
        norm2 = _mm512_fmadd_ps(r[c], r[c], norm2);
    const __mmask16 safe = _mm512_cmp_ps_mask(norm2, _mm512_set1_ps(1e-24f), _CMP_GT_OQ);
    const __m512 one = _mm512_set1_ps(1.0f);
    const __m512 inverse = _mm512_mask_div_ps(one, safe, one, _mm512_sqrt_ps(norm2));
    for (int c = 0; c < 4; ++c) {
        r[c] = _mm512_mul_ps(r[c], inverse);
        d[c] = _mm512_mul_ps(d[c], inverse);
    }
    // Translation 2 (rw d − dw r + r × d).
    const __m512 two = _mm512_set1_ps(2.0f);
    const __m512 t[3] = {
        _mm512_mul_ps(
            two, _mm512_fmadd_ps(
                     r[3], d[0],
                     _mm512_fnmadd_ps(d[3], r[0],
                                      _mm512_fmsub_ps(r[1], d[2], _mm512_mul_ps(r[2], d[1]))))),
        _mm512_mul_ps(
            two, _mm512_fmadd_ps(
                     r[3], d[1],
                     _mm512_fnmadd_ps(d[3], r[1],
                                      _mm512_fmsub_ps(r[2], d[0], _mm512_mul_ps(r[0], d[2]))))),
        _mm512_mul_ps(
            two, _mm512_fmadd_ps(
                     r[3], d[2],
                     _mm512_fnmadd_ps(d[3], r[2],
                                      _mm512_fmsub_ps(r[0], d[1], _mm512_mul_ps(r[1], d[0]))))),
    };
    __m512 a[3], moved[3];
    loadPoints(positions, order, a);
    rotate(r, a, t, moved);
    storePoints(positionsOut, order, moved);
    if constexpr (kNormals) {
        loadPoints(normals, order, a);
        rotate(r, a, nullptr, moved);
        storePoints(normalsOut, order, moved);
    }
}

// The block loop both dual-quaternion kernels share: a block of 16 vertices is blended (by
// `blend`, which leaves vertex shuffles' order in the lanes) while the one before is moved: each
// is a long chain of dependent steps, which then overlap. The last vertices go through padded
// copies (weight 0 for the padding).
template <bool kNormals, class Blend>
[[gnu::always_inline]] inline void skinDualQuaternionBlocks(const SkinArrays& mesh,
                                                            const Blend& blend,
                                                            const PointShuffles& shuffles,
                                                            float* positionsOut,
                                                            float* normalsOut) {
    const auto [count, positions, normals, joints, weights] = mesh;
    const size_t blocks = count / 16;
    __m512 r[4], d[4], pendingR[4], pendingD[4];
    for (size_t b = 0; b < blocks; ++b) {
        blend(joints + 64 * b, weights + 64 * b, r, d);
        if (b > 0)
            moveByDualQuaternions<kNormals>(pendingR, pendingD, shuffles, positions + 48 * (b - 1),
                                            kNormals ? normals + 48 * (b - 1) : nullptr,
                                            positionsOut + 48 * (b - 1),
                                            kNormals ? normalsOut + 48 * (b - 1) : nullptr);
        for (int c = 0; c < 4; ++c) {
            pendingR[c] = r[c];
            pendingD[c] = d[c];
        }
    }
    if (blocks > 0)
        moveByDualQuaternions<kNormals>(pendingR, pendingD, shuffles, positions + 48 * (blocks - 1),
                                        kNormals ? normals + 48 * (blocks - 1) : nullptr,
                                        positionsOut + 48 * (blocks - 1),
                                        kNormals ? normalsOut + 48 * (blocks - 1) : nullptr);
    if (16 * blocks == count)
        return;
    TailBlock tail(mesh, 16 * blocks, kNormals);
    blend(tail.joints, tail.weights, r, d);
    moveByDualQuaternions<kNormals>(r, d, shuffles, tail.positions, tail.normals, tail.positionsOut,
                                    tail.normalsOut);
    tail.put(positionsOut, normalsOut);
}

template <bool kNormals>
void skinDualQuaternionManyJoints(const SkinArrays& mesh, const PaddedDualQuaternion* pairs,
                                  size_t jointCount, float* positionsOut, float* normalsOut) {
    struct Blend {
        const PaddedDualQuaternion* pairs;
        size_t jointCount;
        [[gnu::always_inline]] inline void operator()(const std::uint16_t* joints,
                                                      const float* weights, __m512 (&r)[4],
                                                      __m512 (&d)[4]) const {
            blendDualQuaternions(pairs, jointCount, joints, weights, r, d);
        }
    };
    skinDualQuaternionBlocks<kNormals>(mesh, Blend{pairs, jointCount}, kTransposedPoints,
                                       positionsOut, normalsOut);
}

// Sixteen vertices' blended dual quaternions, unnormalised, vertex kInfluenceOrder[l] in lane l.
[[gnu::always_inline]] inline void blendFewDualQuaternions(const TransposedDualQuaternions& table,
                                                           const std::uint16_t* joints,
                                                           const float* weights, __m512 (&r)[4],
                                                           __m512 (&d)[4]) {
    __m512i index[4];
    __m512 w[4];
    loadInfluences(joints, weights, index, w);
    // Blend along the shorter arc: a joint on the far side of the first joint counts negated.
    const __m512i farSide = _mm512_permutex2var_epi32(_mm512_load_si512(table.farSide), index[0],
                                                      _mm512_load_si512(table.farSide + 16));
    for (int k = 1; k < 4; ++k) {
        const __mmask16 far =
            _mm512_test_epi32_mask(_mm512_srlv_epi32(farSide, index[k]), _mm512_set1_epi32(1));
        w[k] = _mm512_mask_sub_ps(w[k], far, _mm512_setzero_ps(), w[k]);
    }
    __m512 q[8];
    for (int c = 0; c < 8; ++c) {
        const __m512 low = _mm512_load_ps(table.values[c]),
                     high = _mm512_load_ps(table.values[c] + 16);
        q[c] = _mm512_add_ps(
            _mm512_fmadd_ps(w[1], _mm512_permutex2var_ps(low, index[1], high),
                            _mm512_mul_ps(w[0], _mm512_permutex2var_ps(low, index[0], high))),
            _mm512_fmadd_ps(w[3], _mm512_permutex2var_ps(low, index[3], high),
                            _mm512_mul_ps(w[2], _mm512_permutex2var_ps(low, index[2], high))));
    }
    for (int c = 0; c < 4; ++c) {
        r[c] = q[c];
        d[c] = q[4 + c];
    }
}

template <bool kNormals>
void skinDualQuaternionFewJoints(const SkinArrays& mesh, const TransposedDualQuaternions& table,
                                 float* positionsOut, float* normalsOut) {
    struct Blend {
        const TransposedDualQuaternions& table;
        [[gnu::always_inline]] inline void operator()(const std::uint16_t* joints,
                                                      const float* weights, __m512 (&r)[4],
                                                      __m512 (&d)[4]) const {
            blendFewDualQuaternions(table, joints, weights, r, d);
        }
    };
    skinDualQuaternionBlocks<kNormals>(mesh, Blend{table}, kInfluencePoints, positionsOut,
                                       normalsOut);
}

}  // namespace

void skinDualQuaternionAvx512(const SkinArrays& mesh, const PaddedDualQuaternion* pairs,
                              size_t jointCount, float* positionsOut, float* normalsOut) {
    if (normalsOut)
        skinDualQuaternionManyJoints<true>(mesh, pairs, jointCount, positionsOut, normalsOut);
    else
        skinDualQuaternionManyJoints<false>(mesh, pairs, jointCount, positionsOut, nullptr);
}

void skinDualQuaternionAvx512FewJoints(const SkinArrays& mesh,
                                       const TransposedDualQuaternions& table, float* positionsOut,
                                       float* normalsOut) {
    if (normalsOut)
        skinDualQuaternionFewJoints<true>(mesh, table, positionsOut, normalsOut);
    else
        skinDualQuaternionFewJoints<false>(mesh, table, positionsOut, nullptr);
}

}  // namespace inkrig::rig::kernels
