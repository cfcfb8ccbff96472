// The per-pose palette: what each method's row gets, the matrices on a cache line, the linear
// blend classification and the dual quaternion split, and no allocation once grown.

#include "rig/skinning_palette.h"

#include <cstdint>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "rig/joint_matrix.h"
#include "rig/skinning.h"

namespace {

TEST(SkinningPalette, EachMethodGetsItsOwnDataFromTheSameMatrices) {
  const glm::mat4 m[3] = {glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0, 1, 0)),
                          glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 2.0f, 1.0f)),
                          glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f))};
  rig::SkinningPalette p;
  p.build(rig::SkinningMethod::kLinearBlend, m, 3);
  EXPECT_EQ(p.method(), rig::SkinningMethod::kLinearBlend);
  ASSERT_EQ(p.joint_count(), 3);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(p.matrices()) % 64, 0u);  // the AVX-512 kernel's loads
  for (int j = 0; j < 3; ++j) EXPECT_EQ(p.matrices()[j], m[j]);
  ASSERT_NE(p.similar(), nullptr);
  uint8_t expected[3];
  rig::classify_similarity(m, 3, expected);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(p.similar()[j], expected[j]) << j;
  EXPECT_EQ(p.dual_quaternions(), nullptr);
  EXPECT_EQ(p.non_uniform_joints(), 0);  // only dual quaternions count them
  EXPECT_TRUE(p.mirrored());

  const glm::mat4* before = p.matrices();
  p.build(rig::SkinningMethod::kDualQuaternion, m, 3);
  EXPECT_EQ(p.matrices(), before);  // same size: the storage is kept
  EXPECT_EQ(p.similar(), nullptr);
  ASSERT_NE(p.dual_quaternions(), nullptr);
  EXPECT_EQ(p.non_uniform_joints(), 2);  // the stretched and the mirrored joint
  for (int j = 0; j < 3; ++j) {
    const glm::mat4 back = testing_math::joint_matrix(p.dual_quaternions()[j]);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(back[c][r], m[j][c][r], 1e-5f) << j;
  }
  p.build(rig::SkinningMethod::kLinearBlend, nullptr, 0);
  EXPECT_EQ(p.joint_count(), 0);
  EXPECT_FALSE(p.mirrored());
}

}  // namespace
