// bake_linear_clip: the baked clip has only linear tracks and plays like the original at every
// time, except within the slivers where a step or a repeat seam jumps.

#include "rig/linear_bake.h"

#include <gtest/gtest.h>

#include "rig/clip_fixture.h"
#include "rig/sampler.h"
#include "test_math.h"

namespace {

using testing_math::near_vec3;
using testing_math::same_rotation;

constexpr int kSamples = 997;  // sample times, not a divisor of any key interval used here

// Every track of every joint is linear and has no tangents.
void expect_linear(const rig::Clip& c) {
  for (const rig::JointChannels& j : c.joints)
    for (const rig::Track* t : {&j.translation, &j.rotation, &j.scale})
      EXPECT_EQ(t->interpolation, rig::Interpolation::kLinear);
  EXPECT_TRUE(c.translation_in_tangents.empty());
  EXPECT_TRUE(c.rotation_out_tangents.empty());
}

// Both clips give the same local transforms at kSamples times over [0, duration], skipping
// times within `skip` of any time in `jumps`.
void expect_same_play(const rig::Clip& a, const rig::Clip& b, const rig::Skeleton& s, float tolerance,
                      const std::vector<float>& jumps = {}, float skip = 0.0f) {
  for (int i = 0; i <= kSamples; ++i) {
    const float t = a.duration_s * static_cast<float>(i) / kSamples;
    bool near_jump = false;
    for (float j : jumps) near_jump = near_jump || std::fabs(t - j) <= skip;
    if (near_jump) continue;
    for (int joint = 0; joint < s.joint_count(); ++joint) {
      const rig::Transform x = rig::probe_joint(a, s, joint, t).local;
      const rig::Transform y = rig::probe_joint(b, s, joint, t).local;
      ASSERT_TRUE(near_vec3(x.translation, y.translation, tolerance)) << "joint " << joint << " at " << t;
      ASSERT_TRUE(same_rotation(x.rotation, y.rotation, tolerance)) << "joint " << joint << " at " << t;
      ASSERT_TRUE(near_vec3(x.scale, y.scale, tolerance)) << "joint " << joint << " at " << t;
    }
  }
}

TEST(LinearBake, LinearTracksKeepTheirKeys) {
  const rig::Skeleton s = fixture::chain(2);
  rig::Clip c = fixture::empty_clip(2, 1.0f);
  fixture::key_translation(&c, 1, {0.0f, 0.4f, 1.0f}, {glm::vec3(1, 0, 0), glm::vec3(1, 2, 0), glm::vec3(0, 1, 0)});
  const rig::Clip b = rig::bake_linear_clip(c, s, {});
  expect_linear(b);
  ASSERT_EQ(b.joints[1].translation.count, 3u);
  const rig::Track& bt = b.joints[1].translation;
  EXPECT_EQ(std::vector<float>(b.times_s(bt), b.times_s(bt) + bt.count),
            std::vector<float>(c.times_s(c.joints[1].translation), c.times_s(c.joints[1].translation) + 3));
  EXPECT_EQ(b.joints[0].animated(), false);
  EXPECT_EQ(b.name, c.name);
  EXPECT_EQ(b.duration_s, c.duration_s);
  expect_same_play(c, b, s, 1e-6f);
}

TEST(LinearBake, StepTracksJumpWithinASliver) {
  const rig::Skeleton s = fixture::chain(2);
  rig::Clip c = fixture::empty_clip(2, 1.5f);
  fixture::key_translation(&c, 1, {0.0f, 0.5f, 1.5f}, {glm::vec3(0), glm::vec3(2, 0, 0), glm::vec3(0, 3, 0)},
                           rig::Interpolation::kStep);
  const rig::Clip b = rig::bake_linear_clip(c, s, {});
  expect_linear(b);
  EXPECT_EQ(b.joints[1].translation.count, 5u);  // each change gets a key just before it
  expect_same_play(c, b, s, 1e-6f, {0.5f, 1.5f}, 2e-3f);
  // At a key itself the step has already changed, as in the original.
  EXPECT_TRUE(near_vec3(rig::probe_joint(b, s, 1, 0.5f).local.translation, glm::vec3(2, 0, 0), 1e-6f));
}

TEST(LinearBake, CubicSplineTracksFollowTheCurve) {
  const rig::Skeleton s = fixture::chain(2);
  rig::Clip c = fixture::empty_clip(2, 2.0f);
  fixture::key_translation(&c, 1, {0.0f, 1.0f, 2.0f}, {glm::vec3(0), glm::vec3(4, 1, 0), glm::vec3(0, 2, 0)},
                           rig::Interpolation::kCubicSpline);
  c.translation_in_tangents = {glm::vec3(0), glm::vec3(-6, 0, 0), glm::vec3(0, 3, 0)};
  c.translation_out_tangents = {glm::vec3(9, 0, 0), glm::vec3(6, 2, 0), glm::vec3(0)};
  const rig::Clip b = rig::bake_linear_clip(c, s, {});
  expect_linear(b);
  EXPECT_GT(b.joints[1].translation.count, 10u);
  EXPECT_LE(b.joints[1].translation.count, 2u * 1024u + 1u);
  // 1e-5 of the largest value (4) between keys, checked at quarter points; a little more elsewhere.
  expect_same_play(c, b, s, 1e-4f);
}

TEST(LinearBake, SharedTimesKeyEveryTrackTogether) {
  const rig::Skeleton s = fixture::chain(3);
  rig::Clip c = fixture::empty_clip(3, 1.0f);
  fixture::key_translation(&c, 1, {0.0f, 1.0f}, {glm::vec3(1, 0, 0), glm::vec3(1, 1, 0)});
  fixture::key_rotation(
      &c, 1, {0.0f, 0.3f, 0.6f},
      {glm::quat(1, 0, 0, 0), glm::angleAxis(1.0f, glm::vec3(0, 0, 1)), glm::angleAxis(2.5f, glm::vec3(0, 0, 1))});
  fixture::key_scale(&c, 2, {0.5f}, {glm::vec3(2.0f)});
  const rig::Clip b = rig::bake_linear_clip(c, s, {true, 1});
  expect_linear(b);
  for (int j : {1, 2}) {
    const rig::JointChannels& jc = b.joints[static_cast<size_t>(j)];
    ASSERT_EQ(jc.translation.count, jc.rotation.count) << j;
    ASSERT_EQ(jc.translation.count, jc.scale.count) << j;
    for (uint32_t k = 0; k < jc.translation.count; ++k) {
      EXPECT_EQ(b.times_s(jc.translation)[k], b.times_s(jc.rotation)[k]);
      EXPECT_EQ(b.times_s(jc.translation)[k], b.times_s(jc.scale)[k]);
    }
  }
  EXPECT_EQ(b.joints[1].translation.count, 4u);  // 0, 0.3, 0.6, 1
  expect_same_play(c, b, s, 1e-5f);
}

TEST(LinearBake, MinChannelsAddsJointsHeldAtRest) {
  const rig::Skeleton s = fixture::chain(3);
  rig::Clip c = fixture::empty_clip(3, 2.0f);
  fixture::key_translation(&c, 2, {0.0f, 2.0f}, {glm::vec3(1, 0, 0), glm::vec3(1, 1, 0)});
  const rig::Clip b = rig::bake_linear_clip(c, s, {false, 2});
  EXPECT_TRUE(b.joints[0].animated());
  EXPECT_FALSE(b.joints[1].animated());
  EXPECT_EQ(b.channel_count(), 2);
  expect_same_play(c, b, s, 1e-6f);
  // A clip that animates nothing still gets a channel.
  const rig::Clip none = rig::bake_linear_clip(fixture::empty_clip(3, 1.0f), s, {});
  EXPECT_EQ(none.channel_count(), 1);
}

TEST(LinearBake, TheDurationGetsAKeyWhenNoneReachesIt) {
  const rig::Skeleton s = fixture::chain(2);
  rig::Clip c = fixture::empty_clip(2, 3.0f);
  fixture::key_translation(&c, 1, {0.0f, 1.0f}, {glm::vec3(1, 0, 0), glm::vec3(1, 1, 0)});
  for (bool shared : {false, true}) {
    const rig::Clip b = rig::bake_linear_clip(c, s, {shared, 1});
    float latest = 0.0f;
    for (float t : b.key_times_s) latest = std::max(latest, t);
    EXPECT_EQ(latest, 3.0f) << shared;
    expect_same_play(c, b, s, 1e-6f);
  }
}

TEST(LinearBake, ExtrapolationIsWrittenOut) {
  const rig::Skeleton s = fixture::chain(2);
  rig::Clip c = fixture::empty_clip(2, 2.0f);
  fixture::key_translation(&c, 1, {0.5f, 0.75f, 1.0f}, {glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(1, 1, 0)});
  c.joints[1].pre = rig::Extrapolation::kLinear;
  c.joints[1].post = rig::Extrapolation::kRepeat;
  const rig::Clip b = rig::bake_linear_clip(c, s, {});
  expect_linear(b);
  EXPECT_EQ(b.joints[1].pre, rig::Extrapolation::kDefault);
  EXPECT_EQ(b.joints[1].post, rig::Extrapolation::kDefault);
  // Repeat seams every 0.5 s after the last key.
  expect_same_play(c, b, s, 1e-5f, {1.0f, 1.5f, 2.0f}, 2e-3f);
}

}  // namespace
