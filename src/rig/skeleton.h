#pragma once
// The joint hierarchy of a rig as flat arrays in depth-first pre-order (parents before children).

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "rig/transform.h"

namespace rig {

// Per-joint facts about where a joint came from.
enum JointFlags : uint8_t {
  kJointIsBone = 1 << 0,        // the file binds vertices to it (an aiBone / glTF skin joint)
  kJointBindFromFile = 1 << 1,  // inverse_bind comes from the file's offset matrix
  kJointSynthetic = 1 << 2,     // made by rigscope: a bone that names no node in the file
};

// Joints in depth-first pre-order: parents[i] < i, roots have -1, and every joint's subtree is
// the contiguous run of joints that starts at it (what the tree printers rely on). "Model space"
// is the space of the file's root node. All arrays have joint_count() entries.
struct Skeleton {
  std::vector<std::string> names;
  std::vector<int32_t> parents;
  // The node's own local transform in the file: what a joint without animation keys shows.
  std::vector<glm::mat4> rest_local;
  // rest_local split into T, R, S; supplies the components a clip does not animate.
  std::vector<Transform> rest_trs;
  // Maps model space to the joint's space at bind time (Assimp's offset matrix, corrected by the
  // mesh node's transform). A joint without one is bound where its parent is bound, moved by its
  // own rest_local: the inverse of (parent's bind model matrix x rest_local), which is the
  // inverse of its rest model matrix only where its ancestors are bound at their rest pose.
  std::vector<glm::mat4> inverse_bind;
  std::vector<uint8_t> flags;

  int joint_count() const { return static_cast<int>(parents.size()); }
  bool is_bone(int joint) const { return (flags[joint] & kJointIsBone) != 0; }
};

// Returns an empty string when the arrays have equal sizes, every parent index precedes its
// child, every subtree is contiguous (depth-first pre-order) and every matrix is finite;
// otherwise a sentence naming the first problem found.
std::string validate(const Skeleton& skeleton);

// Fills `model` (joint_count() entries, caller-owned) with the rest pose in model space by one
// forward pass over rest_local.
void rest_model_matrices(const Skeleton& skeleton, std::vector<glm::mat4>* model);

// Returns the bind-time position of every joint in model space: the translation of
// inverse(inverse_bind). A singular inverse bind yields the joint's rest position instead.
std::vector<glm::vec3> bind_joint_positions(const Skeleton& skeleton);

// Returns the index of the first joint called `name`, or -1. For the load step and the command
// line only: nothing per frame looks joints up by name.
int find_joint(const Skeleton& skeleton, const std::string& name);

}  // namespace rig
