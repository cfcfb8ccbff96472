#include "rig/texture.h"

#include <gtest/gtest.h>

#include "rig/demo_rig.h"
#include "rig/rig.h"

namespace {

rig::Texture solid(int width, int height) {
  rig::Texture t;
  t.name = "solid";
  t.width = width;
  t.height = height;
  t.rgba.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 128);
  return t;
}

TEST(Texture, ValidSizesPassAndEveryBadOneIsNamed) {
  EXPECT_EQ(rig::validate(solid(1, 1)), "");
  EXPECT_EQ(rig::validate(solid(5, 3)), "");
  EXPECT_EQ(rig::validate(solid(rig::kMaxTextureSide, 1)), "");

  rig::Texture empty;
  empty.name = "empty";
  EXPECT_NE(rig::validate(empty).find("'empty' is 0 x 0 pixels"), std::string::npos) << rig::validate(empty);

  rig::Texture wide = solid(rig::kMaxTextureSide + 1, 1);
  EXPECT_NE(rig::validate(wide).find("outside 1..8192"), std::string::npos) << rig::validate(wide);

  rig::Texture negative = solid(2, 2);
  negative.height = -2;
  EXPECT_NE(rig::validate(negative).find("outside"), std::string::npos);

  rig::Texture short_pixels = solid(4, 4);
  short_pixels.rgba.pop_back();
  EXPECT_NE(rig::validate(short_pixels).find("63 bytes"), std::string::npos) << rig::validate(short_pixels);
}

TEST(Texture, ARigChecksItsMeshesTextureIndicesAndCoordinates) {
  rig::Rig r;
  ASSERT_TRUE(rig::make_demo_rig("arm", &r));
  r.textures.push_back(solid(2, 2));
  rig::Mesh& m = r.meshes.at(0);
  m.texture = 0;
  EXPECT_NE(rig::validate(r).find("no texture coordinates"), std::string::npos) << rig::validate(r);
  m.uvs.assign(m.vertex_count() - 1, glm::vec2(0.5f));
  EXPECT_NE(rig::validate(r).find("texture coordinates for a different vertex count"), std::string::npos);
  m.uvs.assign(m.vertex_count(), glm::vec2(0.5f));
  EXPECT_EQ(rig::validate(r), "");
  m.texture = 1;
  EXPECT_NE(rig::validate(r).find("names texture 1 of 1"), std::string::npos) << rig::validate(r);
  m.texture = -2;
  EXPECT_NE(rig::validate(r).find("negative texture index"), std::string::npos);
  m.texture = -1;  // coordinates without a texture are allowed
  EXPECT_EQ(rig::validate(r), "");
  r.textures[0].rgba.clear();
  EXPECT_NE(rig::validate(r).find("texture 'solid'"), std::string::npos) << rig::validate(r);
}

}  // namespace
