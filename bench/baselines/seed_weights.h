#pragma once
// The seed project's weighting, kept as a baseline for the benchmarks: for every vertex a loop
// over every joint computing |offset * v|^2 with glm::mat4 (the vertex in the bone's own space),
// then the nearest one or two. Not used by rigscope itself.

#include <vector>

#include <glm/glm.hpp>

#include "rig/weights.h"

namespace baseline {

// Nearest (one influence) or two nearest (inverse-distance shares) by |offset * v|.
rig::VertexWeights seed_weights(const std::vector<glm::vec3>& positions, const std::vector<glm::mat4>& offsets,
                                bool two_bone);

}  // namespace baseline
