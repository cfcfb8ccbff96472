#pragma once
// Reads a dual quaternion palette entry back as the matrix it stands for, R S | t, to check
// rig::split_skinning_matrix against the matrix it split (the product never needs the matrix).

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "rig/dual_quaternion.h"

namespace testing_math {

inline glm::mat4 joint_matrix(const rig::DualQuatJoint& j) {
  const glm::quat real(j.real.w, j.real.x, j.real.y, j.real.z);
  const glm::quat dual(j.dual.w, j.dual.x, j.dual.y, j.dual.z);
  const glm::quat t = 2.0f * (dual * glm::conjugate(real));
  glm::mat3 s;
  s[0] = glm::vec3(j.stretch0.x, j.stretch0.w, j.stretch1.x);
  s[1] = glm::vec3(j.stretch0.w, j.stretch0.y, j.stretch1.y);
  s[2] = glm::vec3(j.stretch1.x, j.stretch1.y, j.stretch0.z);
  glm::mat4 m(glm::mat3_cast(real) * s);
  m[3] = glm::vec4(t.x, t.y, t.z, 1.0f);
  return m;
}

}  // namespace testing_math
