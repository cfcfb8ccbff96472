#include "rig/plural.h"

#include <gtest/gtest.h>

namespace {

TEST(Plural, OneTakesTheSingularEveryOtherCountThePlural) {
  EXPECT_STREQ(rig::plural(1, "clip", "clips"), "clip");
  EXPECT_STREQ(rig::plural(0, "clip", "clips"), "clips");
  EXPECT_STREQ(rig::plural(2, "clip", "clips"), "clips");
  EXPECT_STREQ(rig::plural(11, "clip", "clips"), "clips");
  EXPECT_EQ(rig::counted(1, "vertex lies", "vertices lie"), "1 vertex lies");
  EXPECT_EQ(rig::counted(0, "vertex lies", "vertices lie"), "0 vertices lie");
  EXPECT_EQ(rig::counted(21, "vertex lies", "vertices lie"), "21 vertices lie");
}

}  // namespace
