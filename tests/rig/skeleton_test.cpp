#include "rig/skeleton.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "rig/clip_fixture.h"
#include "test_math.h"

namespace {

TEST(Skeleton, ValidChainPasses) { EXPECT_EQ(rig::validate(fixture::chain(4)), ""); }

TEST(Skeleton, ValidateRejectsBadInput) {
  rig::Skeleton child_first = fixture::chain(3);
  child_first.parents[1] = 2;
  EXPECT_NE(rig::validate(child_first), "");

  rig::Skeleton self_parent = fixture::chain(2);
  self_parent.parents[1] = 1;
  EXPECT_NE(rig::validate(self_parent), "");

  rig::Skeleton sizes = fixture::chain(3);
  sizes.names.pop_back();
  EXPECT_NE(rig::validate(sizes), "");

  rig::Skeleton nan = fixture::chain(2);
  nan.inverse_bind[1][0][0] = std::nanf("");
  EXPECT_NE(rig::validate(nan), "");

  EXPECT_EQ(rig::validate(rig::Skeleton{}), "");  // an empty skeleton is valid
}

TEST(Skeleton, RestModelMatricesAccumulateParents) {
  std::vector<glm::mat4> model;
  rig::rest_model_matrices(fixture::chain(4), &model);
  ASSERT_EQ(model.size(), 4u);
  EXPECT_TRUE(testing_math::near_vec3(glm::vec3(model[3][3]), glm::vec3(3, 0, 0), 1e-6f));
}

TEST(Skeleton, BindPositionsComeFromInverseBindMatrices) {
  rig::Skeleton s = fixture::chain(3);
  s.inverse_bind[2] = glm::inverse(glm::translate(glm::mat4(1.0f), glm::vec3(7, 1, 0)));
  const std::vector<glm::vec3> p = rig::bind_joint_positions(s);
  EXPECT_TRUE(testing_math::near_vec3(p[1], glm::vec3(1, 0, 0), 1e-6f));
  EXPECT_TRUE(testing_math::near_vec3(p[2], glm::vec3(7, 1, 0), 1e-5f));
  s.inverse_bind[1] = glm::mat4(0.0f);  // singular: falls back to the rest position
  EXPECT_TRUE(testing_math::near_vec3(rig::bind_joint_positions(s)[1], glm::vec3(1, 0, 0), 1e-6f));
}

TEST(Skeleton, FindJointByName) {
  const rig::Skeleton s = fixture::chain(3);
  EXPECT_EQ(rig::find_joint(s, "j2"), 2);
  EXPECT_EQ(rig::find_joint(s, "nope"), -1);
}

}  // namespace
