#pragma once
// The per-vertex colours of a view mode (render/view_modes.h) and the colour ramps they share.
// Part of the render layer but free of GL calls, so it is tested without a context.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/view_modes.h"
#include "rig/weights.h"

namespace render {

// Blender's weight-paint ramp for w in [0,1] (clamped; NaN gives blue): blue, cyan, green,
// yellow, red at 0, 0.25, 0.5, 0.75, 1.
// Inline: the views' per-vertex loops (view_mode_colors.cpp) call it for every vertex.
inline glm::vec3 heat_color(float w) {
  if (!(w > 0.0f)) return glm::vec3(0.0f, 0.0f, 1.0f);
  w = w < 1.0f ? w : 1.0f;
  static constexpr float kStops[5][3] = {{0, 0, 1}, {0, 1, 1}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}};
  const float x = w * 4.0f;
  const int i = static_cast<int>(x) < 3 ? static_cast<int>(x) : 3;
  const float f = x - static_cast<float>(i);
  const glm::vec3 a(kStops[i][0], kStops[i][1], kStops[i][2]), b(kStops[i + 1][0], kStops[i + 1][1], kStops[i + 1][2]);
  return a + (b - a) * f;
}

// A distinct, stable colour for joint index j (golden-ratio hues).
glm::vec3 joint_color(uint32_t joint);

// A linear RGB colour in [0, 1] (clamped) as opaque RGBA8, rounded to nearest.
// Inline for the same reason as heat_color.
inline glm::u8vec4 rgba8(const glm::vec3& color) {
  const glm::vec3 k = glm::clamp(color, 0.0f, 1.0f) * 255.0f + 0.5f;
  return glm::u8vec4(static_cast<uint8_t>(k.r), static_cast<uint8_t>(k.g), static_cast<uint8_t>(k.b), 255);
}

// Writes one RGBA8 colour per vertex of `weights` into `out` (resized; storage reused) through
// the colouring function of options.mode's row.
void vertex_colors(const rig::VertexWeights& weights, const ColorOptions& options, std::vector<glm::u8vec4>* out);

}  // namespace render
