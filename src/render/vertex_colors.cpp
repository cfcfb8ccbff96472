#include "render/vertex_colors.h"

#include <algorithm>
#include <cmath>

namespace render {

glm::vec3 joint_color(uint32_t joint) {
  const float h = std::fmod(0.13f + 0.618034f * static_cast<float>(joint), 1.0f) * 6.0f;
  const float s = 0.65f, v = 0.95f;
  const int i = static_cast<int>(h);
  const float f = h - static_cast<float>(i);
  const float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (i % 6) {
    case 0:
      return {v, t, p};
    case 1:
      return {q, v, p};
    case 2:
      return {p, v, t};
    case 3:
      return {p, q, v};
    case 4:
      return {t, p, v};
    default:
      return {v, p, q};
  }
}

void vertex_colors(const rig::VertexWeights& w, const ColorOptions& o, std::vector<glm::u8vec4>* out) {
  out->resize(w.vertex_count());
  view_mode_info(o.mode).color(w, o, out->data());
}

}  // namespace render
