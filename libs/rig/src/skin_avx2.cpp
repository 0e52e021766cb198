// Skinning with AVX2 and FMA. This file is compiled with -mavx2 -mfma: see skin_kernels.h for
// what it may include.

#include "skin_kernels.h"

#include <immintrin.h>

namespace inkrig::rig::kernels {
namespace {

// x, y and z of a register to three floats, with no trip through the stack.
inline void store3(float* out, __m128 value) {
    _mm_storel_pi(reinterpret_cast<__m64*>(out), value);
    _mm_store_ss(out + 2, _mm_movehl_ps(value, value));
}

// Vertex v moved by the blended matrix with columns c0 … c3 (x, y, z, 0 each); its normal
// turned by the linear part and renormalised.
inline void transformVertex(__m128 c0, __m128 c1, __m128 c2, __m128 c3, const SkinArrays& mesh,
                            size_t v, float* positionsOut, float* normalsOut) {
    const float* p = mesh.positions + 3 * v;
    const __m128 r = _mm_fmadd_ps(
        c0, _mm_broadcast_ss(p),
        _mm_fmadd_ps(c1, _mm_broadcast_ss(p + 1), _mm_fmadd_ps(c2, _mm_broadcast_ss(p + 2), c3)));
    store3(positionsOut + 3 * v, r);
    if (normalsOut) {
        const float* n = mesh.normals + 3 * v;
        const __m128 m = _mm_fmadd_ps(
            c0, _mm_broadcast_ss(n),
            _mm_fmadd_ps(c1, _mm_broadcast_ss(n + 1), _mm_mul_ps(c2, _mm_broadcast_ss(n + 2))));
        const __m128 length = _mm_sqrt_ps(_mm_dp_ps(m, m, 0x7f));
        store3(normalsOut + 3 * v, _mm_div_ps(m, _mm_max_ps(length, _mm_set1_ps(1e-20f))));
    }
}

// Linear blend skinning with AVX2: columns 0|1 and 2|3 of the blended matrix each fill one
// 8-float register, so blending one influence is two fused multiply-adds.
}  // namespace

void skinLinearAvx2(const SkinArrays& mesh, const PaddedMatrix* table, float* positionsOut,
                    float* normalsOut) {
    const float* columns = table->values;
    const size_t count = mesh.count;
    for (size_t v = 0; v < count; ++v) {
        const std::uint16_t* j = mesh.joints + kInfluences * v;
        const float* w = mesh.weights + kInfluences * v;
        __m256 w0 = _mm256_set1_ps(w[0]);
        __m256 c01 = _mm256_mul_ps(w0, _mm256_loadu_ps(columns + 16 * j[0]));
        __m256 c23 = _mm256_mul_ps(w0, _mm256_loadu_ps(columns + 16 * j[0] + 8));
        // Unused slots have weight 0 and joint 0: blending them is cheaper than a branch.
        for (int k = 1; k < kInfluences; ++k) {
            const __m256 wk = _mm256_set1_ps(w[k]);
            c01 = _mm256_fmadd_ps(wk, _mm256_loadu_ps(columns + 16 * j[k]), c01);
            c23 = _mm256_fmadd_ps(wk, _mm256_loadu_ps(columns + 16 * j[k] + 8), c23);
        }
        transformVertex(_mm256_castps256_ps128(c01), _mm256_extractf128_ps(c01, 1),
                        _mm256_castps256_ps128(c23), _mm256_extractf128_ps(c23, 1), mesh, v,
                        positionsOut, normalsOut);
    }
}

namespace {

// Eight points (24 floats, x y z each) turned by the unit quaternions r (x, y, z, w: one
// register per component) and moved by t: v + 2 r × (r × v + rw v) + t.
inline void applyDualQuaternions(const float* source, float* target, const __m256 (&r)[4],
                                 const __m256 (&t)[3]) {
    const __m256i every3 = _mm256_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21);
    const __m256 ax = _mm256_i32gather_ps(source, every3, 4);
    const __m256 ay = _mm256_i32gather_ps(source + 1, every3, 4);
    const __m256 az = _mm256_i32gather_ps(source + 2, every3, 4);
    const __m256 cx = _mm256_fmadd_ps(r[3], ax, _mm256_fmsub_ps(r[1], az, _mm256_mul_ps(r[2], ay)));
    const __m256 cy = _mm256_fmadd_ps(r[3], ay, _mm256_fmsub_ps(r[2], ax, _mm256_mul_ps(r[0], az)));
    const __m256 cz = _mm256_fmadd_ps(r[3], az, _mm256_fmsub_ps(r[0], ay, _mm256_mul_ps(r[1], ax)));
    const __m256 two = _mm256_set1_ps(2.0f);
    alignas(32) float lanes[3][8];
    _mm256_store_ps(
        lanes[0],
        _mm256_add_ps(_mm256_fmadd_ps(two, _mm256_fmsub_ps(r[1], cz, _mm256_mul_ps(r[2], cy)), ax),
                      t[0]));
    _mm256_store_ps(
        lanes[1],
        _mm256_add_ps(_mm256_fmadd_ps(two, _mm256_fmsub_ps(r[2], cx, _mm256_mul_ps(r[0], cz)), ay),
                      t[1]));
    _mm256_store_ps(
        lanes[2],
        _mm256_add_ps(_mm256_fmadd_ps(two, _mm256_fmsub_ps(r[0], cy, _mm256_mul_ps(r[1], cx)), az),
                      t[2]));
    for (int i = 0; i < 8; ++i) {
        target[3 * i] = lanes[0][i];
        target[3 * i + 1] = lanes[1][i];
        target[3 * i + 2] = lanes[2][i];
    }
}

}  // namespace

// Dual-quaternion blending with AVX2: a joint's real and dual parts fill one register.
// The sign of each blended joint follows the first, so all take the shorter arc. Blending and
// applying are two passes over the vertices: each pass is a short chain of dependent
// instructions, so the processor overlaps many vertices (one pass would stall on latency).
void skinDualQuaternionAvx2(const SkinArrays& mesh, const float* quaternions, float* blended,
                            float* positionsOut, float* normalsOut) {
    const size_t count = mesh.count;
    const float* positions = mesh.positions;
    const float* normals = mesh.normals;
    const __m128 signBit = _mm_set_ss(-0.0f);
    for (size_t v = 0; v < count; ++v) {
        const std::uint16_t* j = mesh.joints + kInfluences * v;
        const float* w = mesh.weights + kInfluences * v;
        const __m256 first = _mm256_loadu_ps(quaternions + 8 * j[0]);
        const __m128 firstReal = _mm256_castps256_ps128(first);
        __m256 blend = _mm256_mul_ps(_mm256_set1_ps(w[0]), first);
        for (int k = 1; k < kInfluences; ++k) {
            const __m256 dq = _mm256_loadu_ps(quaternions + 8 * j[k]);
            // The weight takes the sign of the dot product, without a branch (the signs are
            // as good as random to the predictor).
            // (a horizontal sum: dpps is slow on some processors)
            const __m128 products = _mm_mul_ps(firstReal, _mm256_castps256_ps128(dq));
            const __m128 pairs = _mm_add_ps(products, _mm_movehdup_ps(products));
            const __m128 dot = _mm_add_ss(pairs, _mm_movehl_ps(pairs, pairs));
            const __m128 weight = _mm_xor_ps(_mm_set_ss(w[k]), _mm_and_ps(dot, signBit));
            blend = _mm256_fmadd_ps(_mm256_broadcastss_ps(weight), dq, blend);
        }
        _mm256_storeu_ps(blended + 8 * v, blend);
    }
    // Applying, eight vertices at a time: the eight blended dual quaternions are transposed so
    // that each register holds one component of all eight.
    const size_t batches = count / 8;
    for (size_t b = 0; b < batches; ++b) {
        const float* q = blended + 64 * b;
        __m256 row[8];
        for (int i = 0; i < 8; ++i)
            row[i] = _mm256_loadu_ps(q + 8 * i);
        // 8×8 transpose: column c of the rows is component c of the eight vertices.
        const __m256 t0 = _mm256_unpacklo_ps(row[0], row[1]),
                     t1 = _mm256_unpackhi_ps(row[0], row[1]);
        const __m256 t2 = _mm256_unpacklo_ps(row[2], row[3]),
                     t3 = _mm256_unpackhi_ps(row[2], row[3]);
        const __m256 t4 = _mm256_unpacklo_ps(row[4], row[5]),
                     t5 = _mm256_unpackhi_ps(row[4], row[5]);
        const __m256 t6 = _mm256_unpacklo_ps(row[6], row[7]),
                     t7 = _mm256_unpackhi_ps(row[6], row[7]);
        const __m256 u0 = _mm256_shuffle_ps(t0, t2, 0x44), u1 = _mm256_shuffle_ps(t0, t2, 0xee);
        const __m256 u2 = _mm256_shuffle_ps(t1, t3, 0x44), u3 = _mm256_shuffle_ps(t1, t3, 0xee);
        const __m256 u4 = _mm256_shuffle_ps(t4, t6, 0x44), u5 = _mm256_shuffle_ps(t4, t6, 0xee);
        const __m256 u6 = _mm256_shuffle_ps(t5, t7, 0x44), u7 = _mm256_shuffle_ps(t5, t7, 0xee);
        __m256 c[8];
        c[0] = _mm256_permute2f128_ps(u0, u4, 0x20);
        c[1] = _mm256_permute2f128_ps(u1, u5, 0x20);
        c[2] = _mm256_permute2f128_ps(u2, u6, 0x20);
        c[3] = _mm256_permute2f128_ps(u3, u7, 0x20);
        c[4] = _mm256_permute2f128_ps(u0, u4, 0x31);
        c[5] = _mm256_permute2f128_ps(u1, u5, 0x31);
        c[6] = _mm256_permute2f128_ps(u2, u6, 0x31);
        c[7] = _mm256_permute2f128_ps(u3, u7, 0x31);
        // Normalise by the real part's length (exact square root: skinning must not drift).
        __m256 norm2 = _mm256_mul_ps(c[0], c[0]);
        for (int k = 1; k < 4; ++k)
            norm2 = _mm256_fmadd_ps(c[k], c[k], norm2);
        const __m256 safe = _mm256_cmp_ps(norm2, _mm256_set1_ps(1e-24f), _CMP_GT_OQ);
        const __m256 inverse = _mm256_blendv_ps(
            _mm256_set1_ps(1.0f), _mm256_div_ps(_mm256_set1_ps(1.0f), _mm256_sqrt_ps(norm2)), safe);
        for (int k = 0; k < 8; ++k)
            c[k] = _mm256_mul_ps(c[k], inverse);
        const __m256 r[4] = {c[0], c[1], c[2], c[3]};
        // Translation 2 (rw d − dw r + r × d).
        const __m256 two = _mm256_set1_ps(2.0f);
        const __m256 t[3] = {
            _mm256_mul_ps(
                two, _mm256_fmadd_ps(
                         c[3], c[4],
                         _mm256_fnmadd_ps(c[7], c[0],
                                          _mm256_fmsub_ps(c[1], c[6], _mm256_mul_ps(c[2], c[5]))))),
            _mm256_mul_ps(
                two, _mm256_fmadd_ps(
                         c[3], c[5],
                         _mm256_fnmadd_ps(c[7], c[1],
                                          _mm256_fmsub_ps(c[2], c[4], _mm256_mul_ps(c[0], c[6]))))),
            _mm256_mul_ps(
                two, _mm256_fmadd_ps(
                         c[3], c[6],
                         _mm256_fnmadd_ps(c[7], c[2],
                                          _mm256_fmsub_ps(c[0], c[5], _mm256_mul_ps(c[1], c[4]))))),
        };
        applyDualQuaternions(positions + 24 * b, positionsOut + 24 * b, r, t);
        if (normalsOut) {
            const __m256 zero[3] = {_mm256_setzero_ps(), _mm256_setzero_ps(), _mm256_setzero_ps()};
            applyDualQuaternions(normals + 24 * b, normalsOut + 24 * b, r, zero);
        }
    }
    for (size_t v = 8 * batches; v < count; ++v) {
        const float* q = blended + 8 * v;
        const float norm2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
        const float inverse =
            norm2 > 1e-24f ? 1.0f / _mm_cvtss_f32(_mm_sqrt_ss(_mm_set_ss(norm2))) : 1.0f;
        const float rx = q[0] * inverse, ry = q[1] * inverse, rz = q[2] * inverse,
                    rw = q[3] * inverse;
        const float dx = q[4] * inverse, dy = q[5] * inverse, dz = q[6] * inverse,
                    dw = q[7] * inverse;
        const float tx = 2.0f * (rw * dx - dw * rx + ry * dz - rz * dy);
        const float ty = 2.0f * (rw * dy - dw * ry + rz * dx - rx * dz);
        const float tz = 2.0f * (rw * dz - dw * rz + rx * dy - ry * dx);
        auto rotate = [&](const float* a, float* out, float ox, float oy, float oz) {
            const float cx = ry * a[2] - rz * a[1] + rw * a[0];
            const float cy = rz * a[0] - rx * a[2] + rw * a[1];
            const float cz = rx * a[1] - ry * a[0] + rw * a[2];
            out[0] = a[0] + 2.0f * (ry * cz - rz * cy) + ox;
            out[1] = a[1] + 2.0f * (rz * cx - rx * cz) + oy;
            out[2] = a[2] + 2.0f * (rx * cy - ry * cx) + oz;
        };
        rotate(positions + 3 * v, positionsOut + 3 * v, tx, ty, tz);
        if (normalsOut)
            rotate(normals + 3 * v, normalsOut + 3 * v, 0.0f, 0.0f, 0.0f);
    }
}

}  // namespace inkrig::rig::kernels
