#include "rig/skeleton.h"

#include <cmath>

namespace rig {

std::string validate(const Skeleton& s) {
  const size_t n = s.parents.size();
  if (s.names.size() != n || s.rest_local.size() != n || s.rest_trs.size() != n ||
      s.inverse_bind.size() != n || s.flags.size() != n)
    return "skeleton arrays have different sizes";
  for (size_t i = 0; i < n; ++i) {
    if (s.parents[i] >= static_cast<int32_t>(i) || s.parents[i] < -1)
      return "joint " + std::to_string(i) + " ('" + s.names[i] + "') has parent " +
             std::to_string(s.parents[i]) + ", which does not precede it";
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
