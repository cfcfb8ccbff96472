// rigscope-import: the process in which rigscope reads a model file (see session/isolated_load.h).
// Started by load_isolated only: `rigscope-import MEMORY_MIB PRESERVE_FBX_PIVOTS(0|1) FILE`, the
// answer written to file descriptor 3.

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "session/isolated_load.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "rigscope-import: started by rigscope to read one model file; not a command of its own\n");
    return 2;
  }
  io::LoadOptions options;
  options.preserve_fbx_pivots = std::strcmp(argv[2], "1") == 0;
  session::serve_import(3, argv[3], options, std::strtoull(argv[1], nullptr, 10));
}
