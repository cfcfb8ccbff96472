#include "io/import_settings.h"

#include <assimp/config.h>
#include <assimp/Importer.hpp>

namespace io::detail {

void apply_import_settings(Assimp::Importer* importer, bool preserve_fbx_pivots) {
  importer->SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
  importer->SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, preserve_fbx_pivots);
  // A file with a skeleton but no mesh (BVH, animation-only Collada) gets no mesh invented by
  // Assimp's SkeletonMeshBuilder: its pyramids are not the file's, and their vertices already
  // carry the root node's transform (the Collada unit) while the mesh hangs under that node,
  // so in a centimetre file they posed to another size than their bind pose.
  importer->SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
  // Keep FBX curves that hold a node at its rest value: dropping them drops the clip of a bind
  // pose (and the joints only such a curve animates) altogether.
  importer->SetPropertyBool(AI_CONFIG_IMPORT_FBX_OPTIMIZE_EMPTY_ANIMATION_CURVES, false);
}

}  // namespace io::detail
