#include "rig/euler.h"

#include <cmath>

namespace rig {

glm::vec3 euler_xyz_degrees(const glm::quat& q) {
  // From the matrix of R = Rz * Ry * Rx: row 2 is (-sin y, sin x cos y, cos x cos y), column 0
  // is (cos y cos z, cos y sin z, -sin y). glm's matrices are column-major: m[column][row].
  const glm::mat3 m = glm::mat3_cast(glm::normalize(q));
  const float cos_y = std::sqrt(m[0][0] * m[0][0] + m[0][1] * m[0][1]);
  const float y = std::atan2(-m[0][2], cos_y);
  float x, z;
  if (cos_y > 1e-6f) {
    x = std::atan2(m[1][2], m[2][2]);
    z = std::atan2(m[0][1], m[0][0]);
  } else {
    // Gimbal lock: only x - z (or x + z) is defined; z = 0 leaves R12 = -sin x, R11 = cos x.
    x = std::atan2(-m[2][1], m[1][1]);
    z = 0.0f;
  }
  return glm::degrees(glm::vec3(x, y, z));
}

glm::quat quat_from_euler_xyz_degrees(const glm::vec3& degrees) {
  const glm::vec3 r = glm::radians(degrees);
  return glm::normalize(glm::angleAxis(r.z, glm::vec3(0, 0, 1)) * glm::angleAxis(r.y, glm::vec3(0, 1, 0)) *
                        glm::angleAxis(r.x, glm::vec3(1, 0, 0)));
}

}  // namespace rig
