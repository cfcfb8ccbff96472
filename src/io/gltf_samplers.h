#pragma once
// Internal to src/io: the interpolation mode of every glTF animation channel, read from the
// glTF file itself, because Assimp 5.2.5 reports every channel as linear and drops the tangents
// of cubic-spline samplers. No Assimp type appears here; gltf_samplers.cpp says what Assimp does.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "rig/clip.h"

namespace io::detail {

// One translation, rotation or scale channel of a glTF animation (weights channels are left out).
struct GltfChannelMode {
  // The name Assimp 5.2.5 gives the target node: the glTF node's name, or "nodes[<index>]" when
  // it has none (absent, empty or not a string); cut to 1023 bytes as Assimp's aiString is.
  // Duplicate names are kept as they are, so two entries may name different nodes alike.
  std::string node_name;
  uint32_t node_index = 0;  // index of the target in the file's nodes array
  char path = 't';          // 't' translation, 'r' rotation, 's' scale
  rig::Interpolation interpolation = rig::Interpolation::kLinear;
  uint32_t key_count = 0;  // keys in the sampler (its input accessor's count), as Assimp reports them
  // kCubicSpline only, else empty: per key the in- and out-tangent as stored, in model units per
  // second (translation) or scale factor per second (scale); key_count entries each. Values are not
  // checked: a file may store non-finite numbers.
  std::vector<glm::vec3> in_tangents, out_tangents;
  // kCubicSpline rotation only, else empty: per key the in- and out-tangent in quaternion units per
  // second, converted from glTF's (x, y, z, w) to glm::quat(w, x, y, z); not normalised (a
  // tangent is no rotation). key_count entries each.
  std::vector<glm::quat> rotation_in_tangents, rotation_out_tangents;
};

// One glTF animation: its name as the file gives it ("" when it has none, as in Assimp) and its
// channels in the file's channel order.
struct GltfAnimationModes {
  std::string name;
  std::vector<GltfChannelMode> channels;
};

// Reads the glTF 2.0 file at `path` (a .gltf, or a .glb: told apart by the first four bytes) and
// fills `out` with one entry per animation in file order, which is also Assimp's clip order.
// Buffers may be base64 data: URIs, files relative to the file's folder, or a .glb's BIN chunk.
// Returns false with a sentence in `error` (and `out` emptied) when the file cannot be read or is
// malformed: bad JSON, an index or accessor outside its array or buffer, an unknown interpolation,
// an output accessor of the wrong type or count, a componentType this reader cannot decode, or a
// missing buffer file. Never throws; reads nothing outside the bytes it loaded.
bool read_gltf_sampler_modes(const std::string& path, std::vector<GltfAnimationModes>* out, std::string* error);

}  // namespace io::detail
