#include "rig/weights.h"

#include <vector>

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

// Rows given directly, in the order written (not sorted), so that the functions' own ordering shows.
rig::VertexWeights rows(const std::vector<std::vector<rig::Influence>>& per_vertex) {
  rig::VertexWeights w;
  for (const auto& row : per_vertex) {
    w.influences.insert(w.influences.end(), row.begin(), row.end());
    w.offsets.push_back(static_cast<uint32_t>(w.influences.size()));
  }
  return w;
}

TEST(Weights, RepeatedJointsAreSummed) {
  const rig::VertexWeights w = rig::combine_repeated_joints(rows({{{0, 0.3f}, {1, 0.4f}, {0, 0.2f}}, {}, {{2, 1.0f}}}));
  EXPECT_EQ(rig::validate(w, 3, 3), "");
  ASSERT_EQ(w.count(0), 2u);
  EXPECT_EQ(w.begin(0)[0].joint, 0u);  // 0.5 now, the larger
  EXPECT_FLOAT_EQ(w.begin(0)[0].weight, 0.5f);
  EXPECT_EQ(w.begin(0)[1].joint, 1u);
  EXPECT_EQ(w.count(1), 0u);
  EXPECT_EQ(w.count(2), 1u);
  EXPECT_EQ(rig::combine_repeated_joints(rig::VertexWeights{}).vertex_count(), 0u);
}

TEST(Weights, KeepLargestCutsToTheLimitAndKeepsTheSum) {
  size_t cut = 0;
  const rig::VertexWeights w = rig::keep_largest_influences(
      rows({{{0, 0.1f}, {1, 0.4f}, {2, 0.2f}, {3, 0.3f}}, {{4, 0.5f}, {5, 0.5f}}, {{0, 0.0f}, {1, 0.0f}, {2, 0.0f}}}),
      2, &cut);
  EXPECT_EQ(cut, 2u);
  EXPECT_EQ(rig::validate(w, 3, 6), "");
  ASSERT_EQ(w.count(0), 2u);
  EXPECT_EQ(w.begin(0)[0].joint, 1u);
  EXPECT_EQ(w.begin(0)[1].joint, 3u);
  EXPECT_FLOAT_EQ(w.begin(0)[0].weight + w.begin(0)[1].weight, 1.0f);  // the sum it had
  EXPECT_FLOAT_EQ(w.begin(0)[0].weight / w.begin(0)[1].weight, 0.4f / 0.3f);
  ASSERT_EQ(w.count(1), 2u);  // at the limit: untouched
  EXPECT_FLOAT_EQ(w.begin(1)[0].weight, 0.5f);
  ASSERT_EQ(w.count(2), 2u);  // all zero: cut, nothing to scale
  EXPECT_EQ(w.begin(2)[0].weight, 0.0f);
  EXPECT_EQ(rig::keep_largest_influences(w, 0).count(0), 1u);  // a limit below 1 keeps one
}

}  // namespace
