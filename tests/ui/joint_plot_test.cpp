// The Joint panel plot's time axis and key markers as pure geometry: which marker a click hits.

#include "ui/joint_plot.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

namespace {

TEST(JointPlot, TimesMapOntoTheAxisAndStayOnIt) {
  EXPECT_FLOAT_EQ(ui::time_to_x(0.0f, 100.0f, 300.0f, 2.0f), 100.0f);
  EXPECT_FLOAT_EQ(ui::time_to_x(0.5f, 100.0f, 300.0f, 2.0f), 150.0f);
  EXPECT_FLOAT_EQ(ui::time_to_x(2.0f, 100.0f, 300.0f, 2.0f), 300.0f);
  EXPECT_FLOAT_EQ(ui::time_to_x(-1.0f, 100.0f, 300.0f, 2.0f), 100.0f);
  EXPECT_FLOAT_EQ(ui::time_to_x(9.0f, 100.0f, 300.0f, 2.0f), 300.0f);
  EXPECT_FLOAT_EQ(ui::time_to_x(1.0f, 100.0f, 300.0f, 0.0f), 100.0f);  // a clip without duration
  EXPECT_FLOAT_EQ(ui::time_to_x(std::numeric_limits<float>::quiet_NaN(), 100.0f, 300.0f, 2.0f), 100.0f);
}

// A click takes the nearest marker within reach, whichever side of it; none beyond reach.
TEST(JointPlot, AClickTakesTheNearestMarkerWithinReach) {
  const std::vector<float> times = {0.0f, 0.5f, 0.55f, 1.5f, 2.0f};
  const session::KeyTimes keys{times.data(), static_cast<int>(times.size())};
  const float x0 = 100.0f, x1 = 300.0f, d = 2.0f, reach = 4.0f;
  for (int k = 0; k < keys.count; ++k) {
    const float x = ui::time_to_x(times[static_cast<size_t>(k)], x0, x1, d);
    EXPECT_EQ(ui::key_marker_at(keys, x, x0, x1, d, reach), k);
  }
  // Keys 1 and 2 sit at 150 and 155: 152 is nearer to key 1, 153 to key 2.
  EXPECT_EQ(ui::key_marker_at(keys, 152.0f, x0, x1, d, reach), 1);
  EXPECT_EQ(ui::key_marker_at(keys, 153.0f, x0, x1, d, reach), 2);
  EXPECT_EQ(ui::key_marker_at(keys, 146.5f, x0, x1, d, reach), 1);
  EXPECT_EQ(ui::key_marker_at(keys, 145.0f, x0, x1, d, reach), -1);  // 5 pixels away
  EXPECT_EQ(ui::key_marker_at(keys, 200.0f, x0, x1, d, reach), -1);
  EXPECT_EQ(ui::key_marker_at(keys, 303.0f, x0, x1, d, reach), 4);  // past the end, within reach
  EXPECT_EQ(ui::key_marker_at(keys, 96.5f, x0, x1, d, reach), 0);   // before the start
}

TEST(JointPlot, NoKeysOrNoDurationHitNothingElse) {
  EXPECT_EQ(ui::key_marker_at(session::KeyTimes{}, 150.0f, 100.0f, 300.0f, 2.0f, 4.0f), -1);
  // A clip of no duration puts every key at the axis' start.
  const std::vector<float> times = {0.0f};
  const session::KeyTimes one{times.data(), 1};
  EXPECT_EQ(ui::key_marker_at(one, 101.0f, 100.0f, 300.0f, 0.0f, 4.0f), 0);
  EXPECT_EQ(ui::key_marker_at(one, 150.0f, 100.0f, 300.0f, 0.0f, 4.0f), -1);
}

}  // namespace
