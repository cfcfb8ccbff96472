#pragma once
// Internal to src/io: state shared by the steps of one scene conversion (skeleton, meshes, clips).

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

  void warn(const std::string& code, const std::string& message) { rig.warnings.push_back({code, message}); }
};

// Walks the node tree and fills nodes, node_by_name and mesh_node.
void collect_nodes(ConvertContext* ctx);
// Chooses the joints (bones, animated nodes, nodes holding bone-less meshes, and their
// ancestors; bones naming no node become synthetic roots) and fills rig.skeleton.
void build_skeleton(ConvertContext* ctx);
// Converts every mesh into model space with its authored weights.
void convert_meshes(ConvertContext* ctx);
// Converts every animation into a clip on the skeleton.
void convert_clips(ConvertContext* ctx);

}  // namespace io::detail
