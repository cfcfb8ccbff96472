#pragma once
// The voxel scheme's per-vertex influence slots: k (candidate, weight) pairs per distinct
// position, kept largest first, which the geodesic search fills and the smoothing rewrites.

#include <cstdint>

#include "rig/weights.h"

namespace rig {

// The candidate of an empty slot (its weight is 0).
inline constexpr uint32_t kNoSlot = UINT32_MAX;

// The order of a vertex's slots: larger weight first, then the lower candidate; a total order,
// so that the kept influences do not depend on which thread offered which bone first.
inline bool slot_before(float w, uint32_t c, const Influence& slot) {
  return w > slot.weight || (w == slot.weight && c < slot.joint);
}

// Offers (candidate c, weight w > 0) to the k (>= 1) slots of a vertex, kept in slot_before
// order: it takes its place and the smallest falls off, or is dropped when smaller than all.
inline void offer_to_slots(Influence* slots, int k, uint32_t c, float w) {
  if (!slot_before(w, c, slots[k - 1])) return;
  int i = k - 1;
  while (i > 0 && slot_before(w, c, slots[i - 1])) {
    slots[i] = slots[i - 1];
    --i;
  }
  slots[i] = {c, w};
}

}  // namespace rig
