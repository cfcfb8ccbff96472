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
  // Channels that start late and end early, as some Maya Collada exports have them: joint j's
  // keys (all three channels at the same times) start late_start_s * (j % 4) / 3 seconds after
  // the clip's start and end early_end_s * ((j + 2) % 4) / 3 seconds before its end, so four
  // key ranges alternate over the joints and each channel is held outside its own. Both 0 (the
  // default): every channel is keyed over the whole clip. A range left with fewer than two keys
  // keeps two, at its start and its end.
  float late_start_s = 0.0f;
  float early_end_s = 0.0f;
  uint32_t seed = 1;
};

// Builds the rig. The same spec always gives the same rig. Joint i's parent is joint i - 1 or one
// of its three nearest ancestors, so chains branch like limbs and the skeleton is in depth-first
// pre-order; every joint is a bone.
Rig make_synthetic_rig(const SyntheticRigSpec& spec);

}  // namespace rig
