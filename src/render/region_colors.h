#pragma once
// Colours for the dominant-joint view that tell neighbouring regions apart: joints whose
// dominant regions touch on the mesh get different colours of a small palette (a greedy graph
// colouring), where golden-ratio hues by joint index repeat on rigs of many joints. No GL.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "rig/rig.h"
#include "rig/weights.h"

namespace render {

// The palette: 12 colours apart in hue and lightness, none close to the selection's greys.
inline constexpr int kRegionPaletteSize = 12;
glm::u8vec4 region_palette(int index);

// One colour per joint of `rig` for `weights` (one entry per mesh): joints that are the dominant
// joint of two vertices of one triangle are neighbours and get different palette colours while a
// joint has fewer than 12 neighbours; joints that dominate no vertex get joint_color. `out` is
// resized to the joint count. Allocates; called when the weights change, not per frame.
void region_colors(const rig::Rig& rig, const std::vector<rig::VertexWeights>& weights, std::vector<glm::u8vec4>* out);

}  // namespace render
