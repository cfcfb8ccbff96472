#pragma once
// CPU linear blend skinning: the general skinner (any influence count; the reference for tests,
// and camera framing from the authored weights) and the packed top-4 one the editor's vertex
// pick uses, so that it picks what the GPU draws.

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "rig/packed_weights.h"
#include "rig/weights.h"

namespace rig {

// Skins `count` bind-pose positions and normals (model space) with `skinning` matrices (one per
// joint, see skinning_matrices) and writes the posed ones to out_positions / out_normals.
// Each vertex blends its influences' matrices with weights divided by their sum, so weights that
// do not sum to 1 still give a rigid bind pose; a vertex whose weights sum to 0 or less, or that
// has none, keeps its bind position. Normals use the cofactor of the blended 3x3 (the inverse
// transpose up to scale), so non-uniform scale keeps them perpendicular; they come out unit length.
// normals and out_normals may both be null. Every influence's joint must be < joint_count.
void skin_linear_blend(const glm::mat4* skinning, int joint_count, const VertexWeights& weights,
                       const glm::vec3* positions, const glm::vec3* normals, size_t count, glm::vec3* out_positions,
                       glm::vec3* out_normals);

// Linear blend skinning from the packed top-4 weights (rig::pack_weights), the form the GPU uses:
// no variable-length lists, so the loop is branch-free and vectorises. Weights must sum to 1 or
// be all 0 (pack_weights gives that); an all-zero vertex keeps its bind position. Normals are
// transformed as in skin_linear_blend; both may be null. Runs best_skin_kernel(), which detects
// the CPU once per process.
void skin_packed(const glm::mat4* skinning, const PackedWeights& weights, const glm::vec3* positions,
                 const glm::vec3* normals, size_t count, glm::vec3* out_positions, glm::vec3* out_normals);

// The loops skin_packed can run, from the most portable up: plain C++, one SSE register per
// matrix column, or two columns per AVX register with fused multiply-adds (AVX2 + FMA, detected
// at run time). They agree to float rounding (about 1e-6 of the model size), not bit for bit.
enum class SkinKernel : uint8_t { kPortable, kSse, kAvx2, kBest };

// The fastest kernel this machine runs.
SkinKernel best_skin_kernel();

// skin_packed with a chosen kernel (for tests and benchmarks); one the machine lacks, or kBest,
// gives the best it has. Returns the kernel that ran.
SkinKernel skin_packed_with(SkinKernel kernel, const glm::mat4* skinning, const PackedWeights& weights,
                            const glm::vec3* positions, const glm::vec3* normals, size_t count,
                            glm::vec3* out_positions, glm::vec3* out_normals);

}  // namespace rig
