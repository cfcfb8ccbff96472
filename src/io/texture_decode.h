#pragma once
// Internal to src/io: image bytes (a texture file, or an embedded image a model carries) decoded
// into a rig::Texture with stb_image. No Assimp type here; the tests and fuzzers use it directly.

#include <cstddef>
#include <cstdint>
#include <string>

#include "rig/texture.h"

namespace io::detail {

// Why an image could not become a texture. The load's warning codes follow it
// (`texture.unreadable`, `texture.too_large`).
enum class TextureProblem : uint8_t { kNone, kUnreadable, kTooLarge };

// Decodes `size` bytes of an image file in any format stb_image reads (PNG, JPEG, TGA, BMP, PSD,
// GIF, HDR, PIC, PNM) into `out`'s width, height and RGBA8 pixels, rows from the top; `out`'s
// name is left alone. An image with a side over rig::kMaxTextureSide is refused from its header,
// before any pixel is decoded. Returns kNone, or the problem with a short reason in `why` (what
// stb_image said, or the size) and `out`'s pixels left empty. Never throws but std::bad_alloc.
TextureProblem decode_image(const uint8_t* bytes, size_t size, rig::Texture* out, std::string* why);

// The largest image file decode_image is given (by the loader, before reading it): an image
// cannot sensibly take more bytes than its largest decoded form, plus room for its headers.
inline constexpr uint64_t kMaxImageFileBytes =
    uint64_t{rig::kMaxTextureSide} * rig::kMaxTextureSide * 4 + (uint64_t{1} << 20);

}  // namespace io::detail
