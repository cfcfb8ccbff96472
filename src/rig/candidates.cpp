#include "rig/candidates.h"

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
  return c;
}

}  // namespace rig
