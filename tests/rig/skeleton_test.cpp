#include "rig/skeleton.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "rig/clip_fixture.h"
#include "test_math.h"

namespace {

TEST(Skeleton, ValidChainPasses) {
  EXPECT_EQ(rig::validate(fixture::chain(4)), "");
}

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

// A chain of `parents.size()` joints re-parented as given: the matrices stay valid, only the
// order of the tree is under test.
rig::Skeleton with_parents(const std::vector<int32_t>& parents) {
  rig::Skeleton s = fixture::chain(static_cast<int>(parents.size()));
  s.parents = parents;
  return s;
}

TEST(Skeleton, ValidateAcceptsDepthFirstPreOrder) {
  EXPECT_EQ(rig::validate(with_parents({-1, 0, 1, 1, 0, 4})), "");  // two branches, each contiguous
  EXPECT_EQ(rig::validate(with_parents({-1, 0, 1, 2, 0})), "");     // back up three levels at once
  EXPECT_EQ(rig::validate(with_parents({-1, 0, -1, 2, 2})), "");    // two trees one after the other
  EXPECT_EQ(rig::validate(with_parents({-1, -1, -1})), "");         // roots only
}

TEST(Skeleton, ValidateRejectsASubtreeThatIsNotContiguous) {
  // Joint 3 goes back under joint 1 after joint 2 has started another branch of the root.
  const std::string e = rig::validate(with_parents({-1, 0, 0, 1}));
  EXPECT_NE(e.find("joint 3 ('j3') is a child of joint 1 ('j1')"), std::string::npos) << e;
  EXPECT_NE(e.find("depth-first pre-order"), std::string::npos) << e;
  // A joint of the first tree after a second root.
  EXPECT_NE(rig::validate(with_parents({-1, 0, -1, 1})), "");
  // The demo mannequin's old order: the right arm (under the chest, joint 2) after the left leg.
  EXPECT_NE(rig::validate(with_parents({-1, 0, 1, 2, 2, 4, 5, 0, 7, 8, 2, 10, 11, 0, 13, 14})), "");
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
