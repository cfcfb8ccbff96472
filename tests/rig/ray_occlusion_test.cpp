// Paths through one triangle, blocked from either side or only from its front.

#include "rig/ray_occlusion.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace {

// One triangle in the plane z = 0, counter-clockwise seen from +Z (its front), and a degenerate one.
const std::vector<glm::vec3> kPoints = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 2, 0}};
const std::vector<uint32_t> kIndices = {0, 1, 2, 0, 3, 3};

TEST(RayOcclusion, ATriangleBlocksPathsThroughItFromEitherSide) {
  rig::RayOcclusion o;
  ASSERT_TRUE(o.build(kPoints.data(), kPoints.size(), kIndices.data(), 2)) << o.error();
  EXPECT_TRUE(o.blocked({0.2f, 0.2f, 1.0f}, {0.2f, 0.2f, -1.0f}, 1e-4f));
  EXPECT_TRUE(o.blocked({0.2f, 0.2f, -1.0f}, {0.2f, 0.2f, 1.0f}, 1e-4f));
  EXPECT_FALSE(o.blocked({0.8f, 0.8f, 1.0f}, {0.8f, 0.8f, -1.0f}, 1e-4f));  // beside it
  EXPECT_FALSE(o.blocked({0.2f, 0.2f, 1.0f}, {0.2f, 0.2f, 0.5f}, 1e-4f));   // short of it
  // A path that starts on the triangle is not blocked by it (the margin).
  EXPECT_FALSE(o.blocked({0.2f, 0.2f, 0.0f}, {0.2f, 0.2f, -1.0f}, 1e-4f));
  // Nor by the degenerate triangle, left out.
  EXPECT_FALSE(o.blocked({1.0f, 1.0f, 1.0f}, {1.0f, 1.0f, -1.0f}, 1e-4f));
}

TEST(RayOcclusion, WithFacingOnlyAFrontTurnedTowardsTheStartBlocks) {
  rig::RayOcclusion front, back;
  ASSERT_TRUE(front.build(kPoints.data(), kPoints.size(), kIndices.data(), 2, 1));
  ASSERT_TRUE(back.build(kPoints.data(), kPoints.size(), kIndices.data(), 2, -1));
  EXPECT_TRUE(front.blocked({0.2f, 0.2f, 1.0f}, {0.2f, 0.2f, -1.0f}, 1e-4f));
  EXPECT_FALSE(front.blocked({0.2f, 0.2f, -1.0f}, {0.2f, 0.2f, 1.0f}, 1e-4f));
  EXPECT_FALSE(back.blocked({0.2f, 0.2f, 1.0f}, {0.2f, 0.2f, -1.0f}, 1e-4f));
  EXPECT_TRUE(back.blocked({0.2f, 0.2f, -1.0f}, {0.2f, 0.2f, 1.0f}, 1e-4f));
}

TEST(RayOcclusion, NothingBuiltOrNonFinitePathsAreClear) {
  rig::RayOcclusion none;
  EXPECT_FALSE(none.blocked({0, 0, 1}, {0, 0, -1}, 1e-4f));
  rig::RayOcclusion o;
  ASSERT_TRUE(o.build(kPoints.data(), kPoints.size(), kIndices.data(), 2));
  EXPECT_FALSE(o.blocked({NAN, 0.2f, 1.0f}, {0.2f, 0.2f, -1.0f}, 1e-4f));
  rig::RayOcclusion empty;
  EXPECT_TRUE(empty.build(kPoints.data(), kPoints.size(), kIndices.data(), 0));
  EXPECT_FALSE(empty.blocked({0.2f, 0.2f, 1.0f}, {0.2f, 0.2f, -1.0f}, 1e-4f));
}

}  // namespace
