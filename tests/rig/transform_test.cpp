#include "rig/transform.h"

#include <cmath>

#include <gtest/gtest.h>

#include "test_math.h"

namespace {

TEST(Transform, ComposesTranslationRotationScaleInThatOrder) {
  rig::Transform t;
  t.translation = glm::vec3(1, 2, 3);
  t.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
  t.scale = glm::vec3(2, 1, 1);
  const glm::vec3 p = glm::vec3(rig::to_matrix(t) * glm::vec4(1, 0, 0, 1));
  // Scale x by 2, rotate +X onto +Y, then translate.
  EXPECT_TRUE(testing_math::near_vec3(p, glm::vec3(1, 4, 3), 1e-5f));
}

TEST(Transform, DecomposeInvertsCompose) {
  rig::Transform t;
  t.translation = glm::vec3(-4, 0.5f, 9);
  t.rotation = glm::angleAxis(1.1f, glm::normalize(glm::vec3(1, -2, 0.5f)));
  t.scale = glm::vec3(0.5f, 3, 1.5f);
  rig::Transform back;
  ASSERT_TRUE(rig::decompose(rig::to_matrix(t), &back));
  EXPECT_TRUE(testing_math::near_vec3(back.translation, t.translation, 1e-5f));
  EXPECT_TRUE(testing_math::near_vec3(back.scale, t.scale, 1e-5f));
  EXPECT_TRUE(testing_math::same_rotation(back.rotation, t.rotation, 1e-5f));
}

TEST(Transform, DecomposeFoldsAMirrorIntoScaleX) {
  glm::mat4 m(1.0f);
  m[0][0] = -1.0f;
  rig::Transform t;
  ASSERT_TRUE(rig::decompose(m, &t));
  EXPECT_TRUE(testing_math::near_mat4(rig::to_matrix(t), m, 1e-5f));
}

TEST(Transform, DecomposeRejectsSingularAndNonFiniteMatrices) {
  rig::Transform t;
  glm::mat4 zero_scale(1.0f);
  zero_scale[1] = glm::vec4(0.0f);
  EXPECT_FALSE(rig::decompose(zero_scale, &t));
  EXPECT_TRUE(testing_math::near_mat4(rig::to_matrix(t), glm::mat4(1.0f), 0.0f));
  glm::mat4 nan(1.0f);
  nan[3][0] = std::nanf("");
  EXPECT_FALSE(rig::decompose(nan, &t));
  EXPECT_FALSE(rig::is_finite(nan));
  EXPECT_TRUE(rig::is_finite(glm::mat4(1.0f)));
}

}  // namespace
