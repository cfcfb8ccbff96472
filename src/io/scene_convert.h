#pragma once
// Internal to src/io: the conversion of an already imported Assimp scene, exposed for the loader,
// the tests and the fuzzers. Assimp's type is only forward-declared here.

#include <string>

#include "io/load.h"

struct aiScene;

namespace io {

// Converts `scene` into a rig whose source is `source`: joints in parent-before-child order,
// meshes in model space with every authored influence and their base-colour textures, clips with
// key times in seconds. Texture files the scene names (not embedded) are looked for in
// `texture_folder` (the model's folder, absolute) and listed in the rig's source_files when
// read; with an empty folder none is read and each is a `texture.missing` warning. Returns an
// error instead of a rig when the scene has no root node or the result fails rig::validate.
// Never throws.
LoadResult convert_scene(const aiScene& scene, const std::string& source, const std::string& texture_folder = {});

}  // namespace io
