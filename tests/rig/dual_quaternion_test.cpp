// Splitting skinning matrices into a stretch and a rigid dual quaternion: every kind of matrix a
// file gives (rigid, uniformly and non-uniformly scaled, sheared, mirrored, singular, broken)
// comes back as R S | t, and the split says which kind it was.

#include "rig/dual_quaternion.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "rig/joint_matrix.h"
#include "test_math.h"

namespace {

glm::mat4 rigid(float degrees, const glm::vec3& axis, const glm::vec3& t) {
  glm::mat4 m = glm::mat4_cast(glm::angleAxis(glm::radians(degrees), glm::normalize(axis)));
  m[3] = glm::vec4(t, 1.0f);
  return m;
}

// What a split must give back: the matrix itself (3x4 part) and a unit rotation.
void expect_reproduces(const glm::mat4& m, const rig::DualQuatJoint& j) {
  EXPECT_NEAR(glm::length(j.real), 1.0f, 1e-6f);
  const glm::mat4 back = testing_math::joint_matrix(j);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(back[c][r], m[c][r], 2e-5f) << c << " " << r;
}

TEST(DualQuaternionSplit, ARigidMatrixIsItsOwnRotationWithNoStretch) {
  const glm::mat4 m = rigid(130.0f, {1, 2, -0.5f}, {0.3f, -2.0f, 5.0f});
  rig::DualQuatJoint j;
  EXPECT_EQ(rig::split_skinning_matrix(m, &j), rig::Stretch::kNone);
  expect_reproduces(m, j);
  EXPECT_EQ(j.stretch0, glm::vec4(1, 1, 1, 0));
  EXPECT_EQ(j.stretch1, glm::vec4(0.0f));
}

TEST(DualQuaternionSplit, UniformNonUniformShearedAndMirroredMatricesAreNamedAndReproduced) {
  const glm::mat4 r = rigid(70.0f, {0.2f, 1, 0.4f}, {1, 2, 3});
  rig::DualQuatJoint j;
  const glm::mat4 uniform = r * glm::scale(glm::mat4(1.0f), glm::vec3(2.5f));
  EXPECT_EQ(rig::split_skinning_matrix(uniform, &j), rig::Stretch::kUniform);
  expect_reproduces(uniform, j);
  EXPECT_NEAR(j.stretch0.x, 2.5f, 1e-5f);
  const glm::mat4 squash = r * glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 0.5f, 2.0f));
  EXPECT_EQ(rig::split_skinning_matrix(squash, &j), rig::Stretch::kNonUniform);
  expect_reproduces(squash, j);
  glm::mat4 shear(1.0f);
  shear[1][0] = 0.6f;  // x += 0.6 y
  const glm::mat4 sheared = r * shear;
  EXPECT_EQ(rig::split_skinning_matrix(sheared, &j), rig::Stretch::kNonUniform);
  expect_reproduces(sheared, j);
  const glm::mat4 mirror = r * glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f));
  EXPECT_EQ(rig::split_skinning_matrix(mirror, &j), rig::Stretch::kNonUniform);
  expect_reproduces(mirror, j);
}

// A joint scaled to nothing (how files hide a part) has no polar decomposition's unique
// rotation; any rotation with a zero stretch reproduces it, so the vertex lands on the joint.
TEST(DualQuaternionSplit, ASingularMatrixIsReproducedAndABrokenOneGivesTheIdentity) {
  rig::DualQuatJoint j;
  glm::mat4 zero = rigid(40.0f, {0, 0, 1}, {4, 5, 6}) * glm::scale(glm::mat4(1.0f), glm::vec3(0.0f));
  EXPECT_EQ(rig::split_skinning_matrix(zero, &j), rig::Stretch::kNonUniform);
  expect_reproduces(zero, j);
  const glm::mat4 flat = rigid(40.0f, {0, 1, 1}, {1, 0, 0}) * glm::scale(glm::mat4(1.0f), glm::vec3(1, 1, 0));
  EXPECT_EQ(rig::split_skinning_matrix(flat, &j), rig::Stretch::kNonUniform);
  expect_reproduces(flat, j);
  glm::mat4 broken(1.0f);
  broken[2][1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(rig::split_skinning_matrix(broken, &j), rig::Stretch::kNonUniform);
  expect_reproduces(glm::mat4(1.0f), j);
}

// Rotations of 180 degrees and more: the quaternion found may have either sign, and the split
// must still reproduce the matrix (the blend flips signs per vertex, not here).
TEST(DualQuaternionSplit, HalfTurnsAndNearHalfTurnsAreReproduced) {
  rig::DualQuatJoint j;
  for (float deg : {179.0f, 180.0f, 181.0f, 359.0f})
    for (const glm::vec3& axis : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(1, 1, 1)}) {
      const glm::mat4 m = rigid(deg, axis, {-1, 0.5f, 2});
      EXPECT_EQ(rig::split_skinning_matrix(m, &j), rig::Stretch::kNone) << deg;
      expect_reproduces(m, j);
    }
}

}  // namespace
