#pragma once
// The names a rig's nodes and clips take in an exported scene. Assimp binds bones and animation
// channels to nodes by name, and its glTF and Collada exporters turn names into ids that must be
// unique, so names that collide or are empty are changed, deterministically; all others are kept.
// No Assimp type appears in this header.

#include <string>
#include <vector>

#include "rig/rig.h"

namespace io {

// Which id rules an export format's Assimp writer imposes beyond unique node names.
enum class IdRules {
  kPlain,    // node names unique as strings (FBX, assbin)
  kGltf,     // also: no node named like a material ("material_M"); clip names unique among
             // every id written before them (nodes, meshes, the skin, buffer views, accessors)
  kCollada,  // node names unique as Collada ids (Assimp turns a name into an xsd:ID by
             // replacing characters, so "a b" and "a_b" can meet)
};

// The node metadata key (an aiString) under which an export whose format keeps node metadata
// (assbin) stores a renamed joint's own name; load_rig gives the joint that name back.
inline constexpr const char* kOriginalNameKey = "rigscope:original_name";

// The exported names: one per joint, per mesh holder node and per clip, plus the root node's.
struct ExportNames {
  std::vector<std::string> joints;      // the rig's joint order
  std::vector<std::string> mesh_nodes;  // the node holding mesh m (identity transform)
  std::vector<std::string> clips;       // the rig's clip order
  std::string root;                     // the scene's root node, parent of the root joints
  // For each joint, true when its exported name differs from its own.
  std::vector<bool> joint_renamed;
};

// Chooses the exported names of `rig` under `rules`. Joint names that are not empty and not
// taken by an earlier joint are kept; an empty name becomes "joint_J" (J its index) and a taken
// one NAME_K with the smallest K >= 1 that is free, checked against every kept name so that no
// kept name is ever taken over. The root ("rigscope_root") and the mesh holders ("mesh_M") come
// after the joints and give way to them in the same manner. Clip names change only under kGltf:
// empty ones become "clip_C", and any that an earlier id holds, or that reads like an id Assimp
// derives from an earlier name (NAME_view, NAME_accessor_3, CLIP_2, ...), take a free NAME-K
// (NAME_K would be the id of channel K of a clip NAME).
// Never fails; the result is the same for the same rig and rules.
ExportNames export_names(const rig::Rig& rig, IdRules rules);

// The id Assimp 5.2.5's Collada writer makes of a name (its XMLIDEncode): characters outside
// [0-9A-Za-z_.-] are replaced by one of those characters, and a name not starting with a letter
// or '_' gets a '_' prefix. Bytes of 128 and above, whose replacement that writer reads from
// outside its table, all map to '\x01' here, so names differing only there count as colliding.
std::string collada_id(const std::string& name);

}  // namespace io
