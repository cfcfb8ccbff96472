// rig::share_keys: tracks with equal key times share them, constant tracks keep one value, and
// the shared clip samples the same bits as the layout before sharing (one time and one value
// array entry per key of every track).

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "rig/clip.h"
#include "rig/clip_fixture.h"
#include "rig/demo_rig.h"
#include "rig/key_sharing.h"
#include "rig/synthetic_rig.h"

namespace {

const glm::vec3 kA(1, 2, 3), kB(4, 5, 6);
const glm::quat kQ = glm::angleAxis(0.5f, glm::vec3(0, 0, 1)), kR = glm::angleAxis(1.0f, glm::vec3(0, 1, 0));

// Every key time and every value a key reads, through the accessors.
void expect_same_keys(const rig::Clip& a, const rig::Clip& b) {
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (size_t j = 0; j < a.joints.size(); ++j)
    for (int c = 0; c < rig::kChannelCount; ++c) {
      const rig::Channel ch = static_cast<rig::Channel>(c);
      const rig::Track &ta = a.joints[j].track(ch), &tb = b.joints[j].track(ch);
      ASSERT_EQ(ta.count, tb.count) << j << " " << c;
      EXPECT_EQ(ta.interpolation, tb.interpolation);
      EXPECT_EQ(std::memcmp(a.times_s(ta), b.times_s(tb), ta.count * sizeof(float)), 0) << j << " " << c;
      for (uint32_t k = 0; k < ta.count; ++k) {
        const void* va = c == 1   ? static_cast<const void*>(&a.rotation_values[ta.value_index(k)])
                         : c == 0 ? static_cast<const void*>(&a.translation_values[ta.value_index(k)])
                                  : static_cast<const void*>(&a.scale_values[ta.value_index(k)]);
        const void* vb = c == 1   ? static_cast<const void*>(&b.rotation_values[tb.value_index(k)])
                         : c == 0 ? static_cast<const void*>(&b.translation_values[tb.value_index(k)])
                                  : static_cast<const void*>(&b.scale_values[tb.value_index(k)]);
        EXPECT_EQ(std::memcmp(va, vb, c == 1 ? sizeof(glm::quat) : sizeof(glm::vec3)), 0) << j << " " << c << " " << k;
      }
    }
}

TEST(ShareKeys, EqualTimesOfAnyChannelAreStoredOnceAndConstantTracksKeepOneValue) {
  rig::Clip raw = fixture::empty_clip(3, 2.0f);
  fixture::key_translation(&raw, 0, {0.0f, 1.0f, 2.0f}, {kA, kB, kA});
  fixture::key_rotation(&raw, 0, {0.0f, 1.0f, 2.0f}, {kQ, kQ, kQ});  // constant
  fixture::key_scale(&raw, 0, {0.0f, 1.0f, 2.0f}, {kA, kA, kA});     // constant
  fixture::key_translation(&raw, 1, {0.0f, 1.0f, 2.0f}, {kB, kB, kB});
  fixture::key_rotation(&raw, 1, {0.0f, 0.5f, 2.0f}, {kQ, kR, kQ});  // other times
  fixture::key_scale(&raw, 1, {0.25f}, {kA});                        // one key
  // +0 and -0 compare equal but are different bits: not constant.
  fixture::key_translation(&raw, 2, {0.0f, 0.5f}, {glm::vec3(0.0f), glm::vec3(-0.0f)});
  fixture::key_scale(&raw, 2, {0.0f, 1.0f, 2.0f}, {kA, kA, kB});  // equal but for the last key
  ASSERT_EQ(rig::validate(raw, 3), "");
  rig::Clip shared = raw;
  rig::share_keys(&shared);
  ASSERT_EQ(rig::validate(shared, 3), "");
  expect_same_keys(raw, shared);

  const rig::JointChannels &j0 = shared.joints[0], &j1 = shared.joints[1], &j2 = shared.joints[2];
  EXPECT_EQ(j0.translation.times_first, j0.rotation.times_first);
  EXPECT_EQ(j0.translation.times_first, j0.scale.times_first);
  EXPECT_EQ(j0.translation.times_first, j1.translation.times_first);
  EXPECT_NE(j0.translation.times_first, j1.rotation.times_first);
  EXPECT_FALSE(j0.translation.constant);
  EXPECT_TRUE(j0.rotation.constant);
  EXPECT_TRUE(j0.scale.constant);
  EXPECT_TRUE(j1.translation.constant);
  EXPECT_FALSE(j1.rotation.constant);
  EXPECT_FALSE(j1.scale.constant);  // a single key is one value already
  EXPECT_FALSE(j2.translation.constant);
  EXPECT_FALSE(j2.scale.constant);
  EXPECT_EQ(j0.rotation.count, 3u);  // the file's key count stays
  EXPECT_EQ(j0.rotation.value_count(), 1u);
  EXPECT_EQ(shared.translation_values.size(), 3u + 1u + 2u);
  EXPECT_EQ(shared.rotation_values.size(), 1u + 3u);
  EXPECT_EQ(shared.scale_values.size(), 1u + 1u + 3u);
  EXPECT_LT(fixture::key_bytes(shared), fixture::key_bytes(raw));

  rig::Clip again = shared;
  rig::share_keys(&again);
  EXPECT_EQ(again.key_times_s, shared.key_times_s);
  EXPECT_EQ(again.translation_values, shared.translation_values);
  expect_same_keys(shared, again);

  const rig::Skeleton s = fixture::chain(3);
  for (rig::Extrapolation mode :
       {rig::Extrapolation::kDefault, rig::Extrapolation::kLinear, rig::Extrapolation::kRepeat}) {
    rig::Clip a = raw, b = shared;
    for (rig::Clip* c : {&a, &b})
      for (rig::JointChannels& jc : c->joints) jc.pre = jc.post = mode;
    fixture::expect_same_sampling(s, b, a, "hand clip");
  }
}

// Cubic tracks collapse only when their tangents are constant too.
TEST(ShareKeys, CubicTracksCollapseOnlyWithConstantTangents) {
  rig::Clip raw = fixture::empty_clip(2, 2.0f);
  fixture::key_translation(&raw, 0, {0.0f, 1.0f, 2.0f}, {kA, kA, kA}, rig::Interpolation::kCubicSpline);
  fixture::key_translation(&raw, 1, {0.0f, 1.0f, 2.0f}, {kB, kB, kB}, rig::Interpolation::kCubicSpline);
  raw.translation_in_tangents = {glm::vec3(1), glm::vec3(1), glm::vec3(1), glm::vec3(1), glm::vec3(2), glm::vec3(1)};
  raw.translation_out_tangents.assign(6, glm::vec3(-1));
  ASSERT_EQ(rig::validate(raw, 2), "");
  rig::Clip shared = raw;
  rig::share_keys(&shared);
  ASSERT_EQ(rig::validate(shared, 2), "");
  EXPECT_TRUE(shared.joints[0].translation.constant);
  EXPECT_FALSE(shared.joints[1].translation.constant);  // its tangents differ per key
  EXPECT_EQ(shared.translation_in_tangents.size(), shared.translation_values.size());
  expect_same_keys(raw, shared);
  fixture::expect_same_sampling(fixture::chain(2), shared, raw, "cubic clip");
}

TEST(ShareKeys, DemoAndSyntheticRigsSampleAsTheirUnsharedLayout) {
  for (const std::string& name : rig::demo_rig_names()) {
    rig::Rig r;
    ASSERT_TRUE(rig::make_demo_rig(name, &r)) << name;
    for (const rig::Clip& c : r.clips) {
      const rig::Clip plain = fixture::unshared(c);
      EXPECT_LT(fixture::key_bytes(c), fixture::key_bytes(plain)) << name;
      rig::Clip reshared = plain;
      rig::share_keys(&reshared);
      expect_same_keys(plain, reshared);
      fixture::expect_same_sampling(r.skeleton, c, plain, "demo:" + name);
    }
  }
  for (float late : {0.0f, 0.5f}) {
    rig::SyntheticRigSpec spec;
    spec.vertices = 200;
    spec.joints = 65;
    spec.late_start_s = spec.early_end_s = late;
    const rig::Rig r = rig::make_synthetic_rig(spec);
    const rig::Clip plain = fixture::unshared(r.clips[0]);
    // Every channel of every joint keyed over one of the spec's ranges (one, or four in turn)
    // shares that range's times: 3 * 65 copies before.
    const size_t per_track = r.clips[0].joints[0].translation.count;
    EXPECT_LE(r.clips[0].key_times_s.size(), 4 * per_track) << late;
    if (late == 0.0f) {
      EXPECT_EQ(r.clips[0].key_times_s.size(), per_track);
      EXPECT_EQ(plain.key_times_s.size(), 3u * 65u * per_track);
    }
    fixture::expect_same_sampling(r.skeleton, r.clips[0], plain, "synthetic, late " + std::to_string(late));
  }
}

}  // namespace
