#include "rig/packed_weights.h"

#include <cmath>

#include <gtest/gtest.h>

namespace {

TEST(PackedWeights, KeepsTheFourLargestAndRenormalises) {
  rig::WeightsBuilder b;
  const float w[6] = {0.05f, 0.3f, 0.1f, 0.25f, 0.2f, 0.1f};
  for (uint32_t j = 0; j < 6; ++j) b.add(0, j, w[j]);
  b.add(1, 7, 0.5f);  // one influence summing to 0.5
  rig::PackedWeights p;
  rig::pack_weights(b.build(2), &p);
  ASSERT_EQ(p.joints.size(), 2u);
  EXPECT_EQ(p.joints[0], glm::uvec4(1, 3, 4, 2));  // 0.3, 0.25, 0.2, then the first 0.1
  EXPECT_NEAR(p.weights[0].x + p.weights[0].y + p.weights[0].z + p.weights[0].w, 1.0f, 1e-6f);
  EXPECT_NEAR(p.weights[0].x, 0.3f / 0.85f, 1e-6f);
  EXPECT_EQ(p.truncated_vertices, 1u);
  EXPECT_NEAR(p.max_dropped, 0.15f, 1e-6f);
  EXPECT_EQ(p.joints[1].x, 7u);
  EXPECT_NEAR(p.weights[1].x, 1.0f, 1e-6f);
  EXPECT_EQ(p.weights[1].y, 0.0f);
}

TEST(PackedWeights, IgnoresUnusableWeights) {
  rig::WeightsBuilder b;
  b.add(0, 1, std::nanf(""));
  b.add(0, 2, -1.0f);
  b.add(0, 3, 0.0f);
  b.add(1, 4, std::nanf(""));
  b.add(1, 5, 2.0f);
  rig::PackedWeights p;
  rig::pack_weights(b.build(3), &p);  // vertex 2 has nothing
  EXPECT_EQ(p.weights[0], glm::vec4(0.0f));
  EXPECT_EQ(p.joints[1].x, 5u);
  EXPECT_EQ(p.weights[1], glm::vec4(1, 0, 0, 0));
  EXPECT_EQ(p.weights[2], glm::vec4(0.0f));
  EXPECT_EQ(p.truncated_vertices, 0u);
}

TEST(PackedWeights, ReusesStorageAcrossCalls) {
  rig::WeightsBuilder b;
  b.add(0, 0, 1.0f);
  const rig::VertexWeights w = b.build(1);
  rig::PackedWeights p;
  rig::pack_weights(w, &p);
  const glm::uvec4* before = p.joints.data();
  rig::pack_weights(w, &p);
  EXPECT_EQ(p.joints.data(), before);
}

}  // namespace
