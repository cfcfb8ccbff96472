#include "rig/weight_distance.h"

#include <map>

#include <gtest/gtest.h>

namespace {

// Shares are of each vertex's usable weight: a joint listed twice summed, negative, zero and NaN
// weights left out; every joint of either vertex once, those of the first vertex first.
TEST(WeightDistance, SharesOfBothVerticesOncePerJoint) {
  rig::WeightsBuilder a, b;
  a.add(0, 3, 0.25f);
  a.add(0, 3, 0.25f);
  a.add(0, 1, 1.0f);
  a.add(0, 2, -1.0f);
  a.add(0, 4, std::nanf(""));
  b.add(0, 1, 3.0f);
  b.add(0, 5, 1.0f);
  const rig::VertexWeights wa = a.build(1), wb = b.build(1);
  std::map<uint32_t, std::pair<double, double>> seen;
  std::vector<uint32_t> order;
  rig::visit_shares(wa, 0, wb, 0, [&](uint32_t j, double x, double y) {
    EXPECT_TRUE(seen.emplace(j, std::make_pair(x, y)).second) << "joint " << j << " twice";
    order.push_back(j);
  });
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_NEAR(seen[3].first, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(seen[1].first, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(seen[1].second, 0.75, 1e-12);
  EXPECT_EQ(seen[5].first, 0.0);
  EXPECT_NEAR(seen[5].second, 0.25, 1e-12);
  EXPECT_EQ(order.back(), 5u);  // the second vertex's own joints last
  EXPECT_NEAR(rig::weight_l1(wa, 0, wb, 0), 1.0 / 3.0 + (0.75 - 2.0 / 3.0) + 0.25, 1e-12);
}

TEST(WeightDistance, NoUsableWeightIsOneFromAnyAndZeroFromNone) {
  rig::WeightsBuilder a, b;
  a.add(0, 0, 0.0f);
  b.add(0, 1, 0.5f);
  const rig::VertexWeights wa = a.build(1), wb = b.build(1), none = rig::WeightsBuilder().build(1);
  EXPECT_EQ(rig::weight_l1(wa, 0, wb, 0), 1.0);
  EXPECT_EQ(rig::weight_l1(wa, 0, none, 0), 0.0);
  EXPECT_EQ(rig::weight_l1(wb, 0, wb, 0), 0.0);
}

}  // namespace
