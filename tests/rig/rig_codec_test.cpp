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
    EXPECT_EQ(a.meshes[i].texture, b.meshes[i].texture);
    EXPECT_EQ(a.meshes[i].uvs, b.meshes[i].uvs);
    EXPECT_EQ(a.meshes[i].authored.offsets, b.meshes[i].authored.offsets);
    ASSERT_EQ(a.meshes[i].authored.influences.size(), b.meshes[i].authored.influences.size());
    EXPECT_EQ(std::memcmp(a.meshes[i].authored.influences.data(), b.meshes[i].authored.influences.data(),
                          a.meshes[i].authored.influences.size() * sizeof(rig::Influence)),
              0);
  }
  ASSERT_EQ(a.textures.size(), b.textures.size());
  for (size_t i = 0; i < a.textures.size(); ++i) {
    EXPECT_EQ(a.textures[i].name, b.textures[i].name);
    EXPECT_EQ(a.textures[i].width, b.textures[i].width);
    EXPECT_EQ(a.textures[i].height, b.textures[i].height);
    EXPECT_EQ(a.textures[i].rgba, b.textures[i].rgba);
  }
  ASSERT_EQ(a.clips.size(), b.clips.size());
  for (size_t i = 0; i < a.clips.size(); ++i) {
    EXPECT_EQ(a.clips[i].name, b.clips[i].name);
    EXPECT_EQ(a.clips[i].duration_s, b.clips[i].duration_s);
    EXPECT_EQ(a.clips[i].ticks_per_second_raw, b.clips[i].ticks_per_second_raw);
    EXPECT_EQ(a.clips[i].rotation_values, b.clips[i].rotation_values);
    EXPECT_EQ(a.clips[i].key_times_s, b.clips[i].key_times_s);
    EXPECT_EQ(a.clips[i].joints.size(), b.clips[i].joints.size());
  }
  ASSERT_EQ(a.warnings.size(), b.warnings.size());
  for (size_t i = 0; i < a.warnings.size(); ++i) EXPECT_EQ(a.warnings[i].message, b.warnings[i].message);
}

// The demo arm with a 3 x 2 texture named `name` on its mesh, each texel a different colour, and
// texture coordinates that differ per vertex.
rig::Rig textured_arm(const std::string& name) {
  rig::Rig r;
  EXPECT_TRUE(rig::make_demo_rig("arm", &r));
  rig::Texture t;
  t.name = name;
  t.width = 3;
  t.height = 2;
  for (int i = 0; i < t.width * t.height * 4; ++i) t.rgba.push_back(static_cast<uint8_t>(17 * i + 3));
  r.textures.push_back(t);
  rig::Mesh& m = r.meshes.at(0);
  m.texture = 0;
  for (size_t v = 0; v < m.vertex_count(); ++v) m.uvs.emplace_back(0.01f * static_cast<float>(v), 1.0f - 0.02f * v);
  return r;
}

// The offset in `bytes` of the first byte after the only occurrence of `text`.
size_t after(const std::string& bytes, const std::string& text) {
  const size_t at = bytes.find(text);
  EXPECT_NE(at, std::string::npos);
  EXPECT_EQ(bytes.find(text, at + 1), std::string::npos) << "'" << text << "' is not unique";
  return at + text.size();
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

TEST(RigCodec, RoundTripsTexturesAndTextureCoordinates) {
  const rig::Rig a = textured_arm("checker.png");
  std::string bytes;
  rig::encode_rig(a, &bytes);
  rig::Rig b;
  std::string error;
  ASSERT_TRUE(rig::decode_rig(bytes, &b, &error)) << error;
  ASSERT_EQ(b.textures.size(), 1u);
  EXPECT_EQ(b.meshes.at(0).texture, 0);
  EXPECT_EQ(b.meshes.at(0).uvs.size(), b.meshes.at(0).vertex_count());
  expect_same(a, b);
}

TEST(RigCodec, TheOutputIsAllocatedOnceAtItsFinalSize) {
  // encode_rig counts its bytes first: a string grown by doubling would hold up to twice that.
  for (const rig::Rig& a : {mannequin(), textured_arm("checker.png")}) {
    std::string bytes;
    rig::encode_rig(a, &bytes);
    EXPECT_LE(bytes.capacity(), bytes.size() + 16) << a.source;
  }
}

TEST(RigCodec, CorruptTextureRecordsAreRefusedWithAReason) {
  const rig::Rig a = textured_arm("checker.png");
  std::string bytes;
  rig::encode_rig(a, &bytes);
  // The texture record: its name, then width and height (32-bit each), then the pixel count.
  const size_t width_at = after(bytes, "checker.png");
  rig::Rig b;
  std::string error;

  // A width that no longer matches the pixels decodes, and validation refuses it.
  std::string wrong_width = bytes;
  const int32_t four = 4;
  std::memcpy(&wrong_width[width_at], &four, sizeof four);
  EXPECT_FALSE(rig::decode_rig(wrong_width, &b, &error));
  EXPECT_NE(error.find("width x height x 4"), std::string::npos) << error;

  // A side past the limit, with pixels to match it claimed but absent: refused before any
  // allocation of that size.
  std::string too_wide = bytes;
  const int32_t wide = rig::kMaxTextureSide + 1;
  std::memcpy(&too_wide[width_at], &wide, sizeof wide);
  const uint64_t pixels = uint64_t{rig::kMaxTextureSide + 1} * 2 * 4;
  std::memcpy(&too_wide[width_at + 8], &pixels, sizeof pixels);
  EXPECT_FALSE(rig::decode_rig(too_wide, &b, &error));
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;

  // A negative height.
  std::string negative = bytes;
  const int32_t minus = -2;
  std::memcpy(&negative[width_at + 4], &minus, sizeof minus);
  EXPECT_FALSE(rig::decode_rig(negative, &b, &error));
  EXPECT_NE(error.find("outside 1.."), std::string::npos) << error;

  // A mesh naming a texture the rig does not have.
  rig::Rig dangling = a;
  dangling.meshes[0].texture = 1;
  bytes.clear();
  rig::encode_rig(dangling, &bytes);
  EXPECT_FALSE(rig::decode_rig(bytes, &b, &error));
  EXPECT_NE(error.find("names texture 1 of 1"), std::string::npos) << error;

  // A textured mesh without texture coordinates.
  rig::Rig no_uvs = a;
  no_uvs.meshes[0].uvs.clear();
  bytes.clear();
  rig::encode_rig(no_uvs, &bytes);
  EXPECT_FALSE(rig::decode_rig(bytes, &b, &error));
  EXPECT_NE(error.find("no texture coordinates"), std::string::npos) << error;
}

TEST(RigCodec, EveryTruncationIsRefused) {
  rig::Rig plain;
  ASSERT_TRUE(rig::make_demo_rig("arm", &plain));
  for (const rig::Rig& a : {plain, textured_arm("checker.png")}) {
    std::string bytes;
    rig::encode_rig(a, &bytes);
    for (size_t cut = 0; cut < bytes.size(); ++cut) {
      rig::Rig b;
      std::string error;
      ASSERT_FALSE(rig::decode_rig(bytes.substr(0, cut), &b, &error)) << cut;
      ASSERT_FALSE(error.empty());
    }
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
