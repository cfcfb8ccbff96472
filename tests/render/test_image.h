#pragma once
// The pixels of a PNG that rigscope wrote (a render, an editor screenshot), for the render tests.

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <stb/stb_image.h>
#include <glm/glm.hpp>

namespace test_image {

// RGBA8 pixels, rows from the top; empty when the file could not be decoded.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
  glm::ivec3 at(int x, int y) const {
    const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2]};
  }
};

// Decodes PNG (or JPEG) bytes; an empty Image when they are not one.
inline Image decode(const uint8_t* bytes, size_t size) {
  Image img;
  int channels = 0;
  uint8_t* data = stbi_load_from_memory(bytes, static_cast<int>(size), &img.width, &img.height, &channels, 4);
  if (!data) return Image{};
  img.rgba.assign(data, data + static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 4);
  stbi_image_free(data);
  return img;
}

// Reads and decodes the file at `path`; an empty Image when it is missing or not an image.
inline Image load_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

}  // namespace test_image
