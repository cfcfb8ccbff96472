// The four-joint fast path of sample_clip against the general sampler (probe_joint), on clips
// that exercise every way a joint can leave the fast path or fall back within it.

#include "rig/detail/sampling_lanes.h"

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

// Forward playback at 60 fps over the clip and past its end, then random jumps.
void play_and_scrub(const rig::Clip& clip, const rig::Skeleton& s, float tol, const std::string& what) {
  rig::detail::SamplingCursor cursor;
  cursor.reset(clip, s);
  const float d = clip.duration_s;
  for (float t = 0.0f; t <= d + 0.1f; t += 1.0f / 60.0f) expect_matches_general(clip, s, &cursor, t, tol, what);
  uint32_t state = 12345;
  for (int i = 0; i < 200; ++i) {
    state = state * 1664525u + 1013904223u;
    const float t = (d + 0.4f) * static_cast<float>(state >> 8) / 16777216.0f - 0.2f;
    expect_matches_general(clip, s, &cursor, t, tol, what);
  }
}

// Ten joints, one per way a joint's channels can be keyed.
struct MixedClip : ::testing::Test {
  rig::Skeleton s = fixture::chain(10);
  rig::Clip c = fixture::empty_clip(10, 2.0f);
  void SetUp() override {
    // 0: not animated. 1: translation only (rotation and scale from rest).
    fixture::key_translation(&c, 1, {0.0f, 0.7f, 2.0f}, {glm::vec3(0), glm::vec3(1, 2, 3), glm::vec3(-1, 0, 2)});
    // 2: a single rotation key.
    fixture::key_rotation(&c, 2, {0.4f}, {glm::angleAxis(0.8f, kAxis)});
    // 3: step translation: the general sampler's.
    fixture::key_translation(&c, 3, {0.0f, 1.0f, 2.0f}, {glm::vec3(0), glm::vec3(4, 0, 0), glm::vec3(1, 1, 1)},
                             rig::Interpolation::kStep);
    // 4: rotation keys only inside [0.5, 1.2]: held before and after, through the fall-back.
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
  }
};

TEST_F(MixedClip, JointsAreSortedIntoLanesAndTheGeneralSampler) {
  rig::detail::SamplingLanes lanes;
  lanes.reset(c, s.rest_trs.data());
  ASSERT_EQ(lanes.other_joints, std::vector<int32_t>{3});
  ASSERT_EQ(lanes.groups.size(), 2u);  // joints 1 2 4 5 | 6 7 8 9
  EXPECT_EQ(lanes.groups[0].joint[0], 1);
  EXPECT_EQ(lanes.groups[1].joint[3], 9);
}

TEST_F(MixedClip, LanesSampleLikeTheGeneralSampler) {
  play_and_scrub(c, s, 1e-5f, "mixed");
}

TEST_F(MixedClip, AGroupReportsTheLanesOutsideTheirKeys) {
  rig::detail::SamplingLanes lanes;
  lanes.reset(c, s.rest_trs.data());
  std::vector<uint32_t> ct(10, 0), cr(10, 0), cs(10, 0);
  std::vector<glm::mat4> out(10, glm::mat4(0.0f));
  // At 0.1 s joint 4 (lane 2 of group 0) is before its first rotation key, joints 6-9 before their
  // first scale key.
  EXPECT_EQ(rig::detail::sample_lane_group(c, 0.1f, &lanes.groups[0], ct.data(), cr.data(), cs.data(), out.data()),
            0b0100u);
  EXPECT_EQ(out[4], glm::mat4(0.0f));  // left for the caller
  EXPECT_NE(out[5], glm::mat4(0.0f));
  EXPECT_EQ(rig::detail::sample_lane_group(c, 0.1f, &lanes.groups[1], ct.data(), cr.data(), cs.data(), out.data()),
            0b1111u);
  EXPECT_EQ(rig::detail::sample_lane_group(c, 0.6f, &lanes.groups[1], ct.data(), cr.data(), cs.data(), out.data()), 0u);
}

TEST(SamplingLanes, SyntheticAndDemoRigsSampleLikeTheGeneralSampler) {
  rig::SyntheticRigSpec spec;
  spec.vertices = 200;
  spec.joints = 65;
  const rig::Rig synthetic = rig::make_synthetic_rig(spec);
  play_and_scrub(synthetic.clips[0], synthetic.skeleton, 1e-4f, "synthetic");
  for (const std::string& name : rig::demo_rig_names()) {
    rig::Rig demo;
    ASSERT_TRUE(rig::make_demo_rig(name, &demo));
    for (const rig::Clip& clip : demo.clips) play_and_scrub(clip, demo.skeleton, 1e-4f, name + " " + clip.name);
  }
}

}  // namespace
