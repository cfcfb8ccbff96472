#pragma once
// What the mesh colour shows, and the per-vertex colours for it. Part of the render layer but
// free of GL calls, so it is tested without a context.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "rig/weights.h"

namespace render {

enum class ViewMode : uint8_t {
  kShaded,      // the material colour, lit
  kHeatmap,     // the selected joint's weight: blue 0 -> green -> yellow -> red 1
  kDominant,    // a distinct colour per joint with the largest weight
  kInfluences,  // influence count: 1 blue, 2 green, 3 yellow, 4 orange, more than 4 magenta, none grey
  kWeightSum,   // |sum - 1|: white at 0, red at 0.1 or more, grey for unweighted
};

// Returns "shaded", "heatmap", "dominant", "influences" or "weight-sum".
const char* to_string(ViewMode mode);

// Parses the names to_string returns; returns false and leaves `out` alone otherwise.
bool parse_view_mode(const std::string& name, ViewMode* out);

// Blender's weight-paint ramp for w in [0,1] (clamped; NaN gives blue): blue, cyan, green,
// yellow, red at 0, 0.25, 0.5, 0.75, 1.
glm::vec3 heat_color(float w);

// A distinct, stable colour for joint index j (golden-ratio hues).
glm::vec3 joint_color(uint32_t joint);

// Options of the colour pass.
struct ColorOptions {
  ViewMode mode = ViewMode::kShaded;
  int selected_joint = -1;       // for kHeatmap; -1 paints everything as weight 0
  bool dark_zero_weight = true;  // kHeatmap: vertices with no weight on the joint drawn dark
  glm::vec3 material{0.8f};      // kShaded
};

// Writes one RGBA8 colour per vertex of `weights` into `out` (resized; storage reused) for the
// chosen mode. Full influence lists are used, so the heatmap shows weights the GPU's top-4
// packing would drop.
void vertex_colors(const rig::VertexWeights& weights, const ColorOptions& options, std::vector<glm::u8vec4>* out);

}  // namespace render
