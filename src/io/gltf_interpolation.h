#pragma once
// Internal to src/io: restores the interpolation modes and cubic-spline tangents of a glTF
// file's animations onto the clips Assimp produced (Assimp 5.2.5 reports every channel as
// linear; see gltf_samplers.cpp for what it does exactly).

#include <cstdint>
#include <string>
#include <vector>

#include "rig/rig.h"

namespace io::detail {

// True when `path` ends in .gltf or .glb (any case). Decided by name alone so that loading other
// formats opens nothing more than Assimp does; a glTF file under another name keeps Assimp's
// linear reading of its samplers.
bool looks_like_gltf(const std::string& path);

// Reads the sampler modes of the glTF file at `path` and applies them to `rig`'s clips (clip i
// is the file's animation i). A channel whose key count differs from the track rigscope kept
// (keys dropped or reordered on load) stays linear and is counted in a warning; a file whose
// modes cannot be read leaves every clip linear with a warning ("gltf.modes"). Restored modes
// are summarised in one "clip.interpolation" note. A file that names no STEP or CUBICSPLINE
// sampler, or a rig without clips, is left alone without parsing the file again.
// `file_bytes`, when given, are the file's contents already in memory (from the import), used for
// the STEP / CUBICSPLINE check instead of reading the file again. Returns true when some track
// was given tangents: its keys then lie outside the shared layout, and the clips need
// rig::share_keys again (once they validate).
bool restore_gltf_interpolation(const std::string& path, const std::vector<uint8_t>* file_bytes, rig::Rig* rig);

}  // namespace io::detail
