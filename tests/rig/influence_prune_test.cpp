// The solving schemes' last step: clip, prune, cap and normalise one vertex's values.

#include "rig/influence_prune.h"

#include <cmath>

#include <gtest/gtest.h>

namespace {

TEST(PruneInfluences, KeepsTheLargestAboveTheShareInOrderSummingToOne) {
  rig::SchemeSettings s;
  s.max_influences = 2;
  s.prune_below = 0.1f;
  rig::Influence list[] = {{3, 0.05f}, {1, 0.5f}, {2, 1.5f}, {4, NAN}, {5, -1.0f}, {6, 0.3f}};
  // Clipped: 0.05, 0.5, 1, 0, 0, 0.3 (sum 1.85): the two largest are 2 (1) and 1 (0.5).
  ASSERT_EQ(rig::prune_influences(list, 6, s), 2u);
  EXPECT_EQ(list[0].joint, 2u);
  EXPECT_EQ(list[1].joint, 1u);
  EXPECT_FLOAT_EQ(list[0].weight, 1.0f / 1.5f);
  EXPECT_FLOAT_EQ(list[1].weight, 0.5f / 1.5f);
  // A share below prune_below of the sum goes even when there is room.
  s.max_influences = 4;
  rig::Influence small[] = {{0, 0.95f}, {1, 0.05f}};
  ASSERT_EQ(rig::prune_influences(small, 2, s), 1u);
  EXPECT_FLOAT_EQ(small[0].weight, 1.0f);
  // Equal weights: the lower joint first.
  rig::Influence tie[] = {{7, 0.5f}, {3, 0.5f}};
  ASSERT_EQ(rig::prune_influences(tie, 2, s), 2u);
  EXPECT_EQ(tie[0].joint, 3u);
}

TEST(PruneInfluences, NothingPositiveKeepsNothing) {
  rig::SchemeSettings s;
  rig::Influence list[] = {{0, 0.0f}, {1, -2.0f}, {2, NAN}};
  EXPECT_EQ(rig::prune_influences(list, 3, s), 0u);
  EXPECT_EQ(rig::prune_influences(list, 0, s), 0u);
}

TEST(SchemeSettings, ClampedBringsEveryFieldIntoRange) {
  rig::SchemeSettings s;
  s.max_influences = 100;
  s.prune_below = NAN;
  s.voxel_resolution = 5;
  s.voxel_smoothing = -3;
  const rig::SchemeSettings c = rig::clamped(s);
  EXPECT_EQ(c.max_influences, 8);
  EXPECT_EQ(c.prune_below, rig::SchemeSettings{}.prune_below);
  EXPECT_EQ(c.voxel_resolution, 16);
  EXPECT_EQ(c.voxel_smoothing, 0);
  s.voxel_resolution = 0;
  EXPECT_EQ(rig::clamped(s).voxel_resolution, 0);
  EXPECT_EQ(rig::clamped(rig::SchemeSettings{}), rig::SchemeSettings{});
}

}  // namespace
