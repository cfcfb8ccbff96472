#pragma once
// Images made for the texture tests: known pixels, encoded as PNG with stb_image_write, and a PNG
// that is only a header (for size limits without the pixels).

#include <cstdint>
#include <string>
#include <vector>

#include <stb/stb_image_write.h>

namespace test_images {

// width x height RGBA pixels that differ from each other and from their neighbours' channels.
inline std::vector<uint8_t> gradient(int width, int height) {
  std::vector<uint8_t> p;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      p.push_back(static_cast<uint8_t>(40 * x + 7));
      p.push_back(static_cast<uint8_t>(60 * y + 11));
      p.push_back(static_cast<uint8_t>(255 - 13 * (x + y)));
      p.push_back(static_cast<uint8_t>(200 + x));
    }
  return p;
}

// The PNG file of `rgba` (width x height x 4 bytes, rows from the top).
inline std::string png(int width, int height, const std::vector<uint8_t>& rgba) {
  std::string out;
  stbi_write_png_to_func(
      [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
      },
      &out, width, height, 4, rgba.data(), width * 4);
  return out;
}

// The signature and IHDR chunk of a width x height RGBA PNG, with its CRC, and nothing after.
inline std::string png_header_only(int width, int height) {
  auto be32 = [](std::string* s, uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) s->push_back(static_cast<char>((v >> shift) & 0xff));
  };
  std::string chunk = "IHDR";
  be32(&chunk, static_cast<uint32_t>(width));
  be32(&chunk, static_cast<uint32_t>(height));
  chunk += std::string("\x08\x06\x00\x00\x00", 5);  // 8 bits, RGBA, deflate, no filter, no interlace
  uint32_t crc = 0xffffffffu;                       // CRC-32 of type and data (PNG spec, section 5.5)
  for (char c : chunk) {
    crc ^= static_cast<uint8_t>(c);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  std::string out("\x89PNG\r\n\x1a\n", 8);
  be32(&out, 13);
  out += chunk;
  be32(&out, crc ^ 0xffffffffu);
  return out;
}

}  // namespace test_images
