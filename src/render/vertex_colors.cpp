#include "render/vertex_colors.h"

#include <algorithm>
#include <cmath>

namespace render {

const char* to_string(ViewMode mode) {
  switch (mode) {
    case ViewMode::kShaded:
      return "shaded";
    case ViewMode::kHeatmap:
      return "heatmap";
    case ViewMode::kDominant:
      return "dominant";
    case ViewMode::kInfluences:
      return "influences";
    case ViewMode::kWeightSum:
      return "weight-sum";
  }
  return "?";
}

bool parse_view_mode(const std::string& name, ViewMode* out) {
  for (ViewMode m :
       {ViewMode::kShaded, ViewMode::kHeatmap, ViewMode::kDominant, ViewMode::kInfluences, ViewMode::kWeightSum}) {
    if (name == to_string(m)) {
      *out = m;
      return true;
    }
  }
  return false;
}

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

namespace {

glm::u8vec4 rgba(const glm::vec3& c) {
  const glm::vec3 k = glm::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f;
  return glm::u8vec4(static_cast<uint8_t>(k.r), static_cast<uint8_t>(k.g), static_cast<uint8_t>(k.b), 255);
}

}  // namespace

void vertex_colors(const rig::VertexWeights& w, const ColorOptions& o, std::vector<glm::u8vec4>* out) {
  const size_t n = w.vertex_count();
  out->resize(n);
  const glm::vec3 dark(0.08f, 0.08f, 0.1f), grey(0.45f);
  const glm::vec3 count_colors[5] = {
      {0.2f, 0.4f, 1.0f}, {0.2f, 0.85f, 0.3f}, {1.0f, 0.9f, 0.2f}, {1.0f, 0.55f, 0.1f}, {1.0f, 0.1f, 0.9f}};
  for (size_t v = 0; v < n; ++v) {
    glm::vec3 c = o.material;
    switch (o.mode) {
      case ViewMode::kShaded:
        break;
      case ViewMode::kHeatmap: {
        float wj = 0.0f;
        bool any = false;
        for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) {
          if (static_cast<int>(i->joint) == o.selected_joint && std::isfinite(i->weight) && i->weight > 0.0f) {
            wj += i->weight;
            any = true;
          }
        }
        c = (!any && o.dark_zero_weight) ? dark : heat_color(wj);
        break;
      }
      case ViewMode::kDominant: {
        const int j = rig::dominant_joint(w, v);
        c = j < 0 ? grey : joint_color(static_cast<uint32_t>(j));
        break;
      }
      case ViewMode::kInfluences: {
        uint32_t k = 0;
        for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) k += (i->weight > 0.0f) ? 1 : 0;
        c = k == 0 ? grey : count_colors[std::min<uint32_t>(k, 5) - 1];
        break;
      }
      case ViewMode::kWeightSum: {
        float sum = 0.0f;
        uint32_t k = 0;
        for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) {
          if (std::isfinite(i->weight)) sum += i->weight;
          ++k;
        }
        const float e = std::min(std::fabs(sum - 1.0f) / 0.1f, 1.0f);
        c = k == 0 ? grey : glm::mix(glm::vec3(1.0f), glm::vec3(1.0f, 0.1f, 0.1f), e);
        break;
      }
    }
    (*out)[v] = rgba(c);
  }
}

}  // namespace render
