#pragma once
// Writing a rig back out through Assimp's exporters (glTF 2, Collada, FBX, Assimp's own binary
// dump, ...). No Assimp type appears in this header.

#include <string>
#include <vector>

#include "rig/rig.h"

namespace io {

// One file of an export: where it belongs and its whole contents.
struct ExportedFile {
  std::string path;  // the output path for the main file; a sibling's path (a glTF's .bin) beside it
  std::string bytes;
};

// Exports `rig` as Assimp export format `format_id` ("glb2", "gltf2", "collada", "fbx",
// "assbin", ...) for the output `path`, into memory: nothing is written to disk, so the caller
// decides how the files reach it (app/output_file.h writes them checked, all or none). `files`
// gets the main file first (its path is `path`), then any sibling the format needs. The rig goes
// out as the joint tree with rest transforms, every mesh (model space, under an identity node)
// with its colour and its authored weights as bones whose offset matrices are the inverse binds,
// and every clip.
// What the formats' Assimp 5.2.5 writers need is done here, so that the file reads back as the
// same rig (same joints, clip durations and posed vertices):
// - names: joint names that are empty or taken, and under glTF clip names that clash with an
//   id, are made unique (io::export_names); assbin also keeps the joint's own name, which
//   load_rig restores;
// - keys: every clip is baked to linear keys (rig::bake_linear_clip: step and cubic-spline
//   tracks, extrapolation and the duration written out); Collada and FBX get key times in
//   seconds and translation, rotation and scale keyed at the same times, Collada at least two
//   animated joints per clip (its reader merges one-channel clips) and ids of its own per clip
//   (io/collada_repair.h);
// - weights: a joint listed twice for one vertex goes out once with the sum; glTF keeps the 4
//   largest influences per vertex, scaled to the same sum;
// - FBX: what Assimp's binary writer gets wrong is put right (io/fbx_repair.h): the null
//   records it leaves out, clip lengths, the skin's bind pose, scale curves and rotations across
//   180 degrees. ASCII FBX ("fbxa") is written as Assimp makes it.
// `notes`, when given, gets a sentence for each change a user should know of (names made
// unique, influences cut). Returns an empty string, or why it failed (unknown format, an
// exporter error); `files` is then empty. Throws nothing but std::bad_alloc, which the command
// reports.
std::string export_rig(const rig::Rig& rig, const std::string& path, const std::string& format_id,
                       std::vector<ExportedFile>* files, std::vector<std::string>* notes = nullptr);

// The Assimp export format for a file name's extension (".glb" -> "glb2", ".gltf" -> "gltf2",
// ".dae" -> "collada", ".fbx" -> "fbx", ".assbin" -> "assbin"), or "" when none fits.
std::string export_format_for(const std::string& path);

}  // namespace io
