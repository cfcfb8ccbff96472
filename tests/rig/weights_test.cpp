#include "rig/weights.h"

#include <gtest/gtest.h>

namespace {

TEST(WeightsBuilder, GroupsByVertexAndSortsByWeight) {
  rig::WeightsBuilder b;
  b.add(2, 0, 0.2f);
  b.add(0, 3, 1.0f);
  b.add(2, 1, 0.8f);
  b.add(9, 1, 0.5f);  // past the vertex count
  size_t dropped = 0;
  const rig::VertexWeights w = b.build(3, &dropped);
  EXPECT_EQ(dropped, 1u);
  EXPECT_EQ(rig::validate(w, 3, 4), "");
  EXPECT_EQ(w.count(0), 1u);
  EXPECT_EQ(w.count(1), 0u);
  ASSERT_EQ(w.count(2), 2u);
  EXPECT_EQ(w.begin(2)[0].joint, 1u);
  EXPECT_EQ(w.begin(2)[1].joint, 0u);
  EXPECT_EQ(rig::dominant_joint(w, 2), 1);
  EXPECT_EQ(rig::dominant_joint(w, 1), -1);
}

TEST(Weights, ValidateRejectsBadInput) {
  rig::WeightsBuilder b;
  b.add(0, 5, 1.0f);
  const rig::VertexWeights w = b.build(1);
  EXPECT_NE(rig::validate(w, 1, 5), "");  // joint out of range
  EXPECT_NE(rig::validate(w, 2, 6), "");  // wrong vertex count
  rig::VertexWeights broken = w;
  broken.offsets.back() = 7;
  EXPECT_NE(rig::validate(broken, 1, 6), "");
  EXPECT_EQ(rig::validate(rig::VertexWeights{}, 0, 0), "");
}

}  // namespace
