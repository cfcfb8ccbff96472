// io::detail::decode_image: image bytes into RGBA8 through stb_image, with the size limit read
// from the header before any pixel is decoded.

#include "io/texture_decode.h"

#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/test_images.h"

namespace {

using io::detail::decode_image;
using io::detail::TextureProblem;

TEST(TextureDecode, APngComesBackPixelForPixelInRgba) {
  const std::vector<uint8_t> pixels = test_images::gradient(5, 3);
  const std::string png = test_images::png(5, 3, pixels);
  rig::Texture t;
  std::string why;
  ASSERT_EQ(decode_image(reinterpret_cast<const uint8_t*>(png.data()), png.size(), &t, &why), TextureProblem::kNone)
      << why;
  EXPECT_EQ(t.width, 5);
  EXPECT_EQ(t.height, 3);
  EXPECT_EQ(t.rgba, pixels);
  EXPECT_EQ(rig::validate(t), "");
}

TEST(TextureDecode, AnRgbImageGetsAnOpaqueAlpha) {
  // A 2 x 1 binary PPM (a format stb_image reads without compression): red, then blue.
  const std::string ppm = std::string("P6\n2 1\n255\n") + std::string("\xff\x00\x00\x00\x00\xff", 6);
  rig::Texture t;
  std::string why;
  ASSERT_EQ(decode_image(reinterpret_cast<const uint8_t*>(ppm.data()), ppm.size(), &t, &why), TextureProblem::kNone)
      << why;
  EXPECT_EQ(t.rgba, (std::vector<uint8_t>{255, 0, 0, 255, 0, 0, 255, 255}));
}

TEST(TextureDecode, EmptyGarbageAndTruncatedBytesAreUnreadable) {
  rig::Texture t;
  std::string why;
  EXPECT_EQ(decode_image(nullptr, 0, &t, &why), TextureProblem::kUnreadable);
  EXPECT_NE(why.find("empty"), std::string::npos) << why;

  const std::string garbage = "this is no image at all, just some text";
  EXPECT_EQ(decode_image(reinterpret_cast<const uint8_t*>(garbage.data()), garbage.size(), &t, &why),
            TextureProblem::kUnreadable);
  EXPECT_NE(why.find("stb_image cannot read it"), std::string::npos) << why;
  EXPECT_TRUE(t.rgba.empty());

  // A PNG cut after its header: the size reads, the pixels do not.
  const std::string png = test_images::png(16, 16, test_images::gradient(16, 16));
  const std::string cut = png.substr(0, png.size() / 2);
  EXPECT_EQ(decode_image(reinterpret_cast<const uint8_t*>(cut.data()), cut.size(), &t, &why),
            TextureProblem::kUnreadable);
  EXPECT_NE(why.find("stb_image cannot decode it"), std::string::npos) << why;
  EXPECT_TRUE(t.rgba.empty());
}

TEST(TextureDecode, ASidePastTheLimitIsRefusedFromTheHeaderAlone) {
  // Only the header of a PNG one pixel wider than the limit: no pixel data follows, so a decoder
  // that went past the header would fail as unreadable instead.
  for (const auto& [w, h] : {std::pair<int, int>{rig::kMaxTextureSide + 1, 1}, {1, rig::kMaxTextureSide + 1}}) {
    const std::string header = test_images::png_header_only(w, h);
    rig::Texture t;
    std::string why;
    EXPECT_EQ(decode_image(reinterpret_cast<const uint8_t*>(header.data()), header.size(), &t, &why),
              TextureProblem::kTooLarge);
    EXPECT_NE(why.find("over the limit of 8192 a side"), std::string::npos) << why;
  }
  // At the limit the header passes and the missing pixels make it unreadable.
  const std::string at_limit = test_images::png_header_only(rig::kMaxTextureSide, 1);
  rig::Texture t;
  std::string why;
  EXPECT_EQ(decode_image(reinterpret_cast<const uint8_t*>(at_limit.data()), at_limit.size(), &t, &why),
            TextureProblem::kUnreadable);
}

}  // namespace
