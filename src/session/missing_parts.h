#pragma once
// What a file lacks for rig inspection, said the same way by the Scene panel and inspect: no
// mesh, no skeleton, no skin, no animation. Such files still open; these say what is not there.

#include "rig/rig.h"

namespace session {

inline constexpr int kMaxMissingParts = 4;

// Writes a sentence per missing part to out[0..n) (static strings) and returns n, at most
// kMaxMissingParts. Allocates nothing, so the panel calls it every frame.
int missing_parts(const rig::Rig& rig, const char* out[kMaxMissingParts]);

}  // namespace session
