#include "render/view_mode_colors.h"

#include <algorithm>
#include <cmath>

#include "render/vertex_colors.h"
#include "rig/weight_distance.h"

namespace render {

namespace {

const glm::vec3 kGrey(0.45f);

}  // namespace

void shaded_colors(const rig::VertexWeights& w, const ColorOptions& o, glm::u8vec4* out) {
  const glm::u8vec4 c = rgba8(o.material);
  std::fill(out, out + w.vertex_count(), c);
}

void heatmap_colors(const rig::VertexWeights& w, const ColorOptions& o, glm::u8vec4* out) {
  const glm::vec3 dark(0.08f, 0.08f, 0.1f);
  for (size_t v = 0, n = w.vertex_count(); v < n; ++v) {
    float wj = 0.0f;
    bool any = false;
    for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) {
      if (static_cast<int>(i->joint) == o.selected_joint && std::isfinite(i->weight) && i->weight > 0.0f) {
        wj += i->weight;
        any = true;
      }
    }
    out[v] = rgba8((!any && o.dark_zero_weight) ? dark : heat_color(wj));
  }
}

void dominant_colors(const rig::VertexWeights& w, const ColorOptions& o, glm::u8vec4* out) {
  const glm::u8vec4 grey = rgba8(kGrey);
  const std::vector<glm::u8vec4>* colors = o.joint_colors;
  for (size_t v = 0, n = w.vertex_count(); v < n; ++v) {
    const int j = rig::dominant_joint(w, v);
    glm::u8vec4 c = grey;
    if (j >= 0)
      c = colors && static_cast<size_t>(j) < colors->size() ? (*colors)[static_cast<size_t>(j)]
                                                            : rgba8(joint_color(static_cast<uint32_t>(j)));
    if (o.highlight_joint >= 0 && j != o.highlight_joint)
      c = glm::u8vec4(c.r / 4 + 20, c.g / 4 + 20, c.b / 4 + 22, 255);
    out[v] = c;
  }
}

glm::vec3 influence_count_color(uint32_t k) {
  static const glm::vec3 kCounts[5] = {
      {0.2f, 0.4f, 1.0f}, {0.2f, 0.85f, 0.3f}, {1.0f, 0.9f, 0.2f}, {1.0f, 0.55f, 0.1f}, {1.0f, 0.1f, 0.9f}};
  return k == 0 ? kGrey : kCounts[std::min<uint32_t>(k, 5) - 1];
}

glm::vec3 weight_sum_color(float error) {
  return glm::mix(glm::vec3(1.0f), glm::vec3(1.0f, 0.1f, 0.1f), std::clamp(error / 0.1f, 0.0f, 1.0f));
}

void influence_colors(const rig::VertexWeights& w, const ColorOptions&, glm::u8vec4* out) {
  for (size_t v = 0, n = w.vertex_count(); v < n; ++v) {
    uint32_t k = 0;
    for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) k += (i->weight > 0.0f) ? 1 : 0;
    out[v] = rgba8(influence_count_color(k));
  }
}

void weight_sum_colors(const rig::VertexWeights& w, const ColorOptions&, glm::u8vec4* out) {
  for (size_t v = 0, n = w.vertex_count(); v < n; ++v) {
    float sum = 0.0f;
    uint32_t k = 0;
    for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) {
      if (std::isfinite(i->weight)) sum += i->weight;
      ++k;
    }
    out[v] = rgba8(k == 0 ? kGrey : weight_sum_color(std::fabs(sum - 1.0f)));
  }
}

glm::vec3 distance_color(float l1) {
  return heat_color(std::clamp(0.5f * l1, 0.0f, 1.0f));
}

void difference_colors(const rig::VertexWeights& w, const ColorOptions& o, glm::u8vec4* out) {
  for (size_t v = 0, n = w.vertex_count(); v < n; ++v) {
    double l1 = 0.0;
    if (o.reference && v < o.reference->vertex_count()) {
      l1 = rig::weight_l1(w, v, *o.reference, v);
    } else {  // against no weights: 1 for a weighted vertex, 0 for one without
      l1 = rig::has_usable_weight(w, v) ? 1.0 : 0.0;
    }
    out[v] = rgba8(distance_color(static_cast<float>(l1)));
  }
}

glm::vec3 motion_color(float percent) {
  return heat_color(std::clamp(percent, 0.0f, 1.0f));
}

void four_influence_colors(const rig::VertexWeights& w, const ColorOptions& o, glm::u8vec4* out) {
  for (size_t v = 0, n = w.vertex_count(); v < n; ++v) out[v] = rgba8(motion_color(o.motion ? o.motion[v] : 0.0f));
}

void skinning_gap_colors(const rig::VertexWeights& w, const ColorOptions& o, glm::u8vec4* out) {
  for (size_t v = 0, n = w.vertex_count(); v < n; ++v) out[v] = rgba8(distance_color(o.gap ? o.gap[v] : 0.0f));
}

}  // namespace render
