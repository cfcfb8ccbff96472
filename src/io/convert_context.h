#pragma once
// Internal to src/io: state shared by the steps of one scene conversion (skeleton, meshes, clips).

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "rig/rig.h"

struct aiScene;
struct aiNode;

namespace io::detail {

// One node of the file's tree, in depth-first pre-order (parents before children).
struct NodeInfo {
  const aiNode* node;
  int parent;        // index into ConvertContext::nodes, -1 for the root
  glm::mat4 global;  // rest transform in model space
  int joint = -1;    // index into the skeleton, or -1 when the node is not a joint
};

// A material's base-colour texture as first looked up: `texture` indexes rig.textures, -1 when
// the material has none or it could not be used, -2 before the look-up.
struct MaterialTexture {
  int texture = -2;
  unsigned uv_channel = 0;  // the texture-coordinate set the material samples it with
};

struct ConvertContext {
  const aiScene* scene = nullptr;
  std::vector<NodeInfo> nodes;
  // First node of each name, and the joint of each name (nodes and synthetic bones). Used only
  // during conversion: nothing after load looks names up.
  std::unordered_map<std::string, int> node_by_name;
  std::unordered_map<std::string, int> joint_by_name;
  // Per mesh: the node that holds it (first instance), or -1.
  std::vector<int> mesh_node;
  rig::Rig rig;
  // Textures: the folder external texture files are looked for in (the model's; empty: none are
  // read), each material's texture, each image's texture by key ("*N" for an embedded image, the
  // absolute path of a file; -1 when it failed), and the bytes of RGBA so far.
  std::string texture_folder;
  std::vector<MaterialTexture> material_texture;
  std::unordered_map<std::string, int> texture_by_key;
  uint64_t texture_bytes = 0;

  void warn(const std::string& code, const std::string& message) { rig.warnings.push_back({code, message}); }
};

// Walks the node tree and fills nodes, node_by_name and mesh_node.
void collect_nodes(ConvertContext* ctx);
// Chooses the joints (bones, animated nodes, nodes holding bone-less meshes, and their
// ancestors; bones naming no node become synthetic roots) and fills rig.skeleton.
void build_skeleton(ConvertContext* ctx);
// Converts every mesh into model space with its authored weights, its material colour and its
// base-colour texture with the texture coordinates it needs.
void convert_meshes(ConvertContext* ctx);
// Returns the index in rig.textures of material `material`'s base-colour texture (its glTF base
// colour, else its diffuse map), reading and decoding it on the first request for that image, and
// sets `*uv_channel` to the texture-coordinate set it uses. An embedded image is decoded from the
// scene; a file is looked for in texture_folder and recorded in rig.source_files once read. A
// missing, unreadable or too large image is -1 and one warning (`texture.missing`,
// `texture.unreadable`, `texture.too_large`) naming it; so is a material without a texture, silently.
int base_color_texture(ConvertContext* ctx, unsigned material, unsigned* uv_channel);
// Converts every animation into a clip on the skeleton.
void convert_clips(ConvertContext* ctx);

}  // namespace io::detail
