#include "rig/texture.h"

namespace rig {

std::string validate(const Texture& t) {
  if (t.width < 1 || t.height < 1 || t.width > kMaxTextureSide || t.height > kMaxTextureSide)
    return "texture '" + t.name + "' is " + std::to_string(t.width) + " x " + std::to_string(t.height) +
           " pixels, outside 1.." + std::to_string(kMaxTextureSide) + " a side";
  // Both sides are at most kMaxTextureSide here, so the product cannot overflow.
  if (t.rgba.size() != static_cast<size_t>(t.width) * static_cast<size_t>(t.height) * 4)
    return "texture '" + t.name + "' holds " + std::to_string(t.rgba.size()) + " bytes, not width x height x 4";
  return {};
}

}  // namespace rig
