#pragma once
// Which joints deform the rig's meshes: the ones its file binds vertices to with a weight.

#include <cstdint>
#include <vector>

#include "rig/rig.h"

namespace rig {

// One flag per joint, 1 when some vertex of some mesh has an authored influence of positive
// weight on it. When no joint has one (a skeleton without a skin, a rig of rigid meshes), every
// flag is 1: there is nothing to set apart. Allocates; computed once per load.
std::vector<uint8_t> deforming_joints(const Rig& rig);

}  // namespace rig
