#include "rig/skeleton.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace rig {

std::string validate(const Skeleton& s) {
  const size_t n = s.parents.size();
  if (s.names.size() != n || s.rest_local.size() != n || s.rest_trs.size() != n || s.inverse_bind.size() != n ||
      s.flags.size() != n)
    return "skeleton arrays have different sizes";
  // The path from a root to the previous joint. In depth-first pre-order a joint's parent is on
  // it: a parent that has been popped off already had its subtree closed by another branch.
  std::vector<int32_t> path;
  path.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const int32_t parent = s.parents[i];
    if (parent >= static_cast<int32_t>(i) || parent < -1)
      return "joint " + std::to_string(i) + " ('" + s.names[i] + "') has parent " + std::to_string(parent) +
             ", which does not precede it";
    while (!path.empty() && path.back() != parent) path.pop_back();
    if (parent >= 0 && path.empty())
      return "joint " + std::to_string(i) + " ('" + s.names[i] + "') is a child of joint " + std::to_string(parent) +
             " ('" + s.names[static_cast<size_t>(parent)] + "') but follows joint " + std::to_string(i - 1) + " ('" +
             s.names[i - 1] + "') outside that joint's subtree: joints must be in depth-first pre-order";
    path.push_back(static_cast<int32_t>(i));
    if (!is_finite(s.rest_local[i]) || !is_finite(s.inverse_bind[i]))
      return "joint '" + s.names[i] + "' has a non-finite matrix";
  }
  return {};
}

void rest_model_matrices(const Skeleton& s, std::vector<glm::mat4>* model) {
  const int n = s.joint_count();
  model->resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int p = s.parents[i];
    (*model)[i] = p < 0 ? s.rest_local[i] : (*model)[p] * s.rest_local[i];
  }
}

std::vector<glm::vec3> bind_joint_positions(const Skeleton& s) {
  std::vector<glm::mat4> rest;
  rest_model_matrices(s, &rest);
  std::vector<glm::vec3> out(rest.size());
  for (size_t i = 0; i < rest.size(); ++i) {
    const glm::mat4& ib = s.inverse_bind[i];
    const float det = glm::determinant(ib);
    if (std::isfinite(det) && std::fabs(det) > 1e-20f) {
      out[i] = glm::vec3(glm::inverse(ib)[3]);
    } else {
      out[i] = glm::vec3(rest[i][3]);
    }
  }
  return out;
}

int find_joint(const Skeleton& s, const std::string& name) {
  for (int i = 0; i < s.joint_count(); ++i)
    if (s.names[i] == name) return i;
  return -1;
}

}  // namespace rig
