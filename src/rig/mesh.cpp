#include "rig/mesh.h"

#include <cmath>

namespace rig {

std::string validate(const Mesh& m, int joint_count) {
  if (m.normals.size() != m.positions.size()) return "mesh '" + m.name + "' has normals for a different vertex count";
  if (!m.uvs.empty() && m.uvs.size() != m.positions.size())
    return "mesh '" + m.name + "' has texture coordinates for a different vertex count";
  if (m.texture < -1) return "mesh '" + m.name + "' has a negative texture index";
  if (m.texture >= 0 && m.uvs.empty()) return "mesh '" + m.name + "' has a texture but no texture coordinates";
  if (m.indices.size() % 3 != 0) return "mesh '" + m.name + "' has an index count that is not a multiple of 3";
  for (uint32_t i : m.indices)
    if (i >= m.positions.size()) return "mesh '" + m.name + "' has an index past its vertices";
  std::string w = validate(m.authored, m.positions.size(), joint_count);
  return w.empty() ? w : "mesh '" + m.name + "': " + w;
}

std::vector<glm::vec3> compute_normals(const std::vector<glm::vec3>& p, const std::vector<uint32_t>& idx) {
  std::vector<glm::vec3> n(p.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < idx.size(); t += 3) {
    const uint32_t a = idx[t], b = idx[t + 1], c = idx[t + 2];
    if (a >= p.size() || b >= p.size() || c >= p.size()) continue;
    const glm::vec3 face = glm::cross(p[b] - p[a], p[c] - p[a]);  // length = 2 x area
    n[a] += face;
    n[b] += face;
    n[c] += face;
  }
  for (glm::vec3& v : n) {
    const float len = glm::length(v);
    v = (std::isfinite(len) && len > 0.0f) ? v / len : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  return n;
}

}  // namespace rig
