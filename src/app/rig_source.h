#pragma once
// Where a rig comes from on the command line: a file path, or "demo:NAME" for a built-in rig.

#include <string>

#include "io/load.h"

namespace app {

// The rig used when no file is given.
inline constexpr const char* kDefaultSource = "demo:arm";

// Loads `source`: "demo:NAME" builds a demo rig (see rig::make_demo_rig), "synthetic:VxJ" a
// benchmark rig of about V vertices and J joints (rig::make_synthetic_rig), anything else is read
// as a file through io::load_rig. Fails with a reason for an unknown name or a bad file.
io::LoadResult load_source(const std::string& source, const io::LoadOptions& options = {});

}  // namespace app
