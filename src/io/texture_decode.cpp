#include "io/texture_decode.h"

#include <climits>

#include <stb/stb_image.h>

namespace io::detail {

TextureProblem decode_image(const uint8_t* bytes, size_t size, rig::Texture* out, std::string* why) {
  out->rgba.clear();
  if (!bytes || size == 0) {
    *why = "it is empty";
    return TextureProblem::kUnreadable;
  }
  if (size > static_cast<size_t>(INT_MAX) || size > kMaxImageFileBytes) {
    *why = std::to_string(size) + " bytes, more than an image of " + std::to_string(rig::kMaxTextureSide) +
           " pixels a side takes";
    return TextureProblem::kTooLarge;
  }
  const int length = static_cast<int>(size);
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, length, &width, &height, &channels)) {
    const char* reason = stbi_failure_reason();
    *why = std::string("stb_image cannot read it (") + (reason ? reason : "unknown reason") + ")";
    return TextureProblem::kUnreadable;
  }
  if (width < 1 || height < 1 || width > rig::kMaxTextureSide || height > rig::kMaxTextureSide) {
    *why = std::to_string(width) + " x " + std::to_string(height) + " pixels, over the limit of " +
           std::to_string(rig::kMaxTextureSide) + " a side";
    return width < 1 || height < 1 ? TextureProblem::kUnreadable : TextureProblem::kTooLarge;
  }
  int got_width = 0, got_height = 0;
  stbi_uc* pixels = stbi_load_from_memory(bytes, length, &got_width, &got_height, &channels, 4);
  if (!pixels) {
    const char* reason = stbi_failure_reason();
    *why = std::string("stb_image cannot decode it (") + (reason ? reason : "unknown reason") + ")";
    return TextureProblem::kUnreadable;
  }
  // The header and the decoder read the same bytes; a disagreement is a broken file, not a size.
  if (got_width != width || got_height != height) {
    stbi_image_free(pixels);
    *why = "its header and its pixels disagree on its size";
    return TextureProblem::kUnreadable;
  }
  const size_t bytes_out = static_cast<size_t>(width) * static_cast<size_t>(height) * 4;
  try {
    out->rgba.assign(pixels, pixels + bytes_out);
  } catch (...) {
    stbi_image_free(pixels);
    throw;
  }
  stbi_image_free(pixels);
  out->width = width;
  out->height = height;
  return TextureProblem::kNone;
}

}  // namespace io::detail
