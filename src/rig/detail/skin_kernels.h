#pragma once
// The SIMD skinning kernels that live in files of their own, for rig/skinning.cpp's dispatch
// (private to rig/; callers use rig::skin_packed).

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "rig/packed_weights.h"

namespace rig::detail {

// True when this CPU runs skin_packed_avx512 (AVX-512 F and FMA); detected once per process.
bool avx512_skinning_available();

// skin_packed's contract (rig/skinning.h) on AVX-512: sixteen vertices per pass, each blending as
// many matrices as the largest influence count among the sixteen; where all sixteen weighted
// vertices have one influence on one similar joint (similar[j] != 0; similar may be null) their
// normals are transformed by its matrix, every other by the cofactor. Call only where
// avx512_skinning_available().
void skin_packed_avx512(const glm::mat4* skinning, const uint8_t* similar, const PackedWeights& weights,
                        const glm::vec3* positions, const glm::vec3* normals, size_t count, glm::vec3* out_positions,
                        glm::vec3* out_normals);

}  // namespace rig::detail
