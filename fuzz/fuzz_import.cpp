// Fuzz target through Assimp itself: the first input byte picks a format hint, the rest is the
// file, read with Assimp's ReadFileFromMemory and rigscope's own settings, converted, and
// exercised like a loaded model. Crashes inside Assimp are expected (docs/ROBUSTNESS.md lists
// them; they are why rigscope imports in a child process); crashes in rigscope's code are bugs.

#include <assimp/config.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <cstdint>

#include "exercise.h"
#include "io/import_settings.h"
#include "io/scene_convert.h"

namespace {

// The formats of the core issue's skinned models; fuzz/seed_corpus.sh prefixes each seed with
// its index here.
const char* const kHints[] = {"x", "fbx", "gltf", "glb", "md5mesh", "smd", "dae", "iqm"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const char* hint = kHints[data[0] % (sizeof kHints / sizeof kHints[0])];
  Assimp::Importer importer;
  io::detail::apply_import_settings(&importer, false);
  const aiScene* scene = importer.ReadFileFromMemory(data + 1, size - 1, 0, hint);
  if (!scene) return 0;
  const io::LoadResult r = io::convert_scene(*scene, "fuzz");
  if (r.ok()) fuzz::exercise(*r.rig);
  return 0;
}
