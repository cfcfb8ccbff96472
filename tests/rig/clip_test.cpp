#include "rig/clip.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "rig/clip_fixture.h"

namespace {

TEST(TicksPerSecond, ZeroOrInvalidMeansTwentyFive) {
  EXPECT_EQ(rig::effective_ticks_per_second(0.0), 25.0);
  EXPECT_EQ(rig::effective_ticks_per_second(-3.0), 25.0);
  EXPECT_EQ(rig::effective_ticks_per_second(std::numeric_limits<double>::quiet_NaN()), 25.0);
  EXPECT_EQ(rig::effective_ticks_per_second(std::numeric_limits<double>::infinity()), 25.0);
  EXPECT_EQ(rig::effective_ticks_per_second(24.0), 24.0);
  EXPECT_EQ(rig::effective_ticks_per_second(4800.0), 4800.0);
}

TEST(ClipValidate, AcceptsAWellFormedClip) {
  rig::Clip c = fixture::empty_clip(2, 1.0f);
  fixture::key_translation(&c, 1, {0.0f, 1.0f}, {glm::vec3(0), glm::vec3(1)});
  EXPECT_EQ(rig::validate(c, 2), "");
  EXPECT_EQ(c.channel_count(), 1);
  EXPECT_EQ(c.track_count(rig::Interpolation::kLinear), 1);
  EXPECT_EQ(c.track_count(rig::Interpolation::kStep), 0);
  EXPECT_STREQ(rig::to_string(rig::Interpolation::kCubicSpline), "cubic spline");
}

TEST(ClipValidate, RejectsBadInput) {
  rig::Clip c = fixture::empty_clip(2, 1.0f);
  EXPECT_NE(rig::validate(c, 3), "");  // joint count mismatch

  rig::Clip unsorted = fixture::empty_clip(1, 1.0f);
  fixture::key_translation(&unsorted, 0, {1.0f, 0.0f}, {glm::vec3(0), glm::vec3(1)});
  EXPECT_NE(rig::validate(unsorted, 1), "");

  rig::Clip nan_time = fixture::empty_clip(1, 1.0f);
  fixture::key_translation(&nan_time, 0, {0.0f, std::nanf("")}, {glm::vec3(0), glm::vec3(1)});
  EXPECT_NE(rig::validate(nan_time, 1), "");

  rig::Clip outside = fixture::empty_clip(1, 1.0f);
  outside.joints[0].translation.values_first = 5;
  outside.joints[0].translation.count = 2;
  EXPECT_NE(rig::validate(outside, 1), "");

  rig::Clip no_tangents = fixture::empty_clip(1, 1.0f);
  fixture::key_translation(&no_tangents, 0, {0.0f, 1.0f}, {glm::vec3(0), glm::vec3(1)},
                           rig::Interpolation::kCubicSpline);
  EXPECT_NE(rig::validate(no_tangents, 1), "");

  // In-tangents without out-tangents: a cubic key would read past the empty array.
  rig::Clip half_tangents = fixture::empty_clip(1, 1.0f);
  fixture::key_translation(&half_tangents, 0, {0.0f, 1.0f}, {glm::vec3(0), glm::vec3(1)},
                           rig::Interpolation::kCubicSpline);
  half_tangents.translation_in_tangents.assign(2, glm::vec3(0));
  EXPECT_NE(rig::validate(half_tangents, 1), "");
  half_tangents.translation_out_tangents.assign(2, glm::vec3(0));
  EXPECT_EQ(rig::validate(half_tangents, 1), "");
}

}  // namespace

namespace channels {

// A channel names its track and its key times: the keys of joint 1's rotation are found through
// Channel::kRotation alone, apart from the other channels' and joints'.
TEST(ClipChannels, AChannelNamesItsTrackAndKeyTimes) {
  rig::Clip c = fixture::empty_clip(2, 2.0f);
  fixture::key_rotation(&c, 0, {0.0f, 2.0f}, {glm::quat(1, 0, 0, 0), glm::quat(1, 0, 0, 0)});
  fixture::key_rotation(&c, 1, {0.5f, 1.0f, 1.5f},
                        {glm::quat(1, 0, 0, 0), glm::quat(1, 0, 0, 0), glm::quat(1, 0, 0, 0)});
  fixture::key_translation(&c, 1, {0.25f}, {glm::vec3(1)});
  const rig::JointChannels& j = c.joints[1];
  EXPECT_EQ(&j.track(rig::Channel::kTranslation), &j.translation);
  EXPECT_EQ(&j.track(rig::Channel::kRotation), &j.rotation);
  EXPECT_EQ(&j.track(rig::Channel::kScale), &j.scale);
  const rig::Track& r = j.track(rig::Channel::kRotation);
  ASSERT_EQ(r.count, 3u);
  const float* t = c.times_s(r);
  EXPECT_EQ(std::vector<float>(t, t + r.count), (std::vector<float>{0.5f, 1.0f, 1.5f}));
  EXPECT_EQ(c.times_s(j.track(rig::Channel::kTranslation))[0], 0.25f);
  EXPECT_EQ(j.track(rig::Channel::kScale).count, 0u);
  EXPECT_STREQ(rig::to_string(rig::Channel::kTranslation), "translation");
  EXPECT_STREQ(rig::to_string(rig::Channel::kRotation), "rotation");
  EXPECT_STREQ(rig::to_string(rig::Channel::kScale), "scale");
}

}  // namespace channels
