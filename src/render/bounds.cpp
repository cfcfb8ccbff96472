#include "render/bounds.h"

#include <cmath>

namespace render {

void Bounds::add(const glm::vec3& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
  min = glm::min(min, p);
  max = glm::max(max, p);
}

float Bounds::radius() const {
  if (empty()) return 1.0f;
  const float r = 0.5f * glm::length(max - min);
  return r > 0.0f ? r : 1.0f;
}

Bounds mesh_bounds(const rig::Rig& rig) {
  Bounds b;
  for (const rig::Mesh& m : rig.meshes)
    for (const glm::vec3& p : m.positions) b.add(p);
  if (b.empty())
    for (const glm::vec3& p : rig::bind_joint_positions(rig.skeleton)) b.add(p);
  return b;
}

}  // namespace render
