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
  for (const Mesh& m : r.meshes) {
    e = validate(m, joints);
    if (!e.empty()) return e;
  }
  for (const Clip& c : r.clips) {
    e = validate(c, joints);
    if (!e.empty()) return e;
  }
  return {};
}

}  // namespace rig
