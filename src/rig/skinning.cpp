#include "rig/skinning.h"

#include <cassert>
#include <cmath>

namespace rig {

void skin_linear_blend(const glm::mat4* skinning, int joint_count, const VertexWeights& weights,
                       const glm::vec3* positions, const glm::vec3* normals, size_t count, glm::vec3* out_positions,
                       glm::vec3* out_normals) {
  (void)joint_count;
  assert(weights.vertex_count() >= count);
  for (size_t v = 0; v < count; ++v) {
    float sum = 0.0f;
    for (const Influence* i = weights.begin(v); i != weights.end(v); ++i) sum += i->weight;
    if (!(sum > 0.0f) || !std::isfinite(sum)) {
      out_positions[v] = positions[v];
      if (out_normals) out_normals[v] = normals[v];
      continue;
    }
    const float inv = 1.0f / sum;
    glm::vec4 c0(0.0f), c1(0.0f), c2(0.0f), c3(0.0f);
    for (const Influence* i = weights.begin(v); i != weights.end(v); ++i) {
      assert(static_cast<int>(i->joint) < joint_count);
      const glm::mat4& m = skinning[i->joint];
      const float w = i->weight * inv;
      c0 += m[0] * w;
      c1 += m[1] * w;
      c2 += m[2] * w;
      c3 += m[3] * w;
    }
    const glm::vec3 p = positions[v];
    out_positions[v] = glm::vec3(c0) * p.x + glm::vec3(c1) * p.y + glm::vec3(c2) * p.z + glm::vec3(c3);
    if (out_normals) {
      const glm::vec3 a(c0), b(c1), c(c2);
      // Columns of the cofactor matrix; their determinant sign keeps mirrored joints facing out.
      const glm::vec3 k0 = glm::cross(b, c), k1 = glm::cross(c, a), k2 = glm::cross(a, b);
      const float det = glm::dot(a, k0);
      const glm::vec3 n = normals[v];
      glm::vec3 r = k0 * n.x + k1 * n.y + k2 * n.z;
      if (det < 0.0f) r = -r;
      const float len = glm::length(r);
      out_normals[v] = (std::isfinite(len) && len > 0.0f) ? r / len : n;
    }
  }
}

}  // namespace rig
