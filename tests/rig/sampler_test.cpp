#include "rig/sampler.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

#include "rig/clip_fixture.h"
#include "rig/detail/sampling_cursor.h"
#include "test_math.h"

using testing_math::near_vec3;
using testing_math::same_rotation;

namespace {

constexpr float kTol = 1e-5f;
const glm::vec3 kZ(0.0f, 0.0f, 1.0f);

// One joint whose translation x follows keys at times 0, 1, 3 with values 0, 10, 30.
struct LinearTrack : ::testing::Test {
  rig::Skeleton skeleton = fixture::chain(1);
  rig::Clip clip = fixture::empty_clip(1, 3.0f);
  void SetUp() override {
    fixture::key_translation(&clip, 0, {0.0f, 1.0f, 3.0f}, {glm::vec3(0), glm::vec3(10, 0, 0), glm::vec3(30, 0, 0)});
  }
  float x_at(float t) { return rig::probe_joint(clip, skeleton, 0, t).translation.result.x; }
};

TEST(Slerp, TakesTheShortArcAndReportsTheNegation) {
  const glm::quat a(1, 0, 0, 0);
  const glm::quat b = -glm::angleAxis(0.4f, kZ);  // same rotation, far hemisphere
  bool negated = false;
  const glm::quat mid = rig::slerp_shortest(a, b, 0.5f, &negated);
  EXPECT_TRUE(negated);
  EXPECT_TRUE(same_rotation(mid, glm::angleAxis(0.2f, kZ), kTol));
  EXPECT_GT(mid.w, 0.0f);  // stayed in a's hemisphere
  negated = true;
  rig::slerp_shortest(a, glm::angleAxis(0.4f, kZ), 0.5f, &negated);
  EXPECT_FALSE(negated);
}

TEST(Slerp, ResultIsUnitAndEndsAreExact) {
  const glm::quat a = glm::angleAxis(0.3f, glm::normalize(glm::vec3(1, 2, 3)));
  const glm::quat b = glm::angleAxis(2.5f, glm::normalize(glm::vec3(-1, 0, 1)));
  for (float t : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) EXPECT_NEAR(glm::length(rig::slerp_shortest(a, b, t)), 1.0f, kTol);
  EXPECT_TRUE(same_rotation(rig::slerp_shortest(a, b, 0.0f), a, kTol));
  EXPECT_TRUE(same_rotation(rig::slerp_shortest(a, b, 1.0f), b, kTol));
}

TEST(Slerp, NearlyEqualKeysStayFinite) {
  const glm::quat a = glm::angleAxis(1.0f, kZ);
  const glm::quat b = glm::angleAxis(1.0f + 1e-7f, kZ);
  const glm::quat r = rig::slerp_shortest(a, b, 0.5f);
  EXPECT_TRUE(std::isfinite(r.w) && std::isfinite(r.z));
  EXPECT_TRUE(same_rotation(r, a, 1e-5f));
}

// The sampler's trigonometry-free slerp (keys under 1 rad apart) against the exact formula.
TEST(Slerp, SampledRotationsMatchExactSlerpWithinAMillionth) {
  rig::Skeleton s = fixture::chain(1);
  // The fast path covers quaternions up to 1 rad apart, rotations up to 2 rad.
  for (float angle : {0.0f, 1e-4f, 0.01f, 0.2f, 0.6f, 0.99f, 1.3f, 1.9f, 1.99f, 2.5f, 3.1f}) {
    rig::Clip c = fixture::empty_clip(1, 1.0f);
    const glm::quat a = glm::angleAxis(0.3f, glm::normalize(glm::vec3(1, 2, 3)));
    const glm::quat b = glm::angleAxis(angle, glm::normalize(glm::vec3(-2, 1, 0.5f))) * a;
    fixture::key_rotation(&c, 0, {0.0f, 1.0f}, {a, b});
    for (int i = 0; i <= 64; ++i) {
      const float t = static_cast<float>(i) / 64.0f;
      const glm::quat sampled = rig::probe_joint(c, s, 0, t).local.rotation;
      EXPECT_TRUE(same_rotation(sampled, rig::slerp_shortest(a, b, t), 1e-6f)) << "angle " << angle << " t " << t;
    }
  }
}

TEST_F(LinearTrack, FactorAtAndBetweenKeys) {
  rig::JointProbe p = rig::probe_joint(clip, skeleton, 0, 2.0f);
  EXPECT_EQ(p.translation.method, rig::SampleMethod::kLinear);
  EXPECT_EQ(p.translation.key_before, 1);
  EXPECT_EQ(p.translation.key_after, 2);
  EXPECT_NEAR(p.translation.factor_raw, 0.5f, kTol);
  EXPECT_NEAR(p.translation.factor, 0.5f, kTol);
  EXPECT_NEAR(p.translation.result.x, 20.0f, kTol);

  p = rig::probe_joint(clip, skeleton, 0, 1.0f);  // exactly on a key: it starts the next segment
  EXPECT_EQ(p.translation.key_before, 1);
  EXPECT_NEAR(p.translation.factor, 0.0f, kTol);
  EXPECT_NEAR(p.translation.result.x, 10.0f, kTol);

  p = rig::probe_joint(clip, skeleton, 0, 3.0f);  // the last key ends the last segment
  EXPECT_EQ(p.translation.key_before, 1);
  EXPECT_EQ(p.translation.key_after, 2);
  EXPECT_NEAR(p.translation.factor, 1.0f, kTol);
  EXPECT_NEAR(p.translation.result.x, 30.0f, kTol);

  EXPECT_NEAR(x_at(0.0f), 0.0f, kTol);
  EXPECT_NEAR(x_at(0.25f), 2.5f, kTol);
}

TEST_F(LinearTrack, DefaultAndConstantExtrapolationHoldTheEndKeys) {
  const float later[] = {0.5f, 1.0f, 3.0f};  // first key later than the clip start
  std::copy(later, later + 3, clip.key_times_s.begin() + clip.joints[0].translation.time_index(0));
  for (rig::Extrapolation mode : {rig::Extrapolation::kDefault, rig::Extrapolation::kConstant}) {
    clip.joints[0].pre = clip.joints[0].post = mode;
    const rig::JointProbe before = rig::probe_joint(clip, skeleton, 0, 0.2f);
    EXPECT_EQ(before.translation.method, rig::SampleMethod::kHoldFirst);
    EXPECT_NEAR(before.translation.result.x, 0.0f, kTol);
    const rig::JointProbe after = rig::probe_joint(clip, skeleton, 0, 5.0f);
    EXPECT_EQ(after.translation.method, rig::SampleMethod::kHoldLast);
    EXPECT_NEAR(after.translation.result.x, 30.0f, kTol);
  }
}

TEST_F(LinearTrack, LinearExtrapolationContinuesTheEndSlopes) {
  clip.joints[0].pre = clip.joints[0].post = rig::Extrapolation::kLinear;
  const rig::JointProbe after = rig::probe_joint(clip, skeleton, 0, 4.0f);
  EXPECT_EQ(after.translation.method, rig::SampleMethod::kExtrapolate);
  EXPECT_NEAR(after.translation.factor_raw, 1.5f, kTol);
  EXPECT_NEAR(after.translation.result.x, 40.0f, kTol);
  EXPECT_NEAR(x_at(-1.0f), -10.0f, kTol);
}

TEST_F(LinearTrack, RepeatExtrapolationWrapsIntoTheKeyRange) {
  clip.joints[0].post = rig::Extrapolation::kRepeat;
  const rig::JointProbe p = rig::probe_joint(clip, skeleton, 0, 5.0f);  // 5 - 3 = 2 into a 3 s range
  EXPECT_NEAR(p.translation.sample_time_s, 2.0f, kTol);
  EXPECT_NEAR(p.translation.result.x, 20.0f, kTol);
}

TEST_F(LinearTrack, ForwardPlaybackWithTheCursorMatchesRandomAccess) {
  rig::detail::SamplingCursor cursor;
  cursor.reset(clip, skeleton);
  std::vector<glm::mat4> local(1);
  for (int frame = 0; frame <= 200; ++frame) {
    const float t = 3.0f * static_cast<float>(frame) / 200.0f;
    rig::detail::sample_clip(clip, skeleton, t, &cursor, &local);
    EXPECT_NEAR(local[0][3].x, x_at(t), kTol) << "t = " << t;
  }
  // A backwards jump falls back to the binary search.
  rig::detail::sample_clip(clip, skeleton, 0.5f, &cursor, &local);
  EXPECT_NEAR(local[0][3].x, 5.0f, kTol);
}

TEST(Sampler, SingleKeyChannelsHoldTheirValueAtEveryTime) {
  rig::Skeleton s = fixture::chain(1);
  rig::Clip c = fixture::empty_clip(1, 2.0f);
  fixture::key_translation(&c, 0, {0.7f}, {glm::vec3(1, 2, 3)});
  for (float t : {0.0f, 0.7f, 1.5f, 2.0f}) {
    const rig::JointProbe p = rig::probe_joint(c, s, 0, t);
    EXPECT_EQ(p.translation.method, rig::SampleMethod::kSingleKey);
    EXPECT_TRUE(near_vec3(glm::vec3(p.translation.result), glm::vec3(1, 2, 3), kTol));
  }
}

TEST(Sampler, ChannelsWithoutKeysUseTheRestComponent) {
  rig::Skeleton s = fixture::chain(2);
  s.rest_trs[1].scale = glm::vec3(2.0f);
  s.rest_local[1] = rig::to_matrix(s.rest_trs[1]);
  rig::Clip c = fixture::empty_clip(2, 1.0f);
  fixture::key_rotation(&c, 1, {0.0f, 1.0f}, {glm::quat(1, 0, 0, 0), glm::angleAxis(1.0f, kZ)});
  const rig::JointProbe p = rig::probe_joint(c, s, 1, 0.5f);
  EXPECT_EQ(p.translation.method, rig::SampleMethod::kRest);
  EXPECT_EQ(p.scale.method, rig::SampleMethod::kRest);
  EXPECT_EQ(p.rotation.method, rig::SampleMethod::kSlerp);
  EXPECT_TRUE(near_vec3(p.local.translation, glm::vec3(1, 0, 0), kTol));
  EXPECT_TRUE(near_vec3(p.local.scale, glm::vec3(2.0f), kTol));
  EXPECT_TRUE(same_rotation(p.local.rotation, glm::angleAxis(0.5f, kZ), kTol));
  // A joint with no channel at all keeps its rest matrix exactly.
  const rig::JointProbe root = rig::probe_joint(c, s, 0, 0.5f);
  EXPECT_FALSE(root.animated);
}

TEST(Sampler, StepHoldsTheKeyBefore) {
  rig::Skeleton s = fixture::chain(1);
  rig::Clip c = fixture::empty_clip(1, 2.0f);
  fixture::key_translation(&c, 0, {0.0f, 1.0f, 2.0f}, {glm::vec3(0), glm::vec3(5, 0, 0), glm::vec3(9, 0, 0)},
                           rig::Interpolation::kStep);
  EXPECT_NEAR(rig::probe_joint(c, s, 0, 0.99f).translation.result.x, 0.0f, kTol);
  EXPECT_NEAR(rig::probe_joint(c, s, 0, 1.0f).translation.result.x, 5.0f, kTol);
  EXPECT_NEAR(rig::probe_joint(c, s, 0, 2.0f).translation.result.x, 9.0f, kTol);
  EXPECT_EQ(rig::probe_joint(c, s, 0, 1.5f).translation.method, rig::SampleMethod::kStep);
}

TEST(Sampler, CubicSplineFollowsTheHermiteBasis) {
  rig::Skeleton s = fixture::chain(1);
  rig::Clip c = fixture::empty_clip(1, 2.0f);
  fixture::key_translation(&c, 0, {0.0f, 2.0f}, {glm::vec3(0), glm::vec3(1, 0, 0)}, rig::Interpolation::kCubicSpline);
  c.translation_in_tangents = {glm::vec3(0), glm::vec3(0)};
  c.translation_out_tangents = {glm::vec3(3, 0, 0), glm::vec3(0)};
  // s = 0.5, dt = 2: p = 0.5*p0 + 0.125*m0*dt + 0.5*p1 - 0.125*m1*dt = 0.5 + 0.75 = 1.25
  const rig::JointProbe p = rig::probe_joint(c, s, 0, 1.0f);
  EXPECT_EQ(p.translation.method, rig::SampleMethod::kCubicSpline);
  EXPECT_NEAR(p.translation.result.x, 1.25f, kTol);
  EXPECT_NEAR(rig::probe_joint(c, s, 0, 2.0f).translation.result.x, 1.0f, kTol);
}

TEST(Sampler, DuplicateKeyTimesGiveFiniteValues) {
  rig::Skeleton s = fixture::chain(1);
  rig::Clip c = fixture::empty_clip(1, 2.0f);
  fixture::key_translation(&c, 0, {0.0f, 1.0f, 1.0f, 2.0f},
                           {glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(5, 0, 0), glm::vec3(6, 0, 0)});
  for (float t : {0.5f, 1.0f, 1.5f}) EXPECT_TRUE(std::isfinite(rig::probe_joint(c, s, 0, t).translation.result.x));
  EXPECT_NEAR(rig::probe_joint(c, s, 0, 1.0f).translation.result.x, 5.0f, kTol);
}

TEST(ClipTime, LoopsAndClamps) {
  rig::Clip c = fixture::empty_clip(0, 2.0f);
  EXPECT_NEAR(rig::clip_time(c, 2.5f, true), 0.5f, kTol);
  EXPECT_NEAR(rig::clip_time(c, -0.5f, true), 1.5f, kTol);
  EXPECT_NEAR(rig::clip_time(c, 4.0f, true), 0.0f, kTol);
  EXPECT_NEAR(rig::clip_time(c, 2.5f, false), 2.0f, kTol);
  EXPECT_NEAR(rig::clip_time(c, -1.0f, false), 0.0f, kTol);
  EXPECT_EQ(rig::clip_time(c, std::numeric_limits<float>::quiet_NaN(), true), 0.0f);
  c.duration_s = 0.0f;  // a bind pose stored as a clip
  EXPECT_EQ(rig::clip_time(c, 1.0f, true), 0.0f);
  EXPECT_EQ(rig::clip_time(c, 1.0f, false), 0.0f);
}

TEST(SampleMethod, EveryMethodHasAName) {
  for (int m = 0; m <= static_cast<int>(rig::SampleMethod::kCubicSpline); ++m)
    EXPECT_STRNE(rig::to_string(static_cast<rig::SampleMethod>(m)), "?");
}

// JointProbe::channel gives the probe of each channel, in the order of rig::Channel.
TEST(Probe, ChannelNamesEachChannelsProbe) {
  rig::Skeleton skeleton = fixture::chain(1);
  rig::Clip clip = fixture::empty_clip(1, 1.0f);
  fixture::key_rotation(&clip, 0, {0.0f, 1.0f}, {glm::quat(1, 0, 0, 0), glm::angleAxis(1.0f, kZ)});
  const rig::JointProbe p = rig::probe_joint(clip, skeleton, 0, 0.5f);
  EXPECT_EQ(&p.channel(rig::Channel::kTranslation), &p.translation);
  EXPECT_EQ(&p.channel(rig::Channel::kRotation), &p.rotation);
  EXPECT_EQ(&p.channel(rig::Channel::kScale), &p.scale);
  EXPECT_EQ(p.channel(rig::Channel::kRotation).method, rig::SampleMethod::kSlerp);
  EXPECT_EQ(p.channel(rig::Channel::kTranslation).method, rig::SampleMethod::kRest);
}

}  // namespace
