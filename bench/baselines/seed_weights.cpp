#include "baselines/seed_weights.h"

#include <cmath>
#include <limits>

namespace baseline {

rig::VertexWeights seed_weights(const std::vector<glm::vec3>& positions, const std::vector<glm::mat4>& offsets,
                                bool two_bone) {
  rig::VertexWeights w;
  w.offsets.assign(positions.size() + 1, 0);
  for (size_t v = 0; v < positions.size(); ++v) {
    float d1 = std::numeric_limits<float>::max(), d2 = d1;
    uint32_t j1 = 0, j2 = 0;
    for (size_t j = 0; j < offsets.size(); ++j) {
      const glm::vec4 local = offsets[j] * glm::vec4(positions[v], 1.0f);
      const float d = glm::dot(glm::vec3(local), glm::vec3(local));
      if (d < d1) {
        d2 = d1, j2 = j1;
        d1 = d, j1 = static_cast<uint32_t>(j);
      } else if (d < d2) {
        d2 = d, j2 = static_cast<uint32_t>(j);
      }
    }
    if (two_bone) {
      const float a = std::sqrt(d1), b = std::sqrt(d2);
      w.influences.push_back({j1, a + b > 0.0f ? b / (a + b) : 0.5f});
      w.influences.push_back({j2, a + b > 0.0f ? a / (a + b) : 0.5f});
    } else {
      w.influences.push_back({j1, 1.0f});
    }
    w.offsets[v + 1] = static_cast<uint32_t>(w.influences.size());
  }
  return w;
}

}  // namespace baseline
