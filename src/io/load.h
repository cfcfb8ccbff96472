#pragma once
// Loading a model file into a rig::Rig through Assimp. No Assimp type appears in this header.

#include <optional>
#include <string>

#include "rig/rig.h"

namespace io {

// Import settings a user can change.
struct LoadOptions {
  // Keep FBX pivot helper nodes ($AssimpFbx$_...) as non-deforming joints instead of folding
  // them into their owners. The pose is the same either way.
  bool preserve_fbx_pivots = false;
};

// The outcome of a load: a rig, or a sentence saying why there is none.
struct LoadResult {
  std::optional<rig::Rig> rig;
  std::string error;  // empty on success
  bool ok() const { return rig.has_value(); }
};

// Reads `path` with Assimp (no post-processing, so that every weight is kept; Collada joints by
// their human names; no mesh made up for a file that has none; FBX curves that hold a node at
// rest kept, so a bind-pose clip is not lost) and converts the scene once into a rig; a joint
// whose node carries io::kOriginalNameKey takes that name (rigscope's assbin exports keep names
// they had to make unique there). Fails with a reason when the file cannot be opened, Assimp
// refuses it, or the converted data is inconsistent; problems that still leave a usable rig
// become warnings on it. Never throws.
LoadResult load_rig(const std::string& path, const LoadOptions& options = {});

}  // namespace io
