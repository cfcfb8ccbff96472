#pragma once
// The fixed-width form of vertex weights that the GPU skins with: the 4 largest influences of
// each vertex, renormalised, with what was dropped reported.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "rig/weights.h"

namespace rig {

inline constexpr int kGpuInfluences = 4;

// Per vertex: four joint indices and four weights summing to 1 (unused slots have joint 0 and
// weight 0). A vertex without usable weight gets weight 0 everywhere, which the shader treats
// as "keep the bind position".
struct PackedWeights {
  std::vector<glm::uvec4> joints;
  std::vector<glm::vec4> weights;
  size_t truncated_vertices = 0;  // vertices that had more than 4 positive influences
  float max_dropped = 0.0f;       // largest share of a vertex's weight sum that was dropped
};

// Fills `out` (resized to the vertex count; reuses its storage) from `weights`: keeps the 4
// largest positive finite weights of each vertex and divides them by their sum. Weights that are
// negative, zero or not finite are ignored.
void pack_weights(const VertexWeights& weights, PackedWeights* out);

}  // namespace rig
