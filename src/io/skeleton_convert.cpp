// Node tree and skeleton: which nodes become joints, and their rest and bind transforms.

#include <cmath>
#include <unordered_set>

#include <assimp/scene.h>

#include "io/assimp_util.h"
#include "io/convert_context.h"
#include "io/export_names.h"
#include "rig/plural.h"

namespace io::detail {

namespace {

bool invertible(const glm::mat4& m) {
  const float det = glm::determinant(m);
  return std::isfinite(det) && std::fabs(det) > 1e-20f && rig::is_finite(m);
}

float max_abs_difference(const glm::mat4& a, const glm::mat4& b) {
  float d = 0.0f;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) d = std::fmax(d, std::fabs(a[c][r] - b[c][r]));
  return d;
}

float max_abs(const glm::mat4& a) {
  return max_abs_difference(a, glm::mat4(0.0f));
}

// The joint's own name when rigscope's export had to make it unique and the format kept it as
// node metadata (io::kOriginalNameKey); otherwise the node's name.
std::string joint_name(const aiNode& node) {
  aiString own;
  if (node.mMetaData && node.mMetaData->Get(kOriginalNameKey, own)) return to_string(own);
  return to_string(node.mName);
}

}  // namespace

void collect_nodes(ConvertContext* ctx) {
  const aiScene& scene = *ctx->scene;
  ctx->mesh_node.assign(scene.mNumMeshes, -1);
  if (!scene.mRootNode) return;
  struct Item {
    const aiNode* node;
    int parent;
  };
  std::vector<Item> stack{{scene.mRootNode, -1}};
  int duplicates = 0, instances = 0, bad_mesh_refs = 0;
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    const int index = static_cast<int>(ctx->nodes.size());
    const glm::mat4 local = to_glm(item.node->mTransformation);
    const glm::mat4 global = item.parent < 0 ? local : ctx->nodes[item.parent].global * local;
    ctx->nodes.push_back({item.node, item.parent, global, -1});
    if (!ctx->node_by_name.emplace(to_string(item.node->mName), index).second) ++duplicates;
    for (unsigned k = 0; k < item.node->mNumMeshes; ++k) {
      const unsigned m = item.node->mMeshes[k];
      if (m >= scene.mNumMeshes) {
        ++bad_mesh_refs;
      } else if (ctx->mesh_node[m] < 0) {
        ctx->mesh_node[m] = index;
      } else {
        ++instances;
      }
    }
    // Children pushed last-first so that they are visited in file order.
    for (unsigned c = item.node->mNumChildren; c-- > 0;)
      if (item.node->mChildren[c]) stack.push_back({item.node->mChildren[c], index});
  }
  if (duplicates > 0)
    ctx->warn("nodes.duplicate_name", rig::counted(duplicates, "node shares", "nodes share") +
                                          " a name with an earlier node; bones and channels bind to the first");
  if (instances > 0)
    ctx->warn("mesh.instanced", rig::counted(instances, "extra mesh instance is", "extra mesh instances are") +
                                    " ignored: each mesh is shown at its first node");
  if (bad_mesh_refs > 0)
    ctx->warn("nodes.bad_mesh",
              rig::counted(bad_mesh_refs, "node mesh reference points", "node mesh references point") +
                  " past the mesh list");
}

void build_skeleton(ConvertContext* ctx) {
  const aiScene& scene = *ctx->scene;
  const size_t node_count = ctx->nodes.size();
  std::vector<uint8_t> needed(node_count, 0), bone(node_count, 0);
  std::vector<std::string> synthetic;  // bone names with no node, in first-seen order
  std::unordered_set<std::string> synthetic_seen;

  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    if (!mesh) continue;
    if (mesh->mNumBones == 0) {
      if (ctx->mesh_node[m] >= 0) needed[ctx->mesh_node[m]] = 1;
      continue;
    }
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const aiBone* ab = mesh->mBones[b];
      if (!ab) continue;
      const std::string name = to_string(ab->mName);
      auto it = ctx->node_by_name.find(name);
      if (it != ctx->node_by_name.end()) {
        needed[it->second] = 1;
        bone[it->second] = 1;
      } else if (synthetic_seen.insert(name).second) {
        synthetic.push_back(name);
      }
    }
  }
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    const aiAnimation* anim = scene.mAnimations[a];
    if (!anim) continue;
    for (unsigned c = 0; c < anim->mNumChannels; ++c) {
      if (!anim->mChannels[c]) continue;
      auto it = ctx->node_by_name.find(to_string(anim->mChannels[c]->mNodeName));
      if (it != ctx->node_by_name.end()) needed[it->second] = 1;
    }
  }
  // Ancestors of joints are joints, so that model space stays the root node's space.
  for (size_t i = node_count; i-- > 0;)
    if (needed[i] && ctx->nodes[i].parent >= 0) needed[ctx->nodes[i].parent] = 1;

  rig::Skeleton& s = ctx->rig.skeleton;
  auto add_joint = [&](const std::string& name, int parent, const glm::mat4& rest, uint8_t flags) {
    const int j = s.joint_count();
    s.names.push_back(name);
    s.parents.push_back(parent);
    s.rest_local.push_back(rest);
    s.rest_trs.emplace_back();
    s.inverse_bind.push_back(glm::mat4(1.0f));
    s.flags.push_back(flags);
    ctx->joint_by_name.emplace(name, j);
    return j;
  };
  for (size_t i = 0; i < node_count; ++i) {
    if (!needed[i]) continue;
    NodeInfo& n = ctx->nodes[i];
    const int parent = n.parent >= 0 ? ctx->nodes[n.parent].joint : -1;
    // Bound by the node's name, shown by the joint's own.
    n.joint = add_joint(to_string(n.node->mName), parent, to_glm(n.node->mTransformation),
                        static_cast<uint8_t>(bone[i] ? rig::kJointIsBone : 0));
    s.names[static_cast<size_t>(n.joint)] = joint_name(*n.node);
  }
  for (const std::string& name : synthetic)
    add_joint(name, -1, glm::mat4(1.0f), rig::kJointIsBone | rig::kJointSynthetic);
  if (!synthetic.empty()) {
    std::string list;
    for (size_t k = 0; k < synthetic.size() && k < 5; ++k) list += (k ? ", '" : "'") + synthetic[k] + "'";
    if (synthetic.size() > 5) list += ", ...";
    ctx->warn(
        "bones.no_node",
        rig::counted(synthetic.size(), "bone names", "bones name") + " no node (" + list +
            (synthetic.size() == 1 ? "): kept as a joint fixed at its bind pose so that its weights still count"
                                   : "): kept as joints fixed at their bind pose so that their weights still count"));
  }

  // Inverse binds from the offset matrices: Assimp's offset maps the mesh's own space to the
  // bone at bind time, so with mesh positions taken to model space it becomes offset * inverse(M).
  const int joints = s.joint_count();
  std::vector<uint8_t> has_bind(static_cast<size_t>(joints), 0);
  int inconsistent = 0, bad_offsets = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    if (!mesh || mesh->mNumBones == 0) continue;
    const glm::mat4 node_to_model = ctx->mesh_node[m] >= 0 ? ctx->nodes[ctx->mesh_node[m]].global : glm::mat4(1.0f);
    const glm::mat4 model_to_mesh = invertible(node_to_model) ? glm::inverse(node_to_model) : glm::mat4(1.0f);
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const aiBone* ab = mesh->mBones[b];
      if (!ab) continue;
      const int j = ctx->joint_by_name.at(to_string(ab->mName));
      const glm::mat4 ib = to_glm(ab->mOffsetMatrix) * model_to_mesh;
      if (!invertible(ib)) {
        ++bad_offsets;
        continue;
      }
      if (!has_bind[j]) {
        s.inverse_bind[j] = ib;
        has_bind[j] = 1;
        s.flags[j] |= rig::kJointBindFromFile;
      } else if (max_abs_difference(s.inverse_bind[j], ib) > 1e-4f * (1.0f + max_abs(ib))) {
        ++inconsistent;
      }
    }
  }
  if (bad_offsets > 0)
    ctx->warn("bind.singular",
              rig::counted(bad_offsets,
                           "bone offset matrix is singular or not finite: that joint takes its bind from the hierarchy",
                           "bone offset matrices are singular or not finite: those joints take their bind from the "
                           "hierarchy"));
  if (inconsistent > 0)
    ctx->warn("bind.inconsistent", rig::counted(inconsistent, "bone is", "bones are") +
                                       " bound differently by different meshes; the first mesh's binding is used");

  // Synthetic joints rest where they were bound.
  for (int j = 0; j < joints; ++j)
    if ((s.flags[j] & rig::kJointSynthetic) && has_bind[j]) s.rest_local[j] = glm::inverse(s.inverse_bind[j]);

  // Joints without an offset matrix take their bind from the bind pose of their parent and their
  // own rest local transform (one forward pass, parents first).
  std::vector<glm::mat4> bind_model(static_cast<size_t>(joints));
  for (int j = 0; j < joints; ++j) {
    const int p = s.parents[j];
    if (has_bind[j]) {
      bind_model[j] = glm::inverse(s.inverse_bind[j]);
    } else {
      bind_model[j] = p < 0 ? s.rest_local[j] : bind_model[p] * s.rest_local[j];
      s.inverse_bind[j] = invertible(bind_model[j]) ? glm::inverse(bind_model[j]) : glm::mat4(1.0f);
    }
  }

  int bad_rest = 0;
  for (int j = 0; j < joints; ++j) {
    if (!rig::decompose(s.rest_local[j], &s.rest_trs[j])) {
      ++bad_rest;
      s.rest_local[j] = glm::mat4(1.0f);
    }
  }
  if (bad_rest > 0)
    ctx->warn("joint.singular_rest", rig::counted(bad_rest, "joint has", "joints have") +
                                         " a singular or non-finite rest transform: replaced by the identity");

  std::vector<glm::mat4> rest_model;
  rig::rest_model_matrices(s, &rest_model);
  int differs = 0;
  for (int j = 0; j < joints; ++j)
    if (has_bind[j] && max_abs_difference(rest_model[j], bind_model[j]) > 1e-3f * (1.0f + max_abs(bind_model[j])))
      ++differs;
  if (differs > 0)
    ctx->warn("pose.rest_differs",
              rig::counted(differs, "bone rests (node transform)", "bones rest (node transforms)") +
                  " elsewhere than where the meshes were bound; "
                  "the bind pose comes from the offset matrices");
}

}  // namespace io::detail
