// The sizes given up front: synthetic rigs and image sizes, the good ones at and inside every
// limit and the bad ones (malformed, zero, one over each limit, too large for 64 bits).

#include "session/size_limits.h"

#include <gtest/gtest.h>

namespace {

using session::parse_image_size;
using session::parse_synthetic_size;

TEST(SyntheticSize, AcceptsSizesUpToEveryLimit) {
  session::SyntheticSize size;
  EXPECT_EQ(parse_synthetic_size("10000x65", &size), "");
  EXPECT_EQ(size.vertices, 10000u);
  EXPECT_EQ(size.joints, 65);
  EXPECT_EQ(parse_synthetic_size("1x2", &size), "");
  EXPECT_EQ(parse_synthetic_size("16384x2", &size), "");  // one bone, as dense as allowed
  EXPECT_EQ(parse_synthetic_size("1000000x4096", &size), "");
  EXPECT_EQ(size.vertices, session::kMaxSyntheticVertices);
  EXPECT_EQ(size.joints, session::kMaxSyntheticJoints);
  EXPECT_EQ(parse_synthetic_size("1000000x63", &size), "");  // 62 bones: 16129 a bone
}

TEST(SyntheticSize, RefusesEachLimitByOneAndNamesAllOfThem) {
  const char* limits =
      "synthetic:VERTICESxJOINTS takes 1..1000000 vertices, 2..4096 joints and at most 16384 vertices per bone "
      "(JOINTS - 1 bones)";
  const std::pair<const char*, std::string> cases[] = {
      {"1000001x65", "1000001 vertices is over the limit of 1000000: "},
      {"20000000x100000", "20000000 vertices is over the limit of 1000000: "},
      {"1000x4097", "4097 joints is over the limit of 4096: "},
      {"0x65", "a rig needs at least 1 vertex: "},
      {"100x1", "a rig needs at least 2 joints: "},
      {"16385x2", "16385 vertices on 1 bone is over the limit of 16384 per bone: "},
      {"1000000x62", "1000000 vertices on 61 bones is over the limit of 16384 per bone: "},
      {"99999999999999999999999x65", "99999999999999999999999 vertices is over the limit of 1000000: "},
  };
  for (const auto& [text, reason] : cases) {
    session::SyntheticSize size;
    EXPECT_EQ(parse_synthetic_size(text, &size), reason + limits) << text;
    EXPECT_EQ(size.vertices, 0u) << text;  // left alone
  }
}

TEST(SyntheticSize, RefusesWhatIsNotTwoNumbers) {
  for (const char* text : {"", "x", "10x", "x10", "10", "10x10x", "10x10x10", "-5x10", "+5x10", " 5x10", "5x 10",
                           "5X10", "0x10x10", "5.0x10", "1e3x10", "10x65 "}) {
    session::SyntheticSize size;
    const std::string error = parse_synthetic_size(text, &size);
    EXPECT_EQ(error.rfind("'" + std::string(text) + "' is not VERTICESxJOINTS: synthetic:VERTICESxJOINTS takes", 0), 0u)
        << text << ": " << error;
  }
}

TEST(ImageSize, AcceptsSidesUpToTheLimitsAndSpacesAroundNumbers) {
  int w = 0, h = 0;
  EXPECT_EQ(parse_image_size("--resolution", "800,600", &w, &h), "");
  EXPECT_EQ(w, 800);
  EXPECT_EQ(h, 600);
  EXPECT_EQ(parse_image_size("--resolution", " 300 , 200 ", &w, &h), "");
  EXPECT_EQ(w, 300);
  EXPECT_EQ(h, 200);
  EXPECT_EQ(parse_image_size("--resolution", "1,1", &w, &h), "");
  EXPECT_EQ(parse_image_size("--resolution", "8192,8192", &w, &h), "");
  EXPECT_EQ(parse_image_size("--resolution", "16384,4096", &w, &h), "");  // a long side, same pixels
  EXPECT_EQ(w, 16384);
  EXPECT_EQ(h, 4096);
}

TEST(ImageSize, RefusesBadTextSidesAndPixelCountsNamingTheOptionAndLimits) {
  const std::string limits =
      "--window-size takes W,H with each side 1..16384 pixels and W x H at most 67108864 pixels (8192 x 8192)";
  for (const char* text : {"", "800", "800,", ",600", "0,600", "800,0", "-1,600", "16385,1", "1,16385", "800x600",
                           "800,600,1", "a,b", "99999999999999999999,1"}) {
    int w = -1, h = -1;
    EXPECT_EQ(parse_image_size("--window-size", text, &w, &h), limits + ", not '" + text + "'") << text;
    EXPECT_EQ(w, -1);
    EXPECT_EQ(h, -1);
  }
  int w = -1, h = -1;
  EXPECT_EQ(parse_image_size("--window-size", "16384,16384", &w, &h),
            limits + ", not '16384,16384' (268435456 pixels)");
  EXPECT_EQ(parse_image_size("--window-size", "8193,8192", &w, &h), limits + ", not '8193,8192' (67117056 pixels)");
  EXPECT_EQ(w, -1);
}

}  // namespace
