#pragma once
// Synthetic rigs shared by the benchmarks, generated once per size and kept for the process.

#include <cstddef>

#include "rig/rig.h"

namespace bench {

// The rig of `vertices` vertices and `joints` joints (rig::make_synthetic_rig, seed 1), built on
// first use. `influences` is the authored influence count per vertex (1 to 4).
const rig::Rig& synthetic(size_t vertices, int joints, int influences = 4);

// The same rig with channels that start late and end early (rig::SyntheticRigSpec's
// late_start_s and early_end_s, 0.5 s each of the 2 s clip): joints' keys cover four different
// ranges and each channel is held outside its own. Built on first use.
const rig::Rig& synthetic_partial_keys(size_t vertices, int joints);

}  // namespace bench
