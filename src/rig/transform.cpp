#include "rig/transform.h"

#include <cmath>

namespace rig {

glm::mat4 to_matrix(const Transform& t) {
  const glm::mat3 r = glm::mat3_cast(t.rotation);
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(r[0] * t.scale.x, 0.0f);
  m[1] = glm::vec4(r[1] * t.scale.y, 0.0f);
  m[2] = glm::vec4(r[2] * t.scale.z, 0.0f);
  m[3] = glm::vec4(t.translation, 1.0f);
  return m;
}

bool is_finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

bool decompose(const glm::mat4& m, Transform* out) {
  *out = Transform{};
  if (!is_finite(m)) return false;
  glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
  glm::vec3 s(glm::length(c0), glm::length(c1), glm::length(c2));
  if (s.x <= 0.0f || s.y <= 0.0f || s.z <= 0.0f) return false;
  if (glm::dot(glm::cross(c0, c1), c2) < 0.0f) s.x = -s.x;
  glm::mat3 r(c0 / s.x, c1 / s.y, c2 / s.z);
  // Gram-Schmidt removes shear so that quat_cast sees an orthonormal matrix.
  r[0] = glm::normalize(r[0]);
  r[1] = glm::normalize(r[1] - glm::dot(r[0], r[1]) * r[0]);
  r[2] = glm::cross(r[0], r[1]);
  out->translation = glm::vec3(m[3]);
  out->rotation = glm::normalize(glm::quat_cast(r));
  out->scale = s;
  return true;
}

}  // namespace rig
