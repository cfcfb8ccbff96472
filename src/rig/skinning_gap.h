#pragma once
// The difference between two skinning methods at one pose, per vertex: what the editor's
// "linear blend vs dual quaternion" view paints, so a rigger sees where the methods part (the
// candy wrapper of a twisting forearm, the collapsing elbow) before choosing one.

#include <cstddef>

#include <glm/glm.hpp>

#include "rig/packed_weights.h"
#include "rig/skinning_palette.h"

namespace rig {

// Skins `count` bind-pose positions with the packed weights under palette `a` and under palette
// `b` (built from the same pose, for two methods) into scratch_a / scratch_b (count entries each)
// and writes per vertex the distance between the two in percent of `height` (model units, > 0)
// to out_percent. Returns the largest (0 for no vertex). A vertex non-finite under either gets 0.
// Allocates nothing.
float skinning_gap(const SkinningPalette& a, const SkinningPalette& b, const PackedWeights& weights,
                   const glm::vec3* positions, size_t count, double height, glm::vec3* scratch_a, glm::vec3* scratch_b,
                   float* out_percent);

}  // namespace rig
