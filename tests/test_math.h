#pragma once
// Float comparisons with explicit tolerances for GLM vectors, quaternions and matrices.

#include <cmath>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace testing_math {

inline std::string str(const glm::vec3& v) {
  std::ostringstream o;
  o << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return o.str();
}

inline ::testing::AssertionResult near_vec3(const glm::vec3& a, const glm::vec3& b, float tol) {
  const float d = glm::length(a - b);
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << str(a) << " and " << str(b) << " differ by " << d << " > " << tol;
}

// Quaternions q and -q are the same rotation; this compares rotations.
inline ::testing::AssertionResult same_rotation(const glm::quat& a, const glm::quat& b, float tol) {
  const float d = std::fmin(glm::length(glm::vec4(a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w)),
                            glm::length(glm::vec4(a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w)));
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "rotations (" << a.w << ", " << a.x << ", " << a.y << ", " << a.z << ") and ("
                                       << b.w << ", " << b.x << ", " << b.y << ", " << b.z << ") differ by " << d;
}

inline ::testing::AssertionResult near_mat4(const glm::mat4& a, const glm::mat4& b, float tol) {
  float d = 0.0f;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) d = std::fmax(d, std::fabs(a[c][r] - b[c][r]));
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "matrices differ by " << d << " > " << tol;
}

}  // namespace testing_math
