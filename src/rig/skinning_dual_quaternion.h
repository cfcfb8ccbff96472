#pragma once
// CPU dual quaternion skinning from the packed top-4 weights, the form the GPU draws
// (shaders/skin_dual_quaternion.glsl computes the same): per vertex the joints' stretches blended
// linearly and applied first, then their dual quaternions blended, each flipped to the hemisphere
// of the vertex's first influence (antipodal quaternions are the same rotation; blending them
// unflipped would turn the vertex the long way round), normalised and applied as a rigid motion.

#include <cstddef>

#include <glm/glm.hpp>

#include "rig/dual_quaternion.h"
#include "rig/packed_weights.h"

namespace rig {

// Skins `count` bind-pose positions and normals (model space) with one DualQuatJoint per joint
// (SkinningPalette::dual_quaternions) and writes the posed ones to out_positions / out_normals.
// Weights must sum to 1 or be all 0 (pack_weights gives that); an all-zero vertex, or one whose
// blended rotation has no length, keeps its bind position. Normals go through the blended
// stretch's cofactor (its sign keeping mirrors facing out) and the blended rotation, and come out
// unit length. normals and out_normals may both be null. Allocates nothing.
void skin_dual_quaternion(const DualQuatJoint* joints, const PackedWeights& weights, const glm::vec3* positions,
                          const glm::vec3* normals, size_t count, glm::vec3* out_positions, glm::vec3* out_normals);

}  // namespace rig
