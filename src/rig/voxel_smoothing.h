#pragma once
// The voxel scheme's optional smoothing (SchemeSettings::voxel_smoothing): each distinct
// position's weights move towards the mean of its neighbours' over the welded mesh's edges, to
// take out the voxels' staircase.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "rig/schemes.h"
#include "rig/weights.h"

namespace rig {

// Runs `passes` passes over the `points.size()` distinct positions (the model scaled to a longest
// side of 1, `cell` the voxel edge in those units) joined by `triangles` (three position numbers
// each, kNoSlot in a triangle left out); `slots` holds k (rig/voxel_slots.h) per position over
// `candidates` candidates, `used` how many of each are filled. Each pass moves a position by at
// most half its neighbours' mean (less where its edges are longer than two cells: a long edge
// averages the staircase out by itself), keeps the k largest and renormalises. Reports progress
// from 0.9 to 1 and returns false when `progress` (may be null) asks to cancel, the slots then
// half smoothed. Allocates O(positions x k).
bool smooth_slots(const std::vector<uint32_t>& triangles, const std::vector<glm::vec3>& points, float cell,
                  size_t candidates, int k, int passes, SchemeProgress* progress, std::vector<Influence>* slots,
                  std::vector<uint8_t>* used);

}  // namespace rig
