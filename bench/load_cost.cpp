// One load of one file, for counting instructions with callgrind (deterministic, unlike wall
// time on this machine): `load_cost MODE FILE` with MODE assimp (ReadFile alone, rigscope's
// settings), rigscope (io::load_rig) or none (process start-up only, to subtract).

#include <cstdio>
#include <cstring>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/scene.h>

#include "io/load.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: load_cost assimp|rigscope|none FILE\n");
    return 2;
  }
  if (std::strcmp(argv[1], "assimp") == 0) {
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
    return importer.ReadFile(argv[2], 0) ? 0 : 2;
  }
  if (std::strcmp(argv[1], "rigscope") == 0) return io::load_rig(argv[2]).ok() ? 0 : 2;
  return 0;
}
