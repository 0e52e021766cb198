#include "inkrig/rig/skin_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <Eigen/Geometry>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define INKRIG_SKIN_AVX2 1
#endif

namespace inkrig::rig {
namespace {

#if INKRIG_SKIN_AVX2
// One joint's matrix as the vector kernels load it: 16 floats, on a cache line of their own.
struct alignas(64) PaddedMatrix {
    float values[16];
};

// Each matrix as four padded columns (x y z 0): the AVX2 kernel's layout.
std::vector<PaddedMatrix> paddedColumns(std::span<const SkinMatrix> matrices) {
    std::vector<PaddedMatrix> columns(matrices.size(), PaddedMatrix{});
    for (size_t i = 0; i < matrices.size(); ++i)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r)
                columns[i].values[4 * c + r] = matrices[i](r, c);
    return columns;
}

// Each matrix as three padded rows (x y z t), then four zeros: the AVX-512 kernel's layout.
std::vector<PaddedMatrix> paddedRows(std::span<const SkinMatrix> matrices) {
    std::vector<PaddedMatrix> rows(matrices.size(), PaddedMatrix{});
    for (size_t i = 0; i < matrices.size(); ++i)
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c)
                rows[i].values[4 * r + c] = matrices[i](r, c);
    return rows;
}

bool hasAvx2() {
    static const bool supported = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return supported;
}

bool hasAvx512() {
    static const bool supported = hasAvx2() && __builtin_cpu_supports("avx512f") &&
                                  __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
    return supported;
}

// x, y and z of a register to three floats, with no trip through the stack.
__attribute__((target("avx2,fma"))) inline void store3(float* out, __m128 value) {
    _mm_storel_pi(reinterpret_cast<__m64*>(out), value);
    _mm_store_ss(out + 2, _mm_movehl_ps(value, value));
}

// Vertex v moved by the blended matrix with columns c0 … c3 (x, y, z, 0 each); its normal
// turned by the linear part and renormalised.
__attribute__((target("avx2,fma"))) inline void transformVertex(__m128 c0, __m128 c1, __m128 c2,
                                                                __m128 c3, const SkinningMesh& mesh,
                                                                size_t v, float* positionsOut,
                                                                float* normalsOut) {
    const float* p = mesh.positions.data() + 3 * v;
    const __m128 r = _mm_fmadd_ps(
        c0, _mm_broadcast_ss(p),
        _mm_fmadd_ps(c1, _mm_broadcast_ss(p + 1), _mm_fmadd_ps(c2, _mm_broadcast_ss(p + 2), c3)));
    store3(positionsOut + 3 * v, r);
    if (normalsOut) {
        const float* n = mesh.normals.data() + 3 * v;
        const __m128 m = _mm_fmadd_ps(
            c0, _mm_broadcast_ss(n),
            _mm_fmadd_ps(c1, _mm_broadcast_ss(n + 1), _mm_mul_ps(c2, _mm_broadcast_ss(n + 2))));
        const __m128 length = _mm_sqrt_ps(_mm_dp_ps(m, m, 0x7f));
        store3(normalsOut + 3 * v, _mm_div_ps(m, _mm_max_ps(length, _mm_set1_ps(1e-20f))));
    }
}

// Linear blend skinning with AVX2: columns 0|1 and 2|3 of the blended matrix each fill one
// 8-float register, so blending one influence is two fused multiply-adds.
__attribute__((target("avx2,fma"))) void skinLinearAvx2(const SkinningMesh& mesh,
                                                        const float* columns, float* positionsOut,
                                                        float* normalsOut) {
    const size_t count = mesh.vertexCount();
    for (size_t v = 0; v < count; ++v) {
        const auto& j = mesh.joints[v];
        const auto& w = mesh.weights[v];
        __m256 w0 = _mm256_set1_ps(w[0]);
        __m256 c01 = _mm256_mul_ps(w0, _mm256_loadu_ps(columns + 16 * j[0]));
        __m256 c23 = _mm256_mul_ps(w0, _mm256_loadu_ps(columns + 16 * j[0] + 8));
        // Unused slots have weight 0 and joint 0: blending them is cheaper than a branch.
        for (int k = 1; k < kMaxInfluences; ++k) {
            const __m256 wk = _mm256_set1_ps(w[k]);
            c01 = _mm256_fmadd_ps(wk, _mm256_loadu_ps(columns + 16 * j[k]), c01);
            c23 = _mm256_fmadd_ps(wk, _mm256_loadu_ps(columns + 16 * j[k] + 8), c23);
        }
        transformVertex(_mm256_castps256_ps128(c01), _mm256_extractf128_ps(c01, 1),
                        _mm256_castps256_ps128(c23), _mm256_extractf128_ps(c23, 1), mesh, v,
                        positionsOut, normalsOut);
    }
}

// Eight points (24 floats, x y z each) turned by the unit quaternions r (x, y, z, w: one
// register per component) and moved by t: v + 2 r × (r × v + rw v) + t.
__attribute__((target("avx2,fma"))) inline void applyDualQuaternions(const float* source,
                                                                     float* target,
                                                                     const __m256 (&r)[4],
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

// Dual-quaternion blending with AVX2: a joint's real and dual parts fill one register.
// The sign of each blended joint follows the first, so all take the shorter arc. Blending and
// applying are two passes over the vertices: each pass is a short chain of dependent
// instructions, so the processor overlaps many vertices (one pass would stall on latency).
__attribute__((target("avx2,fma"))) void skinDualQuaternionAvx2(const SkinningMesh& mesh,
                                                                const float* quaternions,
                                                                float* positionsOut,
                                                                float* normalsOut) {
    const size_t count = mesh.vertexCount();
    const float* positions = mesh.positions.data();
    const float* normals = mesh.normals.data();
    // Reused between calls: a fresh 32-byte-per-vertex buffer each frame costs page faults.
    thread_local std::vector<float> blended;
    if (blended.size() < 8 * count)
        blended.resize(8 * count);
    const __m128 signBit = _mm_set_ss(-0.0f);
    for (size_t v = 0; v < count; ++v) {
        const auto& j = mesh.joints[v];
        const auto& w = mesh.weights[v];
        const __m256 first = _mm256_loadu_ps(quaternions + 8 * j[0]);
        const __m128 firstReal = _mm256_castps256_ps128(first);
        __m256 blend = _mm256_mul_ps(_mm256_set1_ps(w[0]), first);
        for (int k = 1; k < kMaxInfluences; ++k) {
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
        _mm256_storeu_ps(blended.data() + 8 * v, blend);
    }
    // Applying, eight vertices at a time: the eight blended dual quaternions are transposed so
    // that each register holds one component of all eight.
    const size_t batches = count / 8;
    for (size_t b = 0; b < batches; ++b) {
        const float* q = blended.data() + 64 * b;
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
        const float* q = blended.data() + 8 * v;
        const float norm2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
        const float inverse = norm2 > 1e-24f ? 1.0f / std::sqrt(norm2) : 1.0f;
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

// ---- AVX-512 kernels ----------------------------------------------------------------------
//
// With at most kFewJoints joints the whole joint table lives in registers and sixteen vertices
// are skinned at once, one per lane (skin…FewJoints). With more, each vertex's blended matrix or
// dual quaternion is one register, loaded joint by joint (skin…ManyJoints); the dual-quaternion
// one needs a table per joint pair, so it runs only on meshes large next to that table (the
// AVX2 kernel takes the others). Either way the kernels never read or write past the mesh's
// arrays: the last vertices go through padded copies.
//
// (GCC 12's own avx512fintrin.h trips -Wmaybe-uninitialized in some intrinsics.)
#pragma GCC diagnostic push
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#define INKRIG_AVX512 __attribute__((target("avx512f,avx2,fma,bmi,bmi2")))
#define INKRIG_AVX512_INLINE \
    __attribute__((target("avx512f,avx2,fma,bmi,bmi2"), always_inline)) inline

// The four 64-bit-packed joint indices of a vertex.
inline std::uint64_t jointsOf(const std::uint16_t* joints) {
    std::uint64_t packed;
    std::memcpy(&packed, joints, sizeof packed);
    return packed;
}

// The padded rows of influence k's joint, the joints packed as by jointsOf().
INKRIG_AVX512_INLINE __m512 jointRows(const PaddedMatrix* table, std::uint64_t joints, int k) {
    return _mm512_load_ps(table[(joints >> (16 * k)) & 0xffff].values);
}

// Row sums of four vertices' products, each register a vertex: row r of every vertex lands in
// 128-bit lane r, vertex i in its element i (so lane 0 holds x0 x1 x2 x3, and so on).
INKRIG_AVX512_INLINE __m512 rowSums(const __m512 (&q)[4]) {
    const __m512 a01 =
        _mm512_add_ps(_mm512_unpacklo_ps(q[0], q[1]), _mm512_unpackhi_ps(q[0], q[1]));
    const __m512 a23 =
        _mm512_add_ps(_mm512_unpacklo_ps(q[2], q[3]), _mm512_unpackhi_ps(q[2], q[3]));
    return _mm512_add_ps(_mm512_shuffle_ps(a01, a23, 0x44), _mm512_shuffle_ps(a01, a23, 0xee));
}

// 4×4 transposes within the 128-bit lanes of a[0..3]: element i of lane l of b[k] is element k of
// lane l of a[i].
INKRIG_AVX512_INLINE void transposeLanes(const __m512 (&a)[4], __m512 (&b)[4]) {
    const __m512 t0 = _mm512_unpacklo_ps(a[0], a[1]), t1 = _mm512_unpackhi_ps(a[0], a[1]);
    const __m512 t2 = _mm512_unpacklo_ps(a[2], a[3]), t3 = _mm512_unpackhi_ps(a[2], a[3]);
    b[0] = _mm512_shuffle_ps(t0, t2, 0x44);
    b[1] = _mm512_shuffle_ps(t0, t2, 0xee);
    b[2] = _mm512_shuffle_ps(t1, t3, 0x44);
    b[3] = _mm512_shuffle_ps(t1, t3, 0xee);
}

// Rows in lanes to x y z per vertex: element 3i + r is element 4r + i.
INKRIG_AVX512_INLINE __m512i lanesToPoints() {
    return _mm512_setr_epi32(0, 4, 8, 1, 5, 9, 2, 6, 10, 3, 7, 11, 0, 0, 0, 0);
}

// Index vectors for moving 16 points (48 floats, x y z each) into and out of one register per
// coordinate, with point laneVertex[l] in lane l.
struct PointShuffles {
    alignas(64) std::int32_t gatherLow[3][16];   // from floats 0-31 (two registers)
    alignas(64) std::int32_t gatherHigh[3][16];  // from floats 32-47
    std::uint16_t gatherHighMask[3];
    alignas(64) std::int32_t scatterXY[3][16];  // output register k from the x and y registers
    alignas(64) std::int32_t scatterZ[3][16];   // and from the z register
    std::uint16_t scatterZMask[3];
};

constexpr PointShuffles makePointShuffles(const int (&laneVertex)[16]) {
    PointShuffles s{};
    int laneOf[16] = {};
    for (int l = 0; l < 16; ++l)
        laneOf[laneVertex[l]] = l;
    for (int c = 0; c < 3; ++c) {
        s.gatherHighMask[c] = 0;
        for (int l = 0; l < 16; ++l) {
            const int f = 3 * laneVertex[l] + c;
            s.gatherLow[c][l] = f < 32 ? f : 0;
            s.gatherHigh[c][l] = f < 32 ? 0 : f - 32;
            if (f >= 32)
                s.gatherHighMask[c] = static_cast<std::uint16_t>(s.gatherHighMask[c] | (1u << l));
        }
    }
    for (int k = 0; k < 3; ++k) {
        s.scatterZMask[k] = 0;
        for (int e = 0; e < 16; ++e) {
            const int f = 16 * k + e, v = f / 3, c = f % 3, l = laneOf[v];
            s.scatterXY[k][e] = c == 2 ? 0 : l + 16 * c;
            s.scatterZ[k][e] = c == 2 ? l : 0;
            if (c == 2)
                s.scatterZMask[k] = static_cast<std::uint16_t>(s.scatterZMask[k] | (1u << e));
        }
    }
    return s;
}

// Points in order, and in the order the dual-quaternion blend's transpose leaves them.
constexpr int kInOrder[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
constexpr int kTransposed[16] = {0, 2, 4, 6, 1, 3, 5, 7, 8, 10, 12, 14, 9, 11, 13, 15};
constexpr PointShuffles kInOrderPoints = makePointShuffles(kInOrder);
constexpr PointShuffles kTransposedPoints = makePointShuffles(kTransposed);

// 16 points to x, y and z registers.
INKRIG_AVX512_INLINE void loadPoints(const float* source, const PointShuffles& shuffles,
                                     __m512 (&a)[3]) {
    const __m512 p0 = _mm512_loadu_ps(source), p1 = _mm512_loadu_ps(source + 16),
                 p2 = _mm512_loadu_ps(source + 32);
    for (int c = 0; c < 3; ++c) {
        const __m512 low = _mm512_permutex2var_ps(p0, _mm512_load_si512(shuffles.gatherLow[c]), p1);
        a[c] = _mm512_mask_permutexvar_ps(low, shuffles.gatherHighMask[c],
                                          _mm512_load_si512(shuffles.gatherHigh[c]), p2);
    }
}

// x, y and z registers to 16 points.
INKRIG_AVX512_INLINE void storePoints(float* target, const PointShuffles& shuffles,
                                      const __m512 (&a)[3]) {
    for (int k = 0; k < 3; ++k) {
        const __m512 xy =
            _mm512_permutex2var_ps(a[0], _mm512_load_si512(shuffles.scatterXY[k]), a[1]);
        _mm512_storeu_ps(target + 16 * k,
                         _mm512_mask_permutexvar_ps(xy, shuffles.scatterZMask[k],
                                                    _mm512_load_si512(shuffles.scatterZ[k]), a[2]));
    }
}

// Four vertices by linear blend skinning: the moved points as rowSums() leaves them and, when
// kNormals, the turned (not yet normalised) normals likewise. Reads 4 floats at each vertex's
// position and normal, so the fourth vertex must not be the array's last.
template <bool kNormals>
INKRIG_AVX512_INLINE void skinLinearFour(const PaddedMatrix* table, const std::uint16_t* joints,
                                         const float* weights, const float* positions,
                                         const float* normals, __m512& moved, __m512& turned) {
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
INKRIG_AVX512_INLINE void skinLinearSixteen(const PaddedMatrix* table, const std::uint16_t* joints,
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

// Sixteen turned normals, as skinLinearSixteen() leaves them, normalised: 48 floats.
INKRIG_AVX512_INLINE void storeNormals(const __m512 (&n)[4], float* normalsOut) {
    // The four groups' x lanes to one register, and so for y and z: all 16 lanes busy.
    const __m512 t01 = _mm512_shuffle_f32x4(n[0], n[1], 0x44),
                 t23 = _mm512_shuffle_f32x4(n[2], n[3], 0x44);
    const __m512 z01 = _mm512_shuffle_f32x4(n[0], n[1], 0xaa),
                 z23 = _mm512_shuffle_f32x4(n[2], n[3], 0xaa);
    __m512 a[3] = {_mm512_shuffle_f32x4(t01, t23, 0x88), _mm512_shuffle_f32x4(t01, t23, 0xdd),
                   _mm512_shuffle_f32x4(z01, z23, 0x88)};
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
    storePoints(normalsOut, kInOrderPoints, a);
}

template <bool kNormals>
INKRIG_AVX512 void skinLinearManyJoints(const SkinningMesh& mesh, const PaddedMatrix* table,
                                        float* positionsOut, float* normalsOut) {
    const size_t count = mesh.vertexCount();
    if (count == 0)
        return;
    const auto* joints = reinterpret_cast<const std::uint16_t*>(mesh.joints.data());
    const auto* weights = reinterpret_cast<const float*>(mesh.weights.data());
    const float* positions = mesh.positions.data();
    const float* normals = mesh.normals.data();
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
    // The last 1 to 16 vertices, through padded copies (weight 0 for the padding).
    const size_t first = 16 * blocks, rest = count - first;
    alignas(64) std::uint16_t tailJoints[64] = {};
    alignas(64) float tailWeights[64] = {}, tailPositions[52] = {}, tailNormals[52] = {};
    alignas(64) float outPositions[48], outNormals[48];
    std::memcpy(tailJoints, joints + 4 * first, rest * 4 * sizeof(std::uint16_t));
    std::memcpy(tailWeights, weights + 4 * first, rest * 4 * sizeof(float));
    std::memcpy(tailPositions, positions + 3 * first, rest * 3 * sizeof(float));
    if constexpr (kNormals)
        std::memcpy(tailNormals, normals + 3 * first, rest * 3 * sizeof(float));
    skinLinearSixteen<kNormals>(table, tailJoints, tailWeights, tailPositions, tailNormals,
                                outPositions, turned);
    std::memcpy(positionsOut + 3 * first, outPositions, rest * 3 * sizeof(float));
    if constexpr (kNormals) {
        storeNormals(turned, outNormals);
        std::memcpy(normalsOut + 3 * first, outNormals, rest * 3 * sizeof(float));
    }
}

// ---- At most 32 joints ----------------------------------------------------------------------
//
// With few joints, each of the 12 matrix elements of every joint fits one pair of registers,
// and a two-table permute fetches that element for the influences of 16 vertices at once:
// sixteen vertices are skinned in SoA registers with no per-vertex matrix loads at all.

constexpr size_t kFewJoints = 32;

// Element e (row-major, 3×4) of joint j at values[e][j]; zeros past the last joint.
struct alignas(64) TransposedMatrices {
    float values[12][kFewJoints];
};

TransposedMatrices transposedMatrices(std::span<const SkinMatrix> matrices) {
    TransposedMatrices t{};
    for (size_t j = 0; j < matrices.size(); ++j)
        for (int e = 0; e < 12; ++e)
            t.values[e][j] = matrices[j](e / 4, e % 4);
    return t;
}

// Lane l of the SoA registers holds vertex kInfluenceOrder[l] of the 16: the order a 4×4
// transpose within 128-bit lanes leaves four 4-vertex registers in.
constexpr int kInfluenceOrder[16] = {0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15};
constexpr PointShuffles kInfluencePoints = makePointShuffles(kInfluenceOrder);

// Sixteen vertices by linear blend skinning with the joints' matrices in `table`: reads and
// writes exactly the sixteen vertices' data.
template <bool kNormals>
INKRIG_AVX512_INLINE void skinLinearFewSixteen(const TransposedMatrices& table,
                                               const std::uint16_t* joints, const float* weights,
                                               const float* positions, const float* normals,
                                               float* positionsOut, float* normalsOut) {
    // Joint indices and weights of influence k in register k, one lane per vertex.
    __m512 loaded[4], w[4], joint[4];
    for (int a = 0; a < 4; ++a)
        loaded[a] = _mm512_castsi512_ps(_mm512_cvtepu16_epi32(
            _mm256_loadu_si256(reinterpret_cast<const __m256i*>(joints + 16 * a))));
    transposeLanes(loaded, joint);
    for (int a = 0; a < 4; ++a)
        loaded[a] = _mm512_loadu_ps(weights + 16 * a);
    transposeLanes(loaded, w);
    __m512i index[4];
    for (int k = 0; k < 4; ++k)
        index[k] = _mm512_castps_si512(joint[k]);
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
        const __m512 length2 = _mm512_max_ps(
            _mm512_fmadd_ps(
                turned[0], turned[0],
                _mm512_fmadd_ps(turned[1], turned[1], _mm512_mul_ps(turned[2], turned[2]))),
            _mm512_set1_ps(1e-30f));
        // 1/√ to 14 bits, then one Newton step: to within a few units in the last place.
        const __m512 estimate = _mm512_rsqrt14_ps(length2);
        const __m512 inverse = _mm512_mul_ps(
            estimate, _mm512_fnmadd_ps(_mm512_mul_ps(_mm512_set1_ps(0.5f), length2),
                                       _mm512_mul_ps(estimate, estimate), _mm512_set1_ps(1.5f)));
        for (int c = 0; c < 3; ++c)
            turned[c] = _mm512_mul_ps(turned[c], inverse);
        storePoints(normalsOut, kInfluencePoints, turned);
    }
}

template <bool kNormals>
INKRIG_AVX512 void skinLinearFewJoints(const SkinningMesh& mesh, const TransposedMatrices& table,
                                       float* positionsOut, float* normalsOut) {
    const size_t count = mesh.vertexCount();
    const auto* joints = reinterpret_cast<const std::uint16_t*>(mesh.joints.data());
    const auto* weights = reinterpret_cast<const float*>(mesh.weights.data());
    const float* positions = mesh.positions.data();
    const float* normals = mesh.normals.data();
    const size_t blocks = count / 16;
    for (size_t b = 0; b < blocks; ++b)
        skinLinearFewSixteen<kNormals>(table, joints + 64 * b, weights + 64 * b, positions + 48 * b,
                                       kNormals ? normals + 48 * b : nullptr, positionsOut + 48 * b,
                                       kNormals ? normalsOut + 48 * b : nullptr);
    const size_t first = 16 * blocks, rest = count - first;
    if (rest == 0)
        return;
    // The last vertices through padded copies (weight 0 for the padding).
    alignas(64) std::uint16_t tailJoints[64] = {};
    alignas(64) float tailWeights[64] = {}, tailPositions[48] = {}, tailNormals[48] = {};
    alignas(64) float outPositions[48], outNormals[48];
    std::memcpy(tailJoints, joints + 4 * first, rest * 4 * sizeof(std::uint16_t));
    std::memcpy(tailWeights, weights + 4 * first, rest * 4 * sizeof(float));
    std::memcpy(tailPositions, positions + 3 * first, rest * 3 * sizeof(float));
    if constexpr (kNormals)
        std::memcpy(tailNormals, normals + 3 * first, rest * 3 * sizeof(float));
    skinLinearFewSixteen<kNormals>(table, tailJoints, tailWeights, tailPositions, tailNormals,
                                   outPositions, outNormals);
    std::memcpy(positionsOut + 3 * first, outPositions, rest * 3 * sizeof(float));
    if constexpr (kNormals)
        std::memcpy(normalsOut + 3 * first, outNormals, rest * 3 * sizeof(float));
}

// One joint's dual quaternion (real x y z w, dual x y z w), aligned to load as one register.
struct alignas(32) PaddedDualQuaternion {
    float values[8];
};

// Row j0 holds every joint's dual quaternion negated where its rotation is on the far side of
// joint j0's (a negative real-part dot product): blending a vertex whose first joint is j0 then
// takes the shorter arc with no per-vertex sign test.
void signedPairs(const std::vector<float>& quaternions, size_t joints,
                 std::vector<PaddedDualQuaternion>& pairs) {
    pairs.resize(joints * joints);
    for (size_t a = 0; a < joints; ++a) {
        const float* qa = quaternions.data() + 8 * a;
        for (size_t b = 0; b < joints; ++b) {
            const float* qb = quaternions.data() + 8 * b;
            const float dot = qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3];
            const float sign = dot < 0.0f ? -1.0f : 1.0f;
            for (int c = 0; c < 8; ++c)
                pairs[a * joints + b].values[c] = sign * qb[c];
        }
    }
}

// Influence k's dual quaternion from a row of the signed pair table.
INKRIG_AVX512_INLINE __m256 jointDualQuaternion(const PaddedDualQuaternion* row,
                                                std::uint64_t joints, int k) {
    return _mm256_load_ps(row[(joints >> (16 * k)) & 0xffff].values);
}

// a turned by the unit quaternion r, then moved by t: a + 2 r × (r × a + rw a) + t.
INKRIG_AVX512_INLINE void rotate(const __m512 (&r)[4], const __m512 (&a)[3], const __m512* t,
                                 __m512 (&out)[3]) {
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
INKRIG_AVX512_INLINE void blendDualQuaternions(const PaddedDualQuaternion* pairs, size_t jointCount,
                                               const std::uint16_t* joints, const float* weights,
                                               __m512 (&r)[4], __m512 (&d)[4]) {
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
INKRIG_AVX512_INLINE void moveByDualQuaternions(__m512 (&r)[4], __m512 (&d)[4],
                                                const PointShuffles& order, const float* positions,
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
INKRIG_AVX512_INLINE void skinDualQuaternionBlocks(const SkinningMesh& mesh, const Blend& blend,
                                                   const PointShuffles& shuffles,
                                                   float* positionsOut, float* normalsOut) {
    const size_t count = mesh.vertexCount();
    const auto* joints = reinterpret_cast<const std::uint16_t*>(mesh.joints.data());
    const auto* weights = reinterpret_cast<const float*>(mesh.weights.data());
    const float* positions = mesh.positions.data();
    const float* normals = mesh.normals.data();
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
    const size_t first = 16 * blocks, rest = count - first;
    if (rest == 0)
        return;
    alignas(64) std::uint16_t tailJoints[64] = {};
    alignas(64) float tailWeights[64] = {}, tailPositions[48] = {}, tailNormals[48] = {};
    alignas(64) float outPositions[48], outNormals[48];
    std::memcpy(tailJoints, joints + 4 * first, rest * 4 * sizeof(std::uint16_t));
    std::memcpy(tailWeights, weights + 4 * first, rest * 4 * sizeof(float));
    std::memcpy(tailPositions, positions + 3 * first, rest * 3 * sizeof(float));
    if constexpr (kNormals)
        std::memcpy(tailNormals, normals + 3 * first, rest * 3 * sizeof(float));
    blend(tailJoints, tailWeights, r, d);
    moveByDualQuaternions<kNormals>(r, d, shuffles, tailPositions, tailNormals, outPositions,
                                    outNormals);
    std::memcpy(positionsOut + 3 * first, outPositions, rest * 3 * sizeof(float));
    if constexpr (kNormals)
        std::memcpy(normalsOut + 3 * first, outNormals, rest * 3 * sizeof(float));
}

template <bool kNormals>
INKRIG_AVX512 void skinDualQuaternionManyJoints(const SkinningMesh& mesh,
                                                const PaddedDualQuaternion* pairs,
                                                size_t jointCount, float* positionsOut,
                                                float* normalsOut) {
    struct Blend {
        const PaddedDualQuaternion* pairs;
        size_t jointCount;
        INKRIG_AVX512_INLINE void operator()(const std::uint16_t* joints, const float* weights,
                                             __m512 (&r)[4], __m512 (&d)[4]) const {
            blendDualQuaternions(pairs, jointCount, joints, weights, r, d);
        }
    };
    skinDualQuaternionBlocks<kNormals>(mesh, Blend{pairs, jointCount}, kTransposedPoints,
                                       positionsOut, normalsOut);
}

// Dual-quaternion skinning with at most 32 joints, as skinLinearFewJoints(): the eight
// components of every joint's dual quaternion in a pair of registers each, and for every joint
// a bit per joint whose rotation is on its far side.
struct alignas(64) TransposedDualQuaternions {
    float values[8][kFewJoints];
    std::uint32_t farSide[kFewJoints];  // bit b of row a: dot(real a, real b) < 0
};

TransposedDualQuaternions transposedDualQuaternions(const std::vector<float>& quaternions,
                                                    size_t joints) {
    TransposedDualQuaternions t{};
    for (size_t a = 0; a < joints; ++a) {
        const float* qa = quaternions.data() + 8 * a;
        for (int c = 0; c < 8; ++c)
            t.values[c][a] = qa[c];
        for (size_t b = 0; b < joints; ++b) {
            const float* qb = quaternions.data() + 8 * b;
            if (qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3] < 0.0f)
                t.farSide[a] |= 1u << b;
        }
    }
    return t;
}

// Sixteen vertices' blended dual quaternions, unnormalised, vertex kInfluenceOrder[l] in lane l.
INKRIG_AVX512_INLINE void blendFewDualQuaternions(const TransposedDualQuaternions& table,
                                                  const std::uint16_t* joints, const float* weights,
                                                  __m512 (&r)[4], __m512 (&d)[4]) {
    __m512 loaded[4], w[4], joint[4];
    for (int a = 0; a < 4; ++a)
        loaded[a] = _mm512_castsi512_ps(_mm512_cvtepu16_epi32(
            _mm256_loadu_si256(reinterpret_cast<const __m256i*>(joints + 16 * a))));
    transposeLanes(loaded, joint);
    for (int a = 0; a < 4; ++a)
        loaded[a] = _mm512_loadu_ps(weights + 16 * a);
    transposeLanes(loaded, w);
    __m512i index[4];
    for (int k = 0; k < 4; ++k)
        index[k] = _mm512_castps_si512(joint[k]);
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
INKRIG_AVX512 void skinDualQuaternionFewJoints(const SkinningMesh& mesh,
                                               const TransposedDualQuaternions& table,
                                               float* positionsOut, float* normalsOut) {
    struct Blend {
        const TransposedDualQuaternions& table;
        INKRIG_AVX512_INLINE void operator()(const std::uint16_t* joints, const float* weights,
                                             __m512 (&r)[4], __m512 (&d)[4]) const {
            blendFewDualQuaternions(table, joints, weights, r, d);
        }
    };
    skinDualQuaternionBlocks<kNormals>(mesh, Blend{table}, kInfluencePoints, positionsOut,
                                       normalsOut);
}

#pragma GCC diagnostic pop
#endif

// Each joint's motion as a unit dual quaternion, 8 floats: real part r, dual part ½ t r.
std::vector<float> dualQuaternions(std::span<const SkinMatrix> matrices) {
    std::vector<float> result(matrices.size() * 8);
    for (size_t i = 0; i < matrices.size(); ++i) {
        const Eigen::Quaternionf r =
            Eigen::Quaternionf(Eigen::Matrix3f(matrices[i].leftCols<3>())).normalized();
        const Eigen::Vector3f t = matrices[i].col(3);
        const Eigen::Quaternionf d =
            Eigen::Quaternionf(0.0f, 0.5f * t.x(), 0.5f * t.y(), 0.5f * t.z()) * r;
        const float values[8] = {r.x(), r.y(), r.z(), r.w(), d.x(), d.y(), d.z(), d.w()};
        std::copy(values, values + 8, result.begin() + 8 * i);
    }
    return result;
}

void skinLinearGeneric(const SkinningMesh& mesh, std::span<const SkinMatrix> matrices,
                       float* positionsOut, float* normalsOut) {
    const size_t count = mesh.vertexCount();
    const float* positions = mesh.positions.data();
    const float* normals = mesh.normals.data();
    for (size_t v = 0; v < count; ++v) {
        const auto& j = mesh.joints[v];
        const auto& w = mesh.weights[v];
        // Weights are sorted: a vertex on one bone (most of them) needs one matrix.
        SkinMatrix m = w[0] * matrices[j[0]];
        for (int k = 1; k < kMaxInfluences && w[k] > 0.0f; ++k)
            m.noalias() += w[k] * matrices[j[k]];
        const Eigen::Map<const Eigen::Vector3f> p(positions + 3 * v);
        Eigen::Map<Eigen::Vector3f>(positionsOut + 3 * v) = m.leftCols<3>() * p + m.col(3);
        if (normalsOut) {
            const Eigen::Map<const Eigen::Vector3f> n(normals + 3 * v);
            Eigen::Map<Eigen::Vector3f>(normalsOut + 3 * v) = (m.leftCols<3>() * n).normalized();
        }
    }
}

void skinDualQuaternionGeneric(const SkinningMesh& mesh, const std::vector<float>& quaternions,
                               float* positionsOut, float* normalsOut) {
    const size_t count = mesh.vertexCount();
    auto part = [&](int joint, int offset) {
        return Eigen::Map<const Eigen::Vector4f>(quaternions.data() + 8 * joint + offset);
    };
    for (size_t v = 0; v < count; ++v) {
        const auto& j = mesh.joints[v];
        const auto& w = mesh.weights[v];
        Eigen::Vector4f br = w[0] * part(j[0], 0);
        Eigen::Vector4f bd = w[0] * part(j[0], 4);
        for (int k = 1; k < kMaxInfluences && w[k] > 0.0f; ++k) {
            // Blend along the shorter arc: q and −q are the same rotation.
            const float s = part(j[k], 0).dot(part(j[0], 0)) < 0.0f ? -w[k] : w[k];
            br += s * part(j[k], 0);
            bd += s * part(j[k], 4);
        }
        const float norm = br.norm();
        const float inverse = norm > 1e-12f ? 1.0f / norm : 1.0f;
        const Eigen::Quaternionf r(Eigen::Vector4f(br * inverse));
        const Eigen::Quaternionf d(Eigen::Vector4f(bd * inverse));
        const Eigen::Vector3f translation = 2.0f * (d * r.conjugate()).vec();  // t = 2 d r*
        const Eigen::Map<const Eigen::Vector3f> p(mesh.positions.data() + 3 * v);
        Eigen::Map<Eigen::Vector3f>(positionsOut + 3 * v) = r * p + translation;
        if (normalsOut) {
            const Eigen::Map<const Eigen::Vector3f> n(mesh.normals.data() + 3 * v);
            Eigen::Map<Eigen::Vector3f>(normalsOut + 3 * v) = (r * n).normalized();
        }
    }
}

}  // namespace

SkinningMesh SkinningMesh::from(const geometry::Surface& surface, const SkinWeights& weights) {
    SkinningMesh mesh;
    mesh.positions.reserve(surface.positions.size() * 3);
    mesh.normals.reserve(surface.normals.size() * 3);
    for (const auto& p : surface.positions)
        for (int k = 0; k < 3; ++k)
            mesh.positions.push_back(static_cast<float>(p[k]));
    for (const auto& n : surface.normals)
        for (int k = 0; k < 3; ++k)
            mesh.normals.push_back(static_cast<float>(n[k]));
    mesh.joints = weights.joints;
    mesh.weights = weights.weights;
    return mesh;
}

void skinLinear(const SkinningMesh& mesh, std::span<const SkinMatrix> matrices, float* positionsOut,
                float* normalsOut, [[maybe_unused]] SkinKernel kernel) {
    if (mesh.vertexCount() == 0)
        return;
#if INKRIG_SKIN_AVX2
    const bool avx512 = kernel == SkinKernel::Best && hasAvx512();
    if (avx512 && matrices.size() <= kFewJoints) {
        const TransposedMatrices table = transposedMatrices(matrices);
        if (normalsOut)
            skinLinearFewJoints<true>(mesh, table, positionsOut, normalsOut);
        else
            skinLinearFewJoints<false>(mesh, table, positionsOut, nullptr);
        return;
    }
    if (avx512) {
        const std::vector<PaddedMatrix> rows = paddedRows(matrices);
        if (normalsOut)
            skinLinearManyJoints<true>(mesh, rows.data(), positionsOut, normalsOut);
        else
            skinLinearManyJoints<false>(mesh, rows.data(), positionsOut, nullptr);
        return;
    }
    if (kernel != SkinKernel::Generic && hasAvx2()) {
        const std::vector<PaddedMatrix> columns = paddedColumns(matrices);
        skinLinearAvx2(mesh, columns.data()->values, positionsOut, normalsOut);
        return;
    }
#endif
    skinLinearGeneric(mesh, matrices, positionsOut, normalsOut);
}

void skinDualQuaternion(const SkinningMesh& mesh, std::span<const SkinMatrix> matrices,
                        float* positionsOut, float* normalsOut,
                        [[maybe_unused]] SkinKernel kernel) {
    const size_t count = mesh.vertexCount();
    if (count == 0)
        return;
    const std::vector<float> quaternions = dualQuaternions(matrices);
#if INKRIG_SKIN_AVX2
    const size_t jointCount = matrices.size();
    const bool avx512 = kernel == SkinKernel::Best && hasAvx512();
    if (avx512 && jointCount <= kFewJoints) {
        const TransposedDualQuaternions table = transposedDualQuaternions(quaternions, jointCount);
        if (normalsOut)
            skinDualQuaternionFewJoints<true>(mesh, table, positionsOut, normalsOut);
        else
            skinDualQuaternionFewJoints<false>(mesh, table, positionsOut, nullptr);
        return;
    }
    // The signed pair table has a row per joint: worth building while it is small next to the
    // mesh.
    if (avx512 && jointCount * jointCount <= count / 4) {
        // Reused between calls, as is the AVX2 kernel's blend buffer.
        thread_local std::vector<PaddedDualQuaternion> pairs;
        signedPairs(quaternions, jointCount, pairs);
        if (normalsOut)
            skinDualQuaternionManyJoints<true>(mesh, pairs.data(), jointCount, positionsOut,
                                               normalsOut);
        else
            skinDualQuaternionManyJoints<false>(mesh, pairs.data(), jointCount, positionsOut,
                                                nullptr);
        return;
    }
    if (kernel != SkinKernel::Generic && hasAvx2()) {
        skinDualQuaternionAvx2(mesh, quaternions.data(), positionsOut, normalsOut);
        return;
    }
#endif
    skinDualQuaternionGeneric(mesh, quaternions, positionsOut, normalsOut);
}

}  // namespace inkrig::rig
