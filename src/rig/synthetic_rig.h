#pragma once
// Deterministic rigs of any size for benchmarks and tests: a branching skeleton, a tube mesh
// around its bones, authored weights and a clip keyed every 1/30 s.

#include <cstddef>
#include <cstdint>

#include "rig/rig.h"

namespace rig {

struct SyntheticRigSpec {
  size_t vertices = 10000;  // approximate: rounded to whole tube rings
  int joints = 65;          // at least 2
  int influences = 4;       // authored influences per vertex, 1 to 4
  float clip_s = 2.0f;      // clip length; every joint gets translation, rotation and scale keys
  float key_rate = 30.0f;   // keys per second
  uint32_t seed = 1;
};

// Builds the rig. The same spec always gives the same rig. Joint i's parent is joint i - 1 or one
// of its three nearest ancestors, so chains branch like limbs and the skeleton is in depth-first
// pre-order; every joint is a bone.
Rig make_synthetic_rig(const SyntheticRigSpec& spec);

}  // namespace rig
