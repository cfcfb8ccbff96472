#pragma once
// Reading a model file in a child process, so that a crash, a runaway allocation or an endless
// loop inside Assimp (which this project cannot patch) costs a message instead of the editor or
// the CLI. The child is the rigscope-import helper (fork, then exec: a fresh process, so that
// no lock a parent thread held at the fork is inherited held), or a plain fork when no helper
// is found. It converts the file with io::load_rig and hands the rig back through a pipe
// (rig/rig_codec.h); the parent enforces the time limit, the child its memory limit.

#include <cstddef>
#include <string>

#include "io/load.h"

namespace session {

// How long and how much memory one import may take.
struct ImportLimits {
  double timeout_s = 15.0;   // wall-clock seconds until the child is killed
  size_t memory_mib = 6144;  // address space the child may add to what it inherits, MiB
};

// Loads `path` like io::load_rig, in a forked child under `limits`. The result is the child's
// (its rig or its reason), or a reason naming what went wrong with the child: killed by a signal
// (a crash in the importer), over the time limit, out of memory, or a broken hand-over. Never
// throws; allocates the rig in this process only once it has arrived whole.
io::LoadResult load_isolated(const std::string& path, const io::LoadOptions& options, const ImportLimits& limits);

// The import itself, as the child runs it: limits this process's address space to what it maps
// now plus `memory_mib`, loads `path`, writes the answer load_isolated reads to `fd`, and exits
// (status 0, or 3 when the answer could not be written). The whole of rigscope-import's main.
[[noreturn]] void serve_import(int fd, const std::string& path, const io::LoadOptions& options, size_t memory_mib);

// The helper load_isolated executes: $RIGSCOPE_IMPORT_HELPER, else rigscope-import beside the
// running executable, else the one this build made; empty when none is executable (load_isolated
// then forks without exec).
std::string import_helper_path();

}  // namespace session
