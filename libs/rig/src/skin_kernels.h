#pragma once

// The vector skinning kernels behind skinLinear() and skinDualQuaternion() (skin_mesh.cpp picks
// one by the processor and the joint count). Each instruction set has its own files, compiled
// with that set's flags (libs/rig/CMakeLists.txt): skin_avx2.cpp, skin_avx512_linear.cpp and
// skin_avx512_dual_quaternion.cpp.
//
// Those files see only this header, intrinsics and raw arrays, and keep everything but the
// entry points below in an unnamed namespace. An inline function of a shared header (a
// std::vector member, std::sqrt) compiled there with AVX instructions could otherwise be the
// copy the linker keeps for every caller, also on a processor without them.
// rig::skin_kernels_share_no_code checks the compiled objects for it.

#include <cstddef>
#include <cstdint>

#if defined(INKRIG_SKIN_SIMD)

namespace inkrig::rig::kernels {

// A skinning mesh as plain arrays: #count × 3 positions and normals, #count × 4 joints and
// weights (sorted by weight, unused slots weight 0 and joint 0).
struct SkinArrays {
    size_t count = 0;
    const float* positions = nullptr;
    const float* normals = nullptr;
    const std::uint16_t* joints = nullptr;
    const float* weights = nullptr;
};

// One joint's matrix as the vector kernels load it: 16 floats, on a cache line of their own.
// As columns (x y z 0 four times) for the AVX2 kernel, as rows (x y z t three times, then four
// zeros) for the AVX-512 one.
struct alignas(64) PaddedMatrix {
    float values[16];
};

constexpr int kInfluences = 4;  // joints per vertex, as rig::kMaxInfluences

// Joint tables small enough to live in registers: the AVX-512 kernels for at most this many.
constexpr size_t kFewJoints = 32;

// Element e (row-major, 3×4) of joint j at values[e][j]; zeros past the last joint.
struct alignas(64) TransposedMatrices {
    float values[12][kFewJoints];
};

// One joint's dual quaternion (real x y z w, dual x y z w), aligned to load as one register.
struct alignas(32) PaddedDualQuaternion {
    float values[8];
};

// The eight components of every joint's dual quaternion, and for every joint a bit per joint
// whose rotation is on its far side (bit b of farSide[a]: dot(real a, real b) < 0).
struct alignas(64) TransposedDualQuaternions {
    float values[8][kFewJoints];
    std::uint32_t farSide[kFewJoints];
};

// Each kernel writes #count × 3 positions and, when normalsOut is not null, unit normals.

// AVX2 and FMA. `columns`: a PaddedMatrix of columns per joint.
void skinLinearAvx2(const SkinArrays& mesh, const PaddedMatrix* columns, float* positionsOut,
                    float* normalsOut);
// AVX2 and FMA. `quaternions`: 8 floats per joint; `blended`: room for 8 floats per vertex.
void skinDualQuaternionAvx2(const SkinArrays& mesh, const float* quaternions, float* blended,
                            float* positionsOut, float* normalsOut);

// AVX-512F (with AVX2, FMA, BMI and BMI2). `rows`: a PaddedMatrix of rows per joint.
void skinLinearAvx512(const SkinArrays& mesh, const PaddedMatrix* rows, float* positionsOut,
                      float* normalsOut);
// AVX-512F, at most kFewJoints joints.
void skinLinearAvx512FewJoints(const SkinArrays& mesh, const TransposedMatrices& table,
                               float* positionsOut, float* normalsOut);
// AVX-512F. `pairs`: jointCount² rows, row a holding every joint's dual quaternion negated
// where it is on the far side of joint a's.
void skinDualQuaternionAvx512(const SkinArrays& mesh, const PaddedDualQuaternion* pairs,
                              size_t jointCount, float* positionsOut, float* normalsOut);
// AVX-512F, at most kFewJoints joints.
void skinDualQuaternionAvx512FewJoints(const SkinArrays& mesh,
                                       const TransposedDualQuaternions& table, float* positionsOut,
                                       float* normalsOut);

}  // namespace inkrig::rig::kernels

#endif
