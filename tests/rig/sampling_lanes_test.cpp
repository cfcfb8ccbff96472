// The four-joint fast path of sample_clip against the general sampler (probe_joint), on clips
// that exercise every way a joint's channels can be keyed and extrapolated: within 1e-5 on
// unit-sized joints (the lanes build their matrices in SSE and skip the slerp's final
// normalisation), and the same bits at any time whatever was sampled before.

#include "rig/detail/sampling_lanes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

#include "rig/clip_fixture.h"
#include "rig/demo_rig.h"
#include "rig/detail/sampling_cursor.h"
#include "rig/sampler.h"
#include "rig/synthetic_rig.h"
#include "test_math.h"

namespace {

const glm::vec3 kZ(0.0f, 0.0f, 1.0f);
const glm::vec3 kAxis = glm::normalize(glm::vec3(1, 2, -1));

// Every joint sampled with the cursor at `t` equals the general sampler's matrix at `t`.
void expect_matches_general(const rig::Clip& clip, const rig::Skeleton& s, rig::detail::SamplingCursor* cursor, float t,
                            float tol, const std::string& what) {
  std::vector<glm::mat4> local(static_cast<size_t>(s.joint_count()));
  rig::detail::sample_clip(clip, s, t, cursor, &local);
  for (int j = 0; j < s.joint_count(); ++j) {
    const glm::mat4 expected =
        clip.joints[j].animated() ? rig::to_matrix(rig::probe_joint(clip, s, j, t).local) : s.rest_local[j];
    ASSERT_TRUE(testing_math::near_mat4(local[j], expected, tol)) << what << " joint " << j << " t " << t;
  }
}

// Forward playback at 60 fps over the clip and past its end, every key time of the clip (the
// ends of segments), then random jumps.
void play_and_scrub(const rig::Clip& clip, const rig::Skeleton& s, float tol, const std::string& what) {
  rig::detail::SamplingCursor cursor;
  cursor.reset(clip, s);
  const float d = clip.duration_s;
  for (float t = 0.0f; t <= d + 0.1f; t += 1.0f / 60.0f) expect_matches_general(clip, s, &cursor, t, tol, what);
  for (float t : clip.key_times_s) {
    expect_matches_general(clip, s, &cursor, t, tol, what + " at a key");
    expect_matches_general(clip, s, &cursor, std::nextafter(t, 1e9f), tol, what + " after a key");
  }
  uint32_t state = 12345;
  for (int i = 0; i < 200; ++i) {
    state = state * 1664525u + 1013904223u;
    const float t = (d + 0.4f) * static_cast<float>(state >> 8) / 16777216.0f - 0.2f;
    expect_matches_general(clip, s, &cursor, t, tol, what);
  }
}

// The lanes give the same bits at a time whatever they sampled before: a seek from anywhere and
// forward playback into that time agree exactly, so the cache and the index change no result.
void expect_history_free(const rig::Clip& clip, const rig::Skeleton& s, const std::string& what) {
  rig::detail::SamplingCursor forward, seek;
  forward.reset(clip, s);
  seek.reset(clip, s);
  std::vector<glm::mat4> a(static_cast<size_t>(s.joint_count())), b(a.size());
  uint32_t state = 99;
  for (float t = -0.1f; t <= clip.duration_s + 0.1f; t += 1.0f / 60.0f) {
    rig::detail::sample_clip(clip, s, t, &forward, &a);
    state = state * 1664525u + 1013904223u;
    const float elsewhere = (clip.duration_s + 0.4f) * static_cast<float>(state >> 8) / 16777216.0f - 0.2f;
    rig::detail::sample_clip(clip, s, elsewhere, &seek, &b);
    rig::detail::sample_clip(clip, s, t, &seek, &b);
    ASSERT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::mat4)), 0) << what << " t " << t;
  }
}

// Fourteen joints, one per way a joint's channels can be keyed and extrapolated.
struct MixedClip : ::testing::Test {
  rig::Skeleton s = fixture::chain(14);
  rig::Clip c = fixture::empty_clip(14, 2.0f);
  void SetUp() override {
    // 0: not animated. 1: translation only (rotation and scale from rest).
    fixture::key_translation(&c, 1, {0.0f, 0.7f, 2.0f}, {glm::vec3(0), glm::vec3(1, 2, 3), glm::vec3(-1, 0, 2)});
    // 2: a single rotation key.
    fixture::key_rotation(&c, 2, {0.4f}, {glm::angleAxis(0.8f, kAxis)});
    // 3: step translation.
    fixture::key_translation(&c, 3, {0.0f, 1.0f, 2.0f}, {glm::vec3(0), glm::vec3(4, 0, 0), glm::vec3(1, 1, 1)},
                             rig::Interpolation::kStep);
    // 4: rotation keys only inside [0.5, 1.2]: held before and after.
    fixture::key_rotation(&c, 4, {0.5f, 0.8f, 1.2f},
                          {glm::quat(1, 0, 0, 0), glm::angleAxis(0.3f, kZ), glm::angleAxis(0.9f, kZ)});
    // 5: keys 2.6 rad apart: the exact slerp inside a lane. And a sign flip between keys.
    fixture::key_rotation(&c, 5, {0.0f, 1.0f, 2.0f},
                          {glm::quat(1, 0, 0, 0), glm::angleAxis(2.6f, kAxis), -glm::angleAxis(2.9f, kAxis)});
    // 6-9: all three channels, each with its own key times; 8 with linear extrapolation.
    for (int j = 6; j < 10; ++j) {
      const float o = 0.05f * static_cast<float>(j - 6);
      fixture::key_translation(&c, j, {0.0f, 0.3f + o, 1.1f, 2.0f},
                               {glm::vec3(0), glm::vec3(0.5f, 0, 0), glm::vec3(0, 0.5f, 0), glm::vec3(1)});
      fixture::key_rotation(&c, j, {0.0f, 0.9f - o, 2.0f},
                            {glm::angleAxis(0.1f * j, kZ), glm::angleAxis(0.4f, kAxis), glm::angleAxis(-0.2f, kZ)});
      fixture::key_scale(&c, j, {0.2f, 1.0f + o}, {glm::vec3(1), glm::vec3(2, 0.5f, 1)});
    }
    c.joints[8].pre = c.joints[8].post = rig::Extrapolation::kLinear;
    // 10: keys inside [0.3, 1.4] repeated before and after; its scale keys all at one time (a
    // repeat over no span holds).
    fixture::key_translation(&c, 10, {0.3f, 0.8f, 1.4f}, {glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 2, 0)});
    fixture::key_rotation(&c, 10, {0.3f, 0.7f, 1.4f},
                          {glm::angleAxis(0.2f, kZ), glm::angleAxis(0.9f, kAxis), glm::angleAxis(1.3f, kZ)});
    fixture::key_scale(&c, 10, {0.6f, 0.6f}, {glm::vec3(1), glm::vec3(2)});
    c.joints[10].pre = c.joints[10].post = rig::Extrapolation::kRepeat;
    // 11: linear extrapolation over keys that start and end with two at one time, and a step
    // rotation under it (a step track holds instead).
    fixture::key_translation(&c, 11, {0.4f, 0.4f, 1.0f, 1.6f, 1.6f},
                             {glm::vec3(0), glm::vec3(1), glm::vec3(2, 0, 1), glm::vec3(0, 1, 1), glm::vec3(3)});
    fixture::key_rotation(&c, 11, {0.2f, 0.9f, 1.5f},
                          {glm::angleAxis(0.2f, kZ), glm::angleAxis(-0.5f, kAxis), glm::angleAxis(0.7f, kZ)});
    c.joints[11].rotation.interpolation = rig::Interpolation::kStep;
    c.joints[11].pre = c.joints[11].post = rig::Extrapolation::kLinear;
    // 12: repeat before, linear after, keys inside [0.25, 1.75], with a wide arc extrapolated.
    fixture::key_rotation(&c, 12, {0.25f, 1.0f, 1.75f},
                          {glm::angleAxis(0.0f, kZ), glm::angleAxis(0.6f, kAxis), glm::angleAxis(2.4f, kAxis)});
    c.joints[12].pre = rig::Extrapolation::kRepeat;
    c.joints[12].post = rig::Extrapolation::kLinear;
    // 13: a cubic-spline translation: the general sampler's (tangents for every translation key).
    fixture::key_translation(&c, 13, {0.0f, 1.0f, 2.0f}, {glm::vec3(0), glm::vec3(1, 1, 0), glm::vec3(0, 2, 1)},
                             rig::Interpolation::kCubicSpline);
    c.translation_in_tangents.assign(c.translation_values.size(), glm::vec3(0.5f, -0.5f, 1.0f));
    c.translation_out_tangents.assign(c.translation_values.size(), glm::vec3(-1.0f, 0.5f, 0.0f));
    ASSERT_EQ(rig::validate(c, 14), "");
  }
};

TEST_F(MixedClip, JointsAreSortedIntoLanesAndTheGeneralSampler) {
  rig::detail::SamplingLanes lanes;
  lanes.reset(c, s.rest_trs.data());
  ASSERT_EQ(lanes.other_joints, std::vector<int32_t>{13});
  ASSERT_EQ(lanes.groups.size(), 3u);
  std::vector<int32_t> in_lanes;
  unsigned repeating = 0;
  for (const rig::detail::LaneGroup& g : lanes.groups)
    for (int l = 0; l < 4; ++l) {
      in_lanes.push_back(g.joint[l]);
      if (g.repeat_lanes & (1u << l)) repeating |= 1u << g.joint[l];
    }
  std::sort(in_lanes.begin(), in_lanes.end());
  EXPECT_EQ(in_lanes, (std::vector<int32_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
  EXPECT_EQ(repeating, (1u << 10) | (1u << 12));
}

// Joints keyed at the same times are grouped so that each channel of a group refills its four
// lanes at once: on the synthetic rig whose joints' keys cover four different ranges (in turn
// over the joints), every channel of every full group.
TEST(SamplingLanes, JointsWithTheSameKeyTimesShareGroups) {
  rig::SyntheticRigSpec spec;
  spec.vertices = 200;
  spec.joints = 64;
  spec.late_start_s = spec.early_end_s = 0.5f;
  const rig::Rig r = rig::make_synthetic_rig(spec);
  rig::detail::SamplingLanes lanes;
  lanes.reset(r.clips[0], r.skeleton.rest_trs.data());
  ASSERT_EQ(lanes.groups.size(), 16u);
  EXPECT_EQ(lanes.timelines.timelines.size(), 4u);  // one per key range, shared by all three channels
  for (const rig::detail::LaneGroup& g : lanes.groups)
    for (int c = 0; c < 3; ++c) EXPECT_GE(g.shared_timeline[c], 0);
}

// Lanes that hold one value for good do not keep the others from sharing a refill.
TEST(SamplingLanes, HeldLanesLeaveTheOthersSharing) {
  const rig::Skeleton s = fixture::chain(4);
  rig::Clip c = fixture::empty_clip(4, 2.0f);
  const std::vector<float> times = {0.2f, 0.9f, 1.5f};
  for (int j = 0; j < 4; ++j) {
    fixture::key_translation(&c, j, times, {glm::vec3(0), glm::vec3(0.1f * j, 1, 0), glm::vec3(1, 0, 0)});
    if (j < 2) {
      fixture::key_rotation(&c, j, times,
                            {glm::angleAxis(0.1f * j, kZ), glm::angleAxis(0.5f, kAxis), glm::angleAxis(-0.4f, kZ)});
    } else {
      fixture::key_rotation(&c, j, {0.5f}, {glm::angleAxis(0.3f * j, kAxis)});
    }
  }
  rig::detail::SamplingLanes lanes;
  lanes.reset(c, s.rest_trs.data());
  ASSERT_EQ(lanes.groups.size(), 1u);
  const rig::detail::LaneGroup& g = lanes.groups[0];
  EXPECT_EQ(g.shared_lanes[0], 0xFu);
  unsigned keyed = 0;
  for (int l = 0; l < 4; ++l)
    if (g.joint[l] < 2) keyed |= 1u << l;
  EXPECT_EQ(g.shared_lanes[1], keyed);
  EXPECT_EQ(g.shared_timeline[2], -1);  // no scale keys anywhere
  play_and_scrub(c, s, 1e-5f, "held and shared");
  expect_history_free(c, s, "held and shared");
}

TEST_F(MixedClip, LanesSampleLikeTheGeneralSampler) {
  play_and_scrub(c, s, 1e-5f, "mixed");
}

TEST_F(MixedClip, LanesGiveTheSameBitsAfterASeekAsAfterPlayback) {
  expect_history_free(c, s, "mixed");
}

// Before and after their keys the lanes write their joints themselves: nothing is left for the
// general sampler.
TEST_F(MixedClip, AGroupWritesEveryLaneOutsideTheKeysToo) {
  rig::detail::SamplingLanes lanes;
  lanes.reset(c, s.rest_trs.data());
  for (float t : {0.0f, 0.1f, 1.9f, 2.0f}) {
    std::vector<glm::mat4> out(14, glm::mat4(0.0f));
    for (rig::detail::LaneGroup& g : lanes.groups)
      rig::detail::sample_lane_group(c, &lanes.timelines, t, &g, out.data());
    for (int j = 1; j <= 12; ++j) {
      ASSERT_NE(out[j], glm::mat4(0.0f)) << "joint " << j << " t " << t;
      EXPECT_TRUE(testing_math::near_mat4(out[j], rig::to_matrix(rig::probe_joint(c, s, j, t).local), 1e-5f))
          << "joint " << j << " t " << t;
    }
  }
}

TEST(SamplingLanes, SyntheticAndDemoRigsSampleLikeTheGeneralSampler) {
  rig::SyntheticRigSpec spec;
  spec.vertices = 200;
  spec.joints = 65;
  const rig::Rig synthetic = rig::make_synthetic_rig(spec);
  play_and_scrub(synthetic.clips[0], synthetic.skeleton, 1e-4f, "synthetic");
  expect_history_free(synthetic.clips[0], synthetic.skeleton, "synthetic");
  spec.late_start_s = spec.early_end_s = 0.5f;
  const rig::Rig partial = rig::make_synthetic_rig(spec);
  play_and_scrub(partial.clips[0], partial.skeleton, 1e-4f, "synthetic with partial keys");
  expect_history_free(partial.clips[0], partial.skeleton, "synthetic with partial keys");
  for (const std::string& name : rig::demo_rig_names()) {
    rig::Rig demo;
    ASSERT_TRUE(rig::make_demo_rig(name, &demo));
    for (const rig::Clip& clip : demo.clips) play_and_scrub(clip, demo.skeleton, 1e-4f, name + " " + clip.name);
  }
}

}  // namespace
