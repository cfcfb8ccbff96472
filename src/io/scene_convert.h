#pragma once
// Internal to src/io: the conversion of an already imported Assimp scene, exposed for the loader,
// the tests and the fuzzers. Assimp's type is only forward-declared here.

#include <string>

#include "io/load.h"

struct aiScene;

namespace io {

// Converts `scene` into a rig whose source is `source`: joints in parent-before-child order,
// meshes in model space with every authored influence, clips with key times in seconds.
// Returns an error instead of a rig when the scene has no root node or the result fails
// rig::validate. Never throws.
LoadResult convert_scene(const aiScene& scene, const std::string& source);

}  // namespace io
