#include "session/joint_rows.h"

namespace session {

void all_joint_rows(const rig::Skeleton& s, JointRows* out) {
  const int n = s.joint_count();
  out->joints.resize(static_cast<size_t>(n));
  out->depths.resize(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) {
    const int parent = s.parents[static_cast<size_t>(j)];
    out->joints[static_cast<size_t>(j)] = j;
    out->depths[static_cast<size_t>(j)] = parent < 0 ? 0 : out->depths[static_cast<size_t>(parent)] + 1;
  }
}

void deforming_joint_rows(const rig::Skeleton& s, const std::vector<uint32_t>& weighted, JointRows* out) {
  out->joints.clear();
  out->depths.clear();
  const size_t n = static_cast<size_t>(s.joint_count());
  // Per joint, the depth its deforming children are drawn at: its own row's depth + 1 when it has
  // a row, else what its parent passes down (parents come first, so one forward pass).
  std::vector<int> child_depth(n, 0);
  for (size_t j = 0; j < n; ++j) {
    const int parent = s.parents[j];
    const int depth = parent < 0 ? 0 : child_depth[static_cast<size_t>(parent)];
    const bool deforms = j < weighted.size() && weighted[j] > 0;
    child_depth[j] = deforms ? depth + 1 : depth;
    if (!deforms) continue;
    out->joints.push_back(static_cast<int>(j));
    out->depths.push_back(depth);
  }
}

}  // namespace session
