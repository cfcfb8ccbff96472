#pragma once
// Reading a model file in a child process, so that a crash, a runaway allocation or an endless
// loop inside Assimp (which this project cannot patch) costs a message instead of the editor or
// the CLI. The child converts the file with io::load_rig and hands the rig back through a pipe
// (rig/rig_codec.h); the parent enforces the limits.

#include <cstddef>
#include <string>

#include "io/load.h"

namespace app {

// How long and how much memory one import may take.
struct ImportLimits {
  double timeout_s = 15.0;       // wall-clock seconds until the child is killed
  size_t memory_mib = 6144;      // address space the child may add to what it inherits, MiB
};

// Loads `path` like io::load_rig, in a forked child under `limits`. The result is the child's
// (its rig or its reason), or a reason naming what went wrong with the child: killed by a signal
// (a crash in the importer), over the time limit, out of memory, or a broken hand-over. Never
// throws; allocates the rig in this process only once it has arrived whole.
io::LoadResult load_isolated(const std::string& path, const io::LoadOptions& options, const ImportLimits& limits);

}  // namespace app
