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
glm::vec3 heat_color(float w);

// A distinct, stable colour for joint index j (golden-ratio hues).
glm::vec3 joint_color(uint32_t joint);

// A linear RGB colour in [0, 1] (clamped) as opaque RGBA8, rounded to nearest.
glm::u8vec4 rgba8(const glm::vec3& color);

// Writes one RGBA8 colour per vertex of `weights` into `out` (resized; storage reused) through
// the colouring function of options.mode's row.
void vertex_colors(const rig::VertexWeights& weights, const ColorOptions& options, std::vector<glm::u8vec4>* out);

}  // namespace render
