// The key-time index of the lanes (rig/detail/key_timelines.h) against std::upper_bound, and the
// sharing of time arrays between tracks.

#include "rig/detail/key_timelines.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "rig/clip_fixture.h"

namespace {

// The reference: the last key at or before t, -1 before the first.
int32_t last_key_at_or_before(const std::vector<float>& times, float t) {
  return static_cast<int32_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
}

// A clip whose joint 0 translation track has `times` (and a second, different track on joint 1
// so that the timeline of interest is not the only one).
rig::Clip clip_with_times(const std::vector<float>& times) {
  rig::Clip c = fixture::empty_clip(2, times.back() + 1.0f);
  fixture::key_translation(&c, 0, times, std::vector<glm::vec3>(times.size(), glm::vec3(0)));
  fixture::key_translation(&c, 1, {-5.0f, 50.0f}, {glm::vec3(0), glm::vec3(1)});
  return c;
}

// Every time that matters to a lookup: each key, just before and after it, between keys, and
// far outside, in a scrambled order (so that the memo of the last lookup is exercised too).
void expect_locates_like_upper_bound(const std::vector<float>& times, const std::string& what) {
  const rig::Clip c = clip_with_times(times);
  rig::detail::KeyTimelines tl;
  tl.reset(c);
  ASSERT_EQ(tl.track_timeline[0][0], 0) << what;
  std::vector<float> probes = {-1e30f, -1.0f, 1e30f, times.back() + 3.0f};
  for (size_t k = 0; k < times.size(); ++k) {
    probes.push_back(times[k]);
    probes.push_back(std::nextafter(times[k], -1e38f));
    probes.push_back(std::nextafter(times[k], 1e38f));
    if (k + 1 < times.size()) probes.push_back(0.5f * (times[k] + times[k + 1]));
  }
  uint32_t state = 5;
  for (size_t i = probes.size(); i > 1; --i) {
    state = state * 1664525u + 1013904223u;
    std::swap(probes[i - 1], probes[(state >> 8) % i]);
  }
  for (float t : probes) {
    ASSERT_EQ(tl.locate(0, t), last_key_at_or_before(times, t)) << what << " t " << t;
    ASSERT_EQ(tl.locate(0, t), last_key_at_or_before(times, t)) << what << " t " << t << " (again)";
  }
}

TEST(KeyTimelines, LocateEqualsUpperBoundOnEveryKindOfKeyTimes) {
  std::vector<float> even;
  for (int k = 0; k <= 60; ++k) even.push_back(static_cast<float>(k) / 30.0f);
  expect_locates_like_upper_bound(even, "even");
  expect_locates_like_upper_bound({0.25f, 1.5f}, "two keys");
  expect_locates_like_upper_bound({0.7f, 0.7f, 0.7f}, "all at one time");
  expect_locates_like_upper_bound({0.0f, 0.0f, 0.1f, 0.1f, 0.1f, 0.5f, 0.9f, 0.9f}, "duplicates");
  // Clustered: many keys in one bucket (the binary search within it), then long gaps.
  std::vector<float> clustered;
  for (int k = 0; k < 40; ++k) clustered.push_back(1e-3f * static_cast<float>(k));
  clustered.push_back(5.0f);
  clustered.push_back(5.001f);
  clustered.push_back(100.0f);
  expect_locates_like_upper_bound(clustered, "clustered");
  // Jittered keys at negative and large times, and keys closer than float can divide.
  std::vector<float> jittered;
  uint32_t state = 77;
  float t = -3.0f;
  for (int k = 0; k < 500; ++k) {
    state = state * 1664525u + 1013904223u;
    t += 0.001f + 0.2f * static_cast<float>(state >> 8) / 16777216.0f;
    jittered.push_back(t);
  }
  expect_locates_like_upper_bound(jittered, "jittered");
  expect_locates_like_upper_bound({1e-38f, 2e-38f, 3e-38f}, "tiny span");
  expect_locates_like_upper_bound({1e7f, 1e7f + 1.0f, 2e7f}, "large times");
}

// Tracks with equal key times share one timeline (whatever their channel or joint); a track
// whose times differ by one bit, or that has fewer keys, gets its own; single keys get none.
TEST(KeyTimelines, EqualKeyTimesShareOneTimeline) {
  rig::Clip c = fixture::empty_clip(4, 2.0f);
  const std::vector<float> times = {0.0f, 0.5f, 1.0f};
  fixture::key_translation(&c, 0, times, std::vector<glm::vec3>(3, glm::vec3(0)));
  fixture::key_rotation(&c, 0, times, std::vector<glm::quat>(3, glm::quat(1, 0, 0, 0)));
  fixture::key_scale(&c, 1, times, std::vector<glm::vec3>(3, glm::vec3(1)));
  fixture::key_translation(&c, 2, {0.0f, std::nextafter(0.5f, 1.0f), 1.0f}, std::vector<glm::vec3>(3, glm::vec3(0)));
  fixture::key_rotation(&c, 2, {0.0f, 0.5f}, std::vector<glm::quat>(2, glm::quat(1, 0, 0, 0)));
  fixture::key_scale(&c, 3, {0.3f}, {glm::vec3(2)});
  rig::detail::KeyTimelines tl;
  tl.reset(c);
  ASSERT_EQ(tl.timelines.size(), 3u);
  EXPECT_EQ(tl.track_timeline[0][0], 0);
  EXPECT_EQ(tl.track_timeline[1][0], 0);
  EXPECT_EQ(tl.track_timeline[2][1], 0);
  EXPECT_EQ(tl.track_timeline[0][2], 1);
  EXPECT_EQ(tl.track_timeline[1][2], 2);
  EXPECT_EQ(tl.track_timeline[2][3], -1);
  EXPECT_EQ(tl.track_timeline[0][1], -1);  // no keys
  // One bucket per key interval, plus the end.
  EXPECT_EQ(tl.bucket_keys.size(), 3u + 3u + 2u);
  EXPECT_GT(tl.bytes(), tl.bucket_keys.size() * sizeof(int32_t));
}

}  // namespace
