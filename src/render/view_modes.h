#pragma once
// The table of view modes: what the mesh colour shows, one row each. The CLI's --view names and
// --help, the Weights panel, the render baselines and the tests read this table, so a new view
// is its own colouring function plus one row in view_modes.cpp and one enumerator here. No GL.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "rig/weights.h"

namespace render {

// A view's id: its row in view_modes(), in table order.
enum class ViewMode : uint8_t {
  kShaded,
  kHeatmap,
  kDominant,
  kInfluences,
  kWeightSum,
  kDifference,
  kFourInfluences,
  kSkinningGap
};
inline constexpr size_t kViewModeCount = 8;

// What the viewport's legend shows for a view (ui/legend_panel.cpp draws it).
enum class LegendKind : uint8_t {
  kNone,           // nothing to explain
  kWeightRamp,     // the heatmap's colour bar, 0 to 1, with ticks
  kJointList,      // each dominant joint's colour and name
  kCountSwatches,  // one swatch per influence count
  kErrorRamp,      // the weight-sum error's bar, 0 to 0.1 and more
  kDistanceRamp,   // the difference view's bar: L1 distance 0 (the same) to 2 (disjoint)
  kMotionRamp,     // the 4-influences view's bar: 0 to 1% of the model's height and more
  kGapRamp,        // the linear blend vs dual quaternion view's bar: 0 to 2% of the height and more
};

// Options of the colour pass.
struct ColorOptions {
  ViewMode mode = ViewMode::kShaded;
  int selected_joint = -1;        // for views that use the selected joint; -1 paints every vertex as weight 0
  bool dark_zero_weight = false;  // heatmap: vertices with no weight on the joint drawn dark, not blue
  glm::vec3 material{0.8f};       // shaded: the mesh's colour, linear RGB in [0, 1]
  int highlight_joint = -1;       // dominant: the joint whose region stays bright, the rest dimmed; -1 none
  const std::vector<glm::u8vec4>* joint_colors = nullptr;  // dominant: one per joint (region_colors); null: joint_color
  // difference: the weights compared with (the mesh's authored weights), one row per vertex of
  // the weights coloured; null compares with no weights (every weighted vertex at distance 1).
  const rig::VertexWeights* reference = nullptr;
  // four-influences: per vertex of the weights coloured, how far keeping only the 4 largest
  // authored influences moves it over the clips, in percent of the model's height
  // (rig::four_influence_motion); null paints every vertex as 0.
  const float* motion = nullptr;
  // lbs-dqs: per vertex of the weights coloured, the distance between its linear blend and dual
  // quaternion positions at the current pose, in percent of the model's height
  // (rig::skinning_gap); null paints every vertex as 0.
  const float* gap = nullptr;
};

// Writes one RGBA8 colour per vertex of `weights` to `out` (weights.vertex_count() entries,
// sized by the caller). Full influence lists are used, so a view shows weights the GPU's top-4
// packing would drop. Allocates nothing.
using ViewColorFunction = void (*)(const rig::VertexWeights& weights, const ColorOptions& options, glm::u8vec4* out);

// One row of the table.
struct ViewModeInfo {
  ViewMode id;
  const char* name;   // the CLI's --view value: lower case, no spaces
  const char* label;  // for people: the Weights panel's list
  LegendKind legend;  // what the viewport's legend shows
  bool uses_joint;    // colours depend on the selected joint (the heatmap's options apply)
  bool textured;      // a mesh's base-colour texture multiplies the colours (render::DrawOptions::textured)
  ViewColorFunction color;
};

// The table: kViewModeCount rows, row i has id ViewMode(i).
const std::array<ViewModeInfo, kViewModeCount>& view_modes();

// The row of `mode` (any value of the enum).
const ViewModeInfo& view_mode_info(ViewMode mode);

// Returns the row's name ("shaded", "heatmap", ...).
const char* to_string(ViewMode mode);

// Parses a row's name (exact, lower case); returns false and leaves `out` alone otherwise.
bool parse_view_mode(const std::string& name, ViewMode* out);

}  // namespace render
