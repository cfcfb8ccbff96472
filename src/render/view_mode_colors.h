#pragma once
// The colouring functions of the built-in view modes (rows of render/view_modes.cpp); each is a
// ViewColorFunction. No GL.

#include "render/view_modes.h"

namespace render {

// The mesh's material colour, lit by the shader.
void shaded_colors(const rig::VertexWeights& weights, const ColorOptions& options, glm::u8vec4* out);
// The selected joint's weight on Blender's ramp (heat_color); dark where it has none and
// options.dark_zero_weight asks for it.
void heatmap_colors(const rig::VertexWeights& weights, const ColorOptions& options, glm::u8vec4* out);
// The colour of the joint with the largest weight (options.joint_colors, else joint_color); grey
// without influences; with options.highlight_joint set, other joints' regions dimmed.
void dominant_colors(const rig::VertexWeights& weights, const ColorOptions& options, glm::u8vec4* out);
// Influences of weight > 0: 1 blue, 2 green, 3 yellow, 4 orange, more magenta, none grey.
glm::vec3 influence_count_color(uint32_t count);
void influence_colors(const rig::VertexWeights& weights, const ColorOptions& options, glm::u8vec4* out);
// |sum - 1| of the finite weights: white at 0, red at 0.1 or more, grey without influences.
glm::vec3 weight_sum_color(float error);
void weight_sum_colors(const rig::VertexWeights& weights, const ColorOptions& options, glm::u8vec4* out);
// The L1 distance of each vertex's weights to options.reference's (rig/weight_distance.h), on the
// heatmap's ramp over [0, 2]: blue the same, red disjoint.
glm::vec3 distance_color(float l1);
void difference_colors(const rig::VertexWeights& weights, const ColorOptions& options, glm::u8vec4* out);
// options.motion on the heatmap's ramp over [0, 1] percent of the height: blue where keeping 4
// influences changes nothing, red where it moves the vertex by 1% of the height or more.
glm::vec3 motion_color(float percent);
void four_influence_colors(const rig::VertexWeights& weights, const ColorOptions& options, glm::u8vec4* out);
// options.gap (percent of the height) on distance_color's ramp over [0, 2]: blue where linear
// blend and dual quaternion skinning put the vertex in one place, red where they are 2% of the
// height or more apart.
void skinning_gap_colors(const rig::VertexWeights& weights, const ColorOptions& options, glm::u8vec4* out);

}  // namespace render
