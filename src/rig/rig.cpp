#include "rig/rig.h"

namespace rig {

size_t Rig::vertex_count() const {
  size_t n = 0;
  for (const Mesh& m : meshes) n += m.vertex_count();
  return n;
}

size_t Rig::triangle_count() const {
  size_t n = 0;
  for (const Mesh& m : meshes) n += m.triangle_count();
  return n;
}

std::string validate(const Rig& r) {
  std::string e = validate(r.skeleton);
  if (!e.empty()) return e;
  const int joints = r.skeleton.joint_count();
  uint64_t texture_bytes = 0;
  for (const Texture& t : r.textures) {
    e = validate(t);
    if (!e.empty()) return e;
    texture_bytes += t.byte_count();
  }
  if (texture_bytes > kMaxTextureBytesPerRig)
    return "the textures take " + std::to_string(texture_bytes) + " bytes, over the limit of " +
           std::to_string(kMaxTextureBytesPerRig);
  for (const Mesh& m : r.meshes) {
    e = validate(m, joints);
    if (!e.empty()) return e;
    if (m.texture >= static_cast<int>(r.textures.size()))
      return "mesh '" + m.name + "' names texture " + std::to_string(m.texture) + " of " +
             std::to_string(r.textures.size());
  }
  for (const Clip& c : r.clips) {
    e = validate(c, joints);
    if (!e.empty()) return e;
  }
  return {};
}

}  // namespace rig
