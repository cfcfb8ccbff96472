#include "rig/weld.h"

#include <gtest/gtest.h>

namespace {

TEST(Weld, VerticesAtOnePositionShareAnIdNumberedByFirstAppearance) {
  const std::vector<glm::vec3> p = {{1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, -0.0f}, {0, 0, 0}, {0, 1, 0.0001f}};
  std::vector<uint32_t> ids;
  EXPECT_EQ(rig::weld_positions(p, &ids), 4u);
  EXPECT_EQ(ids, (std::vector<uint32_t>{0, 1, 0, 2, 2, 3}));  // -0 and +0 are one position
}

TEST(Weld, NoVerticesNoIds) {
  std::vector<uint32_t> ids = {7};
  EXPECT_EQ(rig::weld_positions({}, &ids), 0u);
  EXPECT_TRUE(ids.empty());
}

}  // namespace
