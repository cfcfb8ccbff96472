// One load of one file, for counting instructions with callgrind (deterministic, unlike wall
// time on this machine) and for peak memory: `load_cost MODE FILE` with MODE assimp (ReadFile
// alone, rigscope's settings, scene kept), rigscope (io::load_rig, rig kept) or none (process
// start-up only, to subtract). Prints "peak_rss_kib N" (VmHWM) after the load.

#include <cstdio>
#include <cstring>

#include <assimp/config.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "io/import_settings.h"
#include "io/load.h"

namespace {

// Peak resident memory of this process so far (VmHWM), in KiB; -1 when unknown.
long peak_rss_kib() {
  FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return -1;
  char line[256];
  long kib = -1;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "VmHWM: %ld kB", &kib) == 1) break;
  std::fclose(f);
  return kib;
}

int report(bool ok) {
  std::printf("peak_rss_kib %ld\n", peak_rss_kib());
  return ok ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: load_cost assimp|rigscope|none FILE\n");
    return 2;
  }
  if (std::strcmp(argv[1], "assimp") == 0) {
    Assimp::Importer importer;
    io::detail::apply_import_settings(&importer, false);
    return report(importer.ReadFile(argv[2], 0) != nullptr);
  }
  if (std::strcmp(argv[1], "rigscope") == 0) {
    const io::LoadResult r = io::load_rig(argv[2]);
    return report(r.ok());
  }
  return report(true);
}
