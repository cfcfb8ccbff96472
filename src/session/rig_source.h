#pragma once
// Where a rig comes from on the command line: a file path, or "demo:NAME" for a built-in rig.

#include <string>

#include "io/load.h"
#include "session/isolated_load.h"

namespace session {

// The rig used when no file is given.
inline constexpr const char* kDefaultSource = "demo:arm";

// Loads `source`: "demo:NAME" builds a demo rig (see rig::make_demo_rig), "synthetic:VxJ" a
// benchmark rig of about V vertices and J joints (rig::make_synthetic_rig) within the limits of
// session/size_limits.h, anything else is read as a file through io::load_rig in a child process
// under `limits` (see load_isolated). Fails with a reason for an unknown name, a synthetic size
// over a limit (before building anything), a bad file or an importer that crashed or ran away.
io::LoadResult load_source(const std::string& source, const io::LoadOptions& options = {},
                           const ImportLimits& limits = {});

}  // namespace session
