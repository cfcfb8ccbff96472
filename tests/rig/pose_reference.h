#pragma once
// The pose's two products the plain way, one at a time: the reference rig::Pose's fused SIMD pass
// (model and skinning matrices in one loop) is tested against.

#include <cstdint>

#include <glm/glm.hpp>

namespace pose_reference {

// model[i] = model[parent[i]] * local[i], roots take local as is; parents precede children.
inline void local_to_model(const int32_t* parents, int count, const glm::mat4* local, glm::mat4* model) {
  for (int i = 0; i < count; ++i) model[i] = parents[i] < 0 ? local[i] : model[parents[i]] * local[i];
}

// skinning[i] = model[i] * inverse_bind[i].
inline void skinning_matrices(int count, const glm::mat4* model, const glm::mat4* inverse_bind, glm::mat4* skinning) {
  for (int i = 0; i < count; ++i) skinning[i] = model[i] * inverse_bind[i];
}

}  // namespace pose_reference
