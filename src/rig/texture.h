#pragma once
// A decoded image that meshes are drawn with: the base-colour texture of a material, in 8-bit
// RGBA as the file's colours are (sRGB-encoded, alpha straight), whatever format it came in.

#include <cstdint>
#include <string>
#include <vector>

namespace rig {

// Most pixels per side of a texture. Larger images are refused at load (io, a `texture.too_large`
// warning) and by rig::validate, so that one texture is at most 256 MiB of RGBA and any GL 3.3
// driver can hold it (llvmpipe and every desktop GPU take 8192 or more a side).
inline constexpr int kMaxTextureSide = 8192;

// Most bytes of RGBA all textures of one rig may take together (four textures at the largest
// side): the import child hands them through a pipe and the editor keeps a copy beside the GPU's.
inline constexpr uint64_t kMaxTextureBytesPerRig = uint64_t{4} * kMaxTextureSide * kMaxTextureSide * 4;

struct Texture {
  std::string name;           // for people: the path the material names, or the embedded image's name
  int width = 0, height = 0;  // pixels, each 1..kMaxTextureSide
  std::vector<uint8_t> rgba;  // width x height x 4 bytes, rows from the top of the image down

  size_t byte_count() const { return rgba.size(); }
};

// Returns an empty string when both sides are within 1..kMaxTextureSide and `rgba` holds exactly
// width x height x 4 bytes; otherwise the problem, naming the texture.
std::string validate(const Texture& texture);

}  // namespace rig
