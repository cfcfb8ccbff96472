#pragma once
// The last step of the solving schemes (heat, voxel): a vertex's raw per-joint values turned into
// the few weights a rig keeps, as SchemeSettings asks.

#include <cstddef>

#include "rig/schemes.h"
#include "rig/weights.h"

namespace rig {

// Reorders `list` (count influences of one vertex, weights raw: any float) in place and returns
// how many of its first entries to keep: non-finite weights count as 0, weights are clipped to
// [0, 1], those below settings.prune_below of the clipped sum are dropped, at most
// settings.max_influences are kept (the largest; ties to the lower joint), in decreasing order,
// scaled to sum to 1. Returns 0 when no weight is positive. Allocates nothing.
size_t prune_influences(Influence* list, size_t count, const SchemeSettings& settings);

}  // namespace rig
