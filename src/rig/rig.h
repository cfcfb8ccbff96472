#pragma once
// A loaded rig: skeleton, meshes, clips and the warnings found while converting them.

#include <string>
#include <vector>

#include "rig/clip.h"
#include "rig/diagnostics.h"
#include "rig/mesh.h"
#include "rig/skeleton.h"
#include "rig/texture.h"

namespace rig {

// Everything rigscope knows about a model after load. Nothing here refers back to the file.
struct Rig {
  std::string source;  // the path it was loaded from, "demo:NAME" or "synthetic:VxJ"
  // Every file read to build it, as absolute paths: the model and what the importer opened beside
  // it (a glTF's buffers and images, an .md5anim). Empty for demo and synthetic rigs. Outputs
  // refuse to land on any of them (app/output_file.h).
  std::vector<std::string> source_files;
  Skeleton skeleton;
  std::vector<Mesh> meshes;
  std::vector<Texture> textures;  // the meshes' base-colour textures, each once (Mesh::texture)
  std::vector<Clip> clips;
  Diagnostics warnings;

  size_t vertex_count() const;
  size_t triangle_count() const;
};

// Returns an empty string when skeleton, meshes, textures and clips are consistent with each
// other (see the validate functions of each), every mesh's texture index names one of
// `textures` and the textures take at most kMaxTextureBytesPerRig; otherwise the first problem.
std::string validate(const Rig& rig);

}  // namespace rig
