#pragma once
// CPU linear blend skinning: the general skinner (any influence count; the reference for tests,
// and camera framing from the authored weights) and the packed top-4 one that linear blend's row
// of the skinning-method table runs (rig/skinning_methods.h) for the editor's vertex pick, the
// compare figures and CPU drawing, so that they see what the GPU draws.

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

// The largest departure from a similarity (a rotation times a uniform positive scale s) that
// classify_similarity accepts: the Frobenius norm of A^T A / s^2 - I, with A the matrix's 3x3 and
// s^2 the mean squared length of its columns. For such a matrix the direction of A n is within
// this many radians of the cofactor's (to first order; the angle is at most the spectral norm of
// that difference), so skinning a vertex bound to one such joint by A n is exact to float
// rounding plus this. Posed matrices of the test models depart from a similarity by 3.4e-6 at
// most (docs/PERFORMANCE.md, section (c')).
inline constexpr float kSimilarityTolerance = 1e-5f;

// Per joint, writes 1 to out_similar[j] when the 3x3 of skinning[j] is a rotation times a uniform
// positive scale within kSimilarityTolerance, else 0 (mirrors, shear, non-uniform scale, a zero
// or non-finite matrix). `count` entries of skinning and out_similar; allocates nothing. Meant to
// run once per pose, after Pose::evaluate, for skin_packed below.
void classify_similarity(const glm::mat4* skinning, int count, uint8_t* out_similar);

// Linear blend skinning from the packed top-4 weights (rig::pack_weights), the form the GPU uses:
// no variable-length lists, so the loop is branch-free and vectorises. Weights must sum to 1 or
// be all 0 (pack_weights gives that); an all-zero vertex keeps its bind position. Normals are
// transformed as in skin_linear_blend; both may be null. The per-pose joint classification
// `similar` (one byte per joint, from classify_similarity; null treats every joint as general
// and takes the cofactor) lets vertices
// whose one influence is a similarity skip the cofactor and transform the normal by the matrix
// itself, which is exact there (within kSimilarityTolerance). The AVX-512 kernel does so for
// sixteen consecutive vertices on one joint at a time; the other kernels ignore `similar`. A
// vertex of two or more influences always takes the cofactor: a blend of different similarities
// is in general not one, so its matrix would turn the normal wrongly. Runs best_skin_kernel(),
// which detects the CPU once per process; allocates nothing.
void skin_packed(const glm::mat4* skinning, const uint8_t* similar, const PackedWeights& weights,
                 const glm::vec3* positions, const glm::vec3* normals, size_t count, glm::vec3* out_positions,
                 glm::vec3* out_normals);

// The loops skin_packed can run, from the most portable up: plain C++, one SSE register per
// matrix column, two columns per AVX register with fused multiply-adds (AVX2 + FMA), or a whole
// matrix per AVX-512 register with one loop per influence count (AVX-512 F; the only kernel that
// uses `similar`), each detected at run time. They agree to float rounding (about 1e-6 of the
// model size), not bit for bit; the AVX-512 kernel gives the AVX2 kernel's positions bit for bit.
enum class SkinKernel : uint8_t { kPortable, kSse, kAvx2, kAvx512, kBest };

// The fastest kernel this machine runs.
SkinKernel best_skin_kernel();

// skin_packed with a chosen kernel (for tests and benchmarks); one the machine lacks, or kBest,
// gives the best it has. Returns the kernel that ran.
SkinKernel skin_packed_with(SkinKernel kernel, const glm::mat4* skinning, const uint8_t* similar,
                            const PackedWeights& weights, const glm::vec3* positions, const glm::vec3* normals,
                            size_t count, glm::vec3* out_positions, glm::vec3* out_normals);

}  // namespace rig
