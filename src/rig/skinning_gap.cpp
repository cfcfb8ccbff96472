#include "rig/skinning_gap.h"

#include <algorithm>
#include <cmath>

namespace rig {

float skinning_gap(const SkinningPalette& a, const SkinningPalette& b, const PackedWeights& weights,
                   const glm::vec3* positions, size_t count, double height, glm::vec3* scratch_a, glm::vec3* scratch_b,
                   float* out_percent) {
  skinning_method_info(a.method()).skin(a, weights, positions, nullptr, count, scratch_a, nullptr);
  skinning_method_info(b.method()).skin(b, weights, positions, nullptr, count, scratch_b, nullptr);
  const float to_percent = static_cast<float>(100.0 / height);
  float largest = 0.0f;
  for (size_t v = 0; v < count; ++v) {
    const float d = glm::length(scratch_a[v] - scratch_b[v]) * to_percent;
    out_percent[v] = std::isfinite(d) ? d : 0.0f;
    largest = std::max(largest, out_percent[v]);
  }
  return largest;
}

}  // namespace rig
