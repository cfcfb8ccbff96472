#pragma once
// Synthetic rigs shared by the benchmarks, generated once per size and kept for the process.

#include <cstddef>

#include "rig/rig.h"

namespace bench {

// The rig of `vertices` vertices and `joints` joints (rig::make_synthetic_rig, seed 1), built on
// first use. `influences` is the authored influence count per vertex (1 to 4).
const rig::Rig& synthetic(size_t vertices, int joints, int influences = 4);

}  // namespace bench
