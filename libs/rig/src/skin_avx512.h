#pragma once

// What the two AVX-512 skinning files share: loading and storing sixteen vertices' points,
// joints and weights in registers. Included only by files compiled with the AVX-512 flags
// (skin_kernels.h): everything here is in an unnamed namespace on purpose, so that each of them
// has its own copy and none is ever called from code compiled without those flags.
//
// With at most kFewJoints joints the whole joint table lives in registers and sixteen vertices
// are skinned at once, one per lane (…FewJoints). With more, each vertex's blended matrix or
// dual quaternion is one register, loaded joint by joint; the dual-quaternion one needs a table
// per joint pair, so it runs only on meshes large next to that table (the AVX2 kernel takes the
// others). Either way the kernels never read or write past the mesh's arrays: the last vertices
// go through padded copies (TailBlock).

#include <cstring>

#include <immintrin.h>

#include "skin_kernels.h"

namespace inkrig::rig::kernels {
namespace {

// The four 64-bit-packed joint indices of a vertex.
inline std::uint64_t jointsOf(const std::uint16_t* joints) {
    std::uint64_t packed;
    std::memcpy(&packed, joints, sizeof packed);
    return packed;
}

// 4×4 transposes within the 128-bit lanes of a[0..3]: element i of lane l of b[k] is element k of
// lane l of a[i].
[[gnu::always_inline]] inline void transposeLanes(const __m512 (&a)[4], __m512 (&b)[4]) {
    const __m512 t0 = _mm512_unpacklo_ps(a[0], a[1]), t1 = _mm512_unpackhi_ps(a[0], a[1]);
    const __m512 t2 = _mm512_unpacklo_ps(a[2], a[3]), t3 = _mm512_unpackhi_ps(a[2], a[3]);
    b[0] = _mm512_shuffle_ps(t0, t2, 0x44);
    b[1] = _mm512_shuffle_ps(t0, t2, 0xee);
    b[2] = _mm512_shuffle_ps(t1, t3, 0x44);
    b[3] = _mm512_shuffle_ps(t1, t3, 0xee);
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
[[gnu::always_inline]] inline void loadPoints(const float* source, const PointShuffles& shuffles,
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
[[gnu::always_inline]] inline void storePoints(float* target, const PointShuffles& shuffles,
                                               const __m512 (&a)[3]) {
    for (int k = 0; k < 3; ++k) {
        const __m512 xy =
            _mm512_permutex2var_ps(a[0], _mm512_load_si512(shuffles.scatterXY[k]), a[1]);
        _mm512_storeu_ps(target + 16 * k,
                         _mm512_mask_permutexvar_ps(xy, shuffles.scatterZMask[k],
                                                    _mm512_load_si512(shuffles.scatterZ[k]), a[2]));
    }
}

// Lane l of the SoA registers holds vertex kInfluenceOrder[l] of the 16: the order a 4×4
// transpose within 128-bit lanes leaves four 4-vertex registers in.
constexpr int kInfluenceOrder[16] = {0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15};
constexpr PointShuffles kInfluencePoints = makePointShuffles(kInfluenceOrder);

// The joint indices and weights of 16 vertices, influence k of every vertex in register k (vertex
// kInfluenceOrder[l] in lane l).
[[gnu::always_inline]] inline void loadInfluences(const std::uint16_t* joints, const float* weights,
                                                  __m512i (&index)[4], __m512 (&w)[4]) {
    __m512 loaded[4], joint[4];
    for (int a = 0; a < 4; ++a)
        loaded[a] = _mm512_castsi512_ps(_mm512_cvtepu16_epi32(
            _mm256_loadu_si256(reinterpret_cast<const __m256i*>(joints + 16 * a))));
    transposeLanes(loaded, joint);
    for (int a = 0; a < 4; ++a)
        loaded[a] = _mm512_loadu_ps(weights + 16 * a);
    transposeLanes(loaded, w);
    for (int k = 0; k < 4; ++k)
        index[k] = _mm512_castps_si512(joint[k]);
}

// The last 1 to 16 vertices of a mesh, as padded copies that a block kernel may read 16 vertices
// of (weight 0 for the padding, and 4 floats to spare for 16-byte reads of the last point), and
// room for its results, which put() copies back.
struct TailBlock {
    alignas(64) std::uint16_t joints[64] = {};
    alignas(64) float weights[64] = {};
    alignas(64) float positions[52] = {};
    alignas(64) float normals[52] = {};
    alignas(64) float positionsOut[48];
    alignas(64) float normalsOut[48];
    size_t first;
    size_t rest;

    TailBlock(const SkinArrays& mesh, size_t firstVertex, bool withNormals)
        : first(firstVertex), rest(mesh.count - firstVertex) {
        std::memcpy(joints, mesh.joints + 4 * first, rest * 4 * sizeof(std::uint16_t));
        std::memcpy(weights, mesh.weights + 4 * first, rest * 4 * sizeof(float));
        std::memcpy(positions, mesh.positions + 3 * first, rest * 3 * sizeof(float));
        if (withNormals)
            std::memcpy(normals, mesh.normals + 3 * first, rest * 3 * sizeof(float));
    }

    void put(float* meshPositionsOut, float* meshNormalsOut) const {
        std::memcpy(meshPositionsOut + 3 * first, positionsOut, rest * 3 * sizeof(float));
        if (meshNormalsOut)
            std::memcpy(meshNormalsOut + 3 * first, normalsOut, rest * 3 * sizeof(float));
    }
};

}  // namespace
}  // namespace inkrig::rig::kernels
