#pragma once
// Writing a rig back out through Assimp's exporters (glTF 2, Collada, FBX, Assimp's own binary
// dump, ...). No Assimp type appears in this header.

#include <string>

#include "rig/rig.h"

namespace io {

// Writes `rig` to `path` in Assimp export format `format_id` ("glb2", "gltf2", "collada", "fbx",
// "assbin", ...): the joint tree with rest transforms, every mesh (model space, under an
// identity node) with its authored weights as bones whose offset matrices are the inverse binds,
// and every clip with its keys in ticks. Interpolation modes other than linear are not kept
// (Assimp cannot hold them). Returns an empty string, or why it failed (unknown format, write
// error, "needs more memory than is available" when an allocation failed). Never throws.
std::string export_rig(const rig::Rig& rig, const std::string& path, const std::string& format_id);

// The Assimp export format for a file name's extension (".glb" -> "glb2", ".gltf" -> "gltf2",
// ".dae" -> "collada", ".fbx" -> "fbx", ".assbin" -> "assbin"), or "" when none fits.
std::string export_format_for(const std::string& path);

}  // namespace io
