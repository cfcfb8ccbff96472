#include "rig/rig_codec.h"

#include <cstring>

#include <gtest/gtest.h>

#include "rig/demo_rig.h"
#include "rig/synthetic_rig.h"

namespace {

void expect_same(const rig::Rig& a, const rig::Rig& b) {
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.skeleton.names, b.skeleton.names);
  EXPECT_EQ(a.skeleton.parents, b.skeleton.parents);
  EXPECT_EQ(a.skeleton.rest_local, b.skeleton.rest_local);
  EXPECT_EQ(a.skeleton.inverse_bind, b.skeleton.inverse_bind);
  EXPECT_EQ(a.skeleton.flags, b.skeleton.flags);
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t i = 0; i < a.meshes.size(); ++i) {
    EXPECT_EQ(a.meshes[i].name, b.meshes[i].name);
    EXPECT_EQ(a.meshes[i].positions, b.meshes[i].positions);
    EXPECT_EQ(a.meshes[i].normals, b.meshes[i].normals);
    EXPECT_EQ(a.meshes[i].indices, b.meshes[i].indices);
    EXPECT_EQ(a.meshes[i].color, b.meshes[i].color);
    EXPECT_EQ(a.meshes[i].authored.offsets, b.meshes[i].authored.offsets);
    ASSERT_EQ(a.meshes[i].authored.influences.size(), b.meshes[i].authored.influences.size());
    EXPECT_EQ(std::memcmp(a.meshes[i].authored.influences.data(), b.meshes[i].authored.influences.data(),
                          a.meshes[i].authored.influences.size() * sizeof(rig::Influence)),
              0);
  }
  ASSERT_EQ(a.clips.size(), b.clips.size());
  for (size_t i = 0; i < a.clips.size(); ++i) {
    EXPECT_EQ(a.clips[i].name, b.clips[i].name);
    EXPECT_EQ(a.clips[i].duration_s, b.clips[i].duration_s);
    EXPECT_EQ(a.clips[i].ticks_per_second_raw, b.clips[i].ticks_per_second_raw);
    EXPECT_EQ(a.clips[i].rotation_values, b.clips[i].rotation_values);
    EXPECT_EQ(a.clips[i].translation_times_s, b.clips[i].translation_times_s);
    EXPECT_EQ(a.clips[i].joints.size(), b.clips[i].joints.size());
  }
  ASSERT_EQ(a.warnings.size(), b.warnings.size());
  for (size_t i = 0; i < a.warnings.size(); ++i) EXPECT_EQ(a.warnings[i].message, b.warnings[i].message);
}

rig::Rig mannequin() {
  rig::Rig r;
  EXPECT_TRUE(rig::make_demo_rig("mannequin", &r));
  r.warnings.push_back({"test.code", "a warning travels too"});
  return r;
}

TEST(RigCodec, RoundTripsEveryField) {
  const rig::Rig a = mannequin();
  std::string bytes;
  rig::encode_rig(a, &bytes);
  rig::Rig b;
  std::string error;
  ASSERT_TRUE(rig::decode_rig(bytes, &b, &error)) << error;
  expect_same(a, b);

  rig::SyntheticRigSpec spec;
  spec.vertices = 500;
  spec.joints = 30;
  const rig::Rig s = rig::make_synthetic_rig(spec);
  bytes.clear();
  rig::encode_rig(s, &bytes);
  ASSERT_TRUE(rig::decode_rig(bytes, &b, &error)) << error;
  expect_same(s, b);
}

TEST(RigCodec, EveryTruncationIsRefused) {
  rig::Rig a;
  ASSERT_TRUE(rig::make_demo_rig("arm", &a));
  std::string bytes;
  rig::encode_rig(a, &bytes);
  for (size_t cut = 0; cut < bytes.size(); ++cut) {
    rig::Rig b;
    std::string error;
    ASSERT_FALSE(rig::decode_rig(bytes.substr(0, cut), &b, &error)) << cut;
    ASSERT_FALSE(error.empty());
  }
}

TEST(RigCodec, TrailingBytesHugeCountsAndBadReferencesAreRefused) {
  rig::Rig a;
  ASSERT_TRUE(rig::make_demo_rig("arm", &a));
  std::string bytes;
  rig::encode_rig(a, &bytes);
  rig::Rig b;
  std::string error;
  EXPECT_FALSE(rig::decode_rig(bytes + "x", &b, &error));
  EXPECT_NE(error.find("trailing"), std::string::npos);

  // The source string's length (right after the 8-byte magic) claims far more than there is.
  std::string huge = bytes;
  const uint64_t n = uint64_t{1} << 60;
  std::memcpy(&huge[8], &n, sizeof n);
  EXPECT_FALSE(rig::decode_rig(huge, &b, &error));

  // A parent index past the skeleton decodes but fails validation.
  rig::Rig bad = a;
  bad.skeleton.parents.back() = 1000;
  bytes.clear();
  rig::encode_rig(bad, &bytes);
  EXPECT_FALSE(rig::decode_rig(bytes, &b, &error));
  EXPECT_NE(error.find("inconsistent"), std::string::npos);

  // Parents that precede their children but out of depth-first pre-order: the import child's
  // answer is refused before the editor's tree printers see it.
  rig::Rig unordered = mannequin();
  unordered.skeleton.parents[static_cast<size_t>(rig::find_joint(unordered.skeleton, "thigh_l"))] =
      rig::find_joint(unordered.skeleton, "hand_l");
  bytes.clear();
  rig::encode_rig(unordered, &bytes);
  EXPECT_FALSE(rig::decode_rig(bytes, &b, &error));
  EXPECT_NE(error.find("depth-first pre-order"), std::string::npos) << error;

  EXPECT_FALSE(rig::decode_rig("not a rig at all", &b, &error));
}

}  // namespace
