#include "render/vertex_colors.h"

#include <algorithm>
#include <cmath>

namespace render {

glm::vec3 heat_color(float w) {
  if (!(w > 0.0f)) return glm::vec3(0.0f, 0.0f, 1.0f);
  w = std::min(w, 1.0f);
  static const glm::vec3 kStops[5] = {{0, 0, 1}, {0, 1, 1}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}};
  const float x = w * 4.0f;
  const int i = std::min(static_cast<int>(x), 3);
  const float f = x - static_cast<float>(i);
  return kStops[i] + (kStops[i + 1] - kStops[i]) * f;
}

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

glm::u8vec4 rgba8(const glm::vec3& c) {
  const glm::vec3 k = glm::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f;
  return glm::u8vec4(static_cast<uint8_t>(k.r), static_cast<uint8_t>(k.g), static_cast<uint8_t>(k.b), 255);
}

void vertex_colors(const rig::VertexWeights& w, const ColorOptions& o, std::vector<glm::u8vec4>* out) {
  out->resize(w.vertex_count());
  view_mode_info(o.mode).color(w, o, out->data());
}

}  // namespace render
