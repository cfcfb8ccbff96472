#include "rig/candidates.h"

#include <glm/geometric.hpp>

namespace rig {

const char* to_string(Candidates candidates) {
  return candidates == Candidates::kBones ? "bones" : "all";
}

std::vector<uint32_t> candidate_joints(const Skeleton& skeleton, Candidates which) {
  std::vector<uint32_t> out;
  const int n = skeleton.joint_count();
  if (which == Candidates::kBones)
    for (int j = 0; j < n; ++j)
      if (skeleton.is_bone(j)) out.push_back(static_cast<uint32_t>(j));
  if (out.empty())
    for (int j = 0; j < n; ++j) out.push_back(static_cast<uint32_t>(j));
  return out;
}

CandidateSet make_candidates(const Skeleton& skeleton, Candidates which) {
  CandidateSet c;
  c.joints = candidate_joints(skeleton, which);
  const std::vector<glm::vec3> all = bind_joint_positions(skeleton);
  c.positions.reserve(c.joints.size());
  for (uint32_t j : c.joints) c.positions.push_back(all[j]);
  // Children lists from the parent array (parents come before their children).
  const int n = skeleton.joint_count();
  std::vector<uint32_t> child_first(static_cast<size_t>(n) + 1, 0), children;
  for (int j = 0; j < n; ++j)
    if (skeleton.parents[static_cast<size_t>(j)] >= 0)
      ++child_first[static_cast<size_t>(skeleton.parents[static_cast<size_t>(j)]) + 1];
  for (int j = 0; j < n; ++j) child_first[static_cast<size_t>(j) + 1] += child_first[static_cast<size_t>(j)];
  children.resize(child_first[static_cast<size_t>(n)]);
  std::vector<uint32_t> fill(child_first.begin(), child_first.end() - 1);
  for (int j = 0; j < n; ++j)
    if (const int p = skeleton.parents[static_cast<size_t>(j)]; p >= 0)
      children[fill[static_cast<size_t>(p)]++] = static_cast<uint32_t>(j);
  c.segment_first.reserve(c.joints.size() + 1);
  c.segment_first.push_back(0);
  for (uint32_t j : c.joints) {
    const glm::vec3 at = all[j];
    const size_t before = c.segment_start.size();
    for (uint32_t k = child_first[j]; k < child_first[j + 1]; ++k) {
      const glm::vec3 axis = all[children[k]] - at;
      if (glm::dot(axis, axis) > 0.0f) {
        c.segment_start.push_back(at);
        c.segment_axis.push_back(axis);
      }
    }
    if (c.segment_start.size() == before) {
      const int p = skeleton.parents[j];
      c.segment_start.push_back(at);
      c.segment_axis.push_back(p >= 0 ? at - all[static_cast<size_t>(p)] : glm::vec3(0.0f));
    }
    c.segment_first.push_back(static_cast<uint32_t>(c.segment_start.size()));
  }
  return c;
}

}  // namespace rig
