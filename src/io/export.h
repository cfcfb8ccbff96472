#pragma once
// Writing a rig back out through Assimp's exporters (glTF 2, Collada, FBX, Assimp's own binary
// dump, ...). No Assimp type appears in this header.

#include <string>
#include <vector>

#include "rig/rig.h"

namespace io {

// One file of an export: where it belongs and its whole contents.
struct ExportedFile {
  std::string path;   // the output path for the main file; a sibling's path (a glTF's .bin) beside it
  std::string bytes;
};

// Exports `rig` as Assimp export format `format_id` ("glb2", "gltf2", "collada", "fbx",
// "assbin", ...) for the output `path`, into memory: nothing is written to disk, so the caller
// decides how the files reach it (app/output_file.h writes them checked, all or none). `files`
// gets the main file first (its path is `path`), then any sibling the format needs. The rig goes
// out as the joint tree with rest transforms, every mesh (model space, under an identity node)
// with its authored weights as bones whose offset matrices are the inverse binds, and every clip
// with its keys in ticks. Interpolation modes other than linear are not kept (Assimp cannot hold
// them). Returns an empty string, or why it failed (unknown format, an exporter error); `files`
// is then empty. Throws nothing but std::bad_alloc, which the command reports.
std::string export_rig(const rig::Rig& rig, const std::string& path, const std::string& format_id,
                       std::vector<ExportedFile>* files);

// The Assimp export format for a file name's extension (".glb" -> "glb2", ".gltf" -> "gltf2",
// ".dae" -> "collada", ".fbx" -> "fbx", ".assbin" -> "assbin"), or "" when none fits.
std::string export_format_for(const std::string& path);

}  // namespace io
