#include "rig/pose.h"
#include "rig/pose_reference.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "rig/clip_fixture.h"
#include "rig/transform.h"
#include "test_math.h"

namespace {

const glm::vec3 kZ(0.0f, 0.0f, 1.0f);

TEST(LocalToModel, OneForwardPassOverParents) {
  // A branching tree: 0 -> 1 -> 3 and 0 -> 2.
  const int32_t parents[] = {-1, 0, 0, 1};
  const glm::mat4 t = glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0));
  const glm::mat4 r = glm::mat4_cast(glm::angleAxis(glm::half_pi<float>(), kZ));
  const glm::mat4 local[] = {r, t, t, t};
  glm::mat4 model[4];
  pose_reference::local_to_model(parents, 4, local, model);
  EXPECT_TRUE(testing_math::near_vec3(glm::vec3(model[3][3]), glm::vec3(0, 2, 0), 1e-6f));
  EXPECT_TRUE(testing_math::near_vec3(glm::vec3(model[2][3]), glm::vec3(0, 1, 0), 1e-6f));
}

TEST(Pose, RestAndBindOfABoundAtRestChainGiveIdentitySkinning) {
  const rig::Skeleton s = fixture::chain(4);
  rig::Pose pose;
  pose.reset(s, nullptr);
  for (const glm::mat4& m : pose.skinning()) EXPECT_TRUE(testing_math::near_mat4(m, glm::mat4(1.0f), 1e-6f));
  pose.evaluate_bind(s);
  for (const glm::mat4& m : pose.skinning()) EXPECT_TRUE(testing_math::near_mat4(m, glm::mat4(1.0f), 1e-6f));
}

TEST(Pose, BindPoseLocalsRebuildTheBindModelMatrices) {
  rig::Skeleton s = fixture::chain(3);
  // Bind joint 2 somewhere its rest transform does not put it.
  s.inverse_bind[2] = glm::inverse(glm::translate(glm::mat4(1.0f), glm::vec3(1, 3, 0)));
  rig::Pose pose;
  pose.reset(s, nullptr);
  pose.evaluate_bind(s);
  std::vector<glm::mat4> rebuilt(3);
  pose_reference::local_to_model(s.parents.data(), 3, pose.local().data(), rebuilt.data());
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(testing_math::near_mat4(rebuilt[i], pose.model()[i], 1e-5f));
}

TEST(Pose, EvaluateRotatesChildrenWithTheirParent) {
  const rig::Skeleton s = fixture::chain(3);
  rig::Clip c = fixture::empty_clip(3, 1.0f);
  fixture::key_rotation(&c, 1, {0.0f, 1.0f}, {glm::quat(1, 0, 0, 0), glm::angleAxis(glm::half_pi<float>(), kZ)});
  rig::Pose pose;
  pose.reset(s, &c);
  pose.evaluate(s, c, 1.0f, false);
  // Joint 1 at (1,0,0) turns 90 degrees about Z: joint 2 moves from (2,0,0) to (1,1,0).
  EXPECT_TRUE(testing_math::near_vec3(glm::vec3(pose.model()[2][3]), glm::vec3(1, 1, 0), 1e-5f));
  // The skinning matrix moves a bind-pose point at joint 2 to the same place.
  const glm::vec3 p = glm::vec3(pose.skinning()[2] * glm::vec4(2, 0, 0, 1));
  EXPECT_TRUE(testing_math::near_vec3(p, glm::vec3(1, 1, 0), 1e-5f));
  // Looping wraps 1.5 s to 0.5 s: half the turn.
  pose.evaluate(s, c, 1.5f, true);
  const float h = std::sqrt(0.5f);
  EXPECT_TRUE(testing_math::near_vec3(glm::vec3(pose.model()[2][3]), glm::vec3(1 + h, h, 0), 1e-5f));
}

TEST(AllFinite, FindsAnyInfinityOrNaNAndAcceptsHugeFiniteValues) {
  std::vector<glm::mat4> m(5, glm::mat4(1.0f));
  m[2][3][1] = 3e38f;  // the largest floats are finite, and x * 0 of them does not overflow
  EXPECT_TRUE(rig::all_finite(m.data(), 5));
  m[4][1][2] = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(rig::all_finite(m.data(), 5));
  EXPECT_TRUE(rig::all_finite(m.data(), 4));  // only `count` matrices are read
  m[4][1][2] = 0.0f;
  m[0][0][0] = std::nanf("");
  EXPECT_FALSE(rig::all_finite(m.data(), 5));
}

TEST(Pose, JointsWhoseMatricesOverflowAreHeldAtTheirParent) {
  // Two finite scales of 1e30 in a row multiply past the float range at joint 2.
  rig::Skeleton s = fixture::chain(4);
  const glm::mat4 huge = glm::scale(glm::mat4(1.0f), glm::vec3(1e30f));
  s.rest_local[1] = s.rest_local[1] * huge;
  s.rest_local[2] = s.rest_local[2] * huge;
  rig::Pose pose;
  pose.reset(s, nullptr);
  EXPECT_EQ(pose.held_joints(), 1);
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(rig::is_finite(pose.model()[i])) << i;
    EXPECT_TRUE(rig::is_finite(pose.skinning()[i])) << i;
  }
  EXPECT_EQ(pose.model()[2], pose.model()[1]);
  // Its child is placed from the held frame and keeps its own offset.
  EXPECT_EQ(pose.model()[3], pose.model()[1] * s.rest_local[3]);

  // The same through a clip's keys, and an ordinary pose of the same skeleton holds nothing.
  const rig::Skeleton plain = fixture::chain(4);
  rig::Clip c = fixture::empty_clip(4, 1.0f);
  fixture::key_scale(&c, 1, {0.0f, 1.0f}, {glm::vec3(1e30f), glm::vec3(1e30f)});
  fixture::key_scale(&c, 2, {0.0f, 1.0f}, {glm::vec3(1e30f), glm::vec3(1e30f)});
  pose.reset(plain, &c);
  EXPECT_EQ(pose.held_joints(), 0);
  pose.evaluate(plain, c, 0.5f, false);
  EXPECT_EQ(pose.held_joints(), 1);
  for (const glm::mat4& m : pose.skinning()) EXPECT_TRUE(rig::is_finite(m));
}

// A pose caches the key segments of the clip it was reset for, so evaluating another clip is a
// programmer error. Two clips that differ only in their keys: turning joint 1 by 90 or 45 degrees.
struct TwoClips {
  rig::Skeleton s = fixture::chain(3);
  rig::Clip quarter = fixture::empty_clip(3, 1.0f);
  rig::Clip eighth = fixture::empty_clip(3, 1.0f);
  TwoClips() {
    fixture::key_rotation(&quarter, 1, {0.0f, 1.0f},
                          {glm::quat(1, 0, 0, 0), glm::angleAxis(glm::half_pi<float>(), kZ)});
    fixture::key_rotation(&eighth, 1, {0.0f, 1.0f},
                          {glm::quat(1, 0, 0, 0), glm::angleAxis(glm::quarter_pi<float>(), kZ)});
  }
};

#if defined(NDEBUG)
// Release builds refuse: false, every matrix as it was, the call counted; the clip it was reset
// for still plays, and a reset for the other clip makes that one acceptable.
TEST(Pose, AClipItWasNotResetForIsRefusedAndLeavesThePoseAsItWas) {
  TwoClips t;
  rig::Pose pose;
  pose.reset(t.s, &t.quarter);
  ASSERT_TRUE(pose.evaluate(t.s, t.quarter, 1.0f, false));
  const std::vector<glm::mat4> local = pose.local(), model = pose.model(), skinning = pose.skinning();
  EXPECT_FALSE(pose.evaluate(t.s, t.eighth, 0.5f, false));
  const rig::Clip copy = t.quarter;  // equal keys, another object: still not the clip of reset()
  EXPECT_FALSE(pose.evaluate(t.s, copy, 0.5f, false));
  EXPECT_EQ(pose.refused_evaluations(), 2);
  EXPECT_EQ(pose.local(), local);
  EXPECT_EQ(pose.model(), model);
  EXPECT_EQ(pose.skinning(), skinning);

  EXPECT_TRUE(pose.evaluate(t.s, t.quarter, 0.5f, false));
  const float h = std::sqrt(0.5f);
  EXPECT_TRUE(testing_math::near_vec3(glm::vec3(pose.model()[2][3]), glm::vec3(1 + h, h, 0), 1e-5f));
  pose.reset(t.s, &t.eighth);
  EXPECT_TRUE(pose.evaluate(t.s, t.eighth, 1.0f, false));
  EXPECT_TRUE(testing_math::near_vec3(glm::vec3(pose.model()[2][3]), glm::vec3(1 + h, h, 0), 1e-5f));
  EXPECT_FALSE(pose.evaluate(t.s, t.quarter, 1.0f, false));
  EXPECT_EQ(pose.refused_evaluations(), 3);
}

// A pose reset without a clip, or never reset, has no cache for any clip.
TEST(Pose, EvaluatingAClipAfterAResetWithoutOneIsRefused) {
  TwoClips t;
  rig::Pose never_reset;
  EXPECT_FALSE(never_reset.evaluate(t.s, t.quarter, 0.5f, false));
  EXPECT_EQ(never_reset.refused_evaluations(), 1);
  rig::Pose pose;
  pose.reset(t.s, &t.quarter);
  pose.reset(t.s, nullptr);
  EXPECT_FALSE(pose.evaluate(t.s, t.quarter, 0.5f, false));
  EXPECT_EQ(pose.refused_evaluations(), 1);
  for (const glm::mat4& m : pose.skinning()) EXPECT_TRUE(testing_math::near_mat4(m, glm::mat4(1.0f), 1e-6f));
}
#else
// Debug builds (asserts on, as in the sanitizer tree) stop at the mistake.
TEST(PoseDeathTest, AClipItWasNotResetForAsserts) {
  TwoClips t;
  rig::Pose pose;
  pose.reset(t.s, &t.quarter);
  EXPECT_DEATH(pose.evaluate(t.s, t.eighth, 0.5f, false), "not the one given to reset");
  pose.reset(t.s, nullptr);
  EXPECT_DEATH(pose.evaluate(t.s, t.quarter, 0.5f, false), "not the one given to reset");
}
#endif

}  // namespace
