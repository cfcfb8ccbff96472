#include "rig/skinning_dual_quaternion.h"

#include <cmath>

#include "rig/denormals.h"

namespace rig {

namespace {

// The blend of one vertex's influences.
struct Blend {
  glm::vec4 real, dual, s0, s1;
};

inline Blend blend(const DualQuatJoint* joints, const glm::uvec4& j, const glm::vec4& w) {
  const DualQuatJoint& first = joints[j.x];
  Blend b{first.real * w.x, first.dual * w.x, first.stretch0 * w.x, first.stretch1 * w.x};
  for (int k = 1; k < 4; ++k) {
    const float weight = w[k];
    if (weight == 0.0f) continue;
    const DualQuatJoint& q = joints[j[k]];
    // The shorter way round: q and -q are one rotation, so take the one nearer the first's.
    const float signed_weight = glm::dot(q.real, first.real) < 0.0f ? -weight : weight;
    b.real += q.real * signed_weight;
    b.dual += q.dual * signed_weight;
    b.s0 += q.stretch0 * weight;
    b.s1 += q.stretch1 * weight;
  }
  return b;
}

// The blended stretch S (symmetric) times p.
inline glm::vec3 stretch(const glm::vec4& s0, const glm::vec4& s1, const glm::vec3& p) {
  return glm::vec3(s0.x * p.x + s0.w * p.y + s1.x * p.z, s0.w * p.x + s0.y * p.y + s1.y * p.z,
                   s1.x * p.x + s1.y * p.y + s0.z * p.z);
}

// The unit quaternion (x, y, z, w) `r` applied to v.
inline glm::vec3 rotate(const glm::vec4& r, const glm::vec3& v) {
  const glm::vec3 u(r);
  return v + 2.0f * glm::cross(u, glm::cross(u, v) + r.w * v);
}

}  // namespace

void skin_dual_quaternion(const DualQuatJoint* joints, const PackedWeights& weights, const glm::vec3* positions,
                          const glm::vec3* normals, size_t count, glm::vec3* out_positions, glm::vec3* out_normals) {
  ScopedFlushDenormals flush;
  const glm::uvec4* js = weights.joints.data();
  const glm::vec4* ws = weights.weights.data();
  for (size_t v = 0; v < count; ++v) {
    const glm::vec4 w = ws[v];
    Blend b;
    float length = 0.0f;
    if (w.x + w.y + w.z + w.w > 0.0f) {
      b = blend(joints, js[v], w);
      length = glm::length(b.real);
    }
    if (!(length > 0.0f) || !std::isfinite(length)) {
      out_positions[v] = positions[v];
      if (out_normals) out_normals[v] = normals[v];
      continue;
    }
    const float inv = 1.0f / length;
    const glm::vec4 r = b.real * inv, d = b.dual * inv;
    const glm::vec3 rv(r), dv(d);
    // The translation of the normalised dual quaternion: 2 (d conj(r)).xyz.
    const glm::vec3 t = 2.0f * (r.w * dv - d.w * rv + glm::cross(rv, dv));
    out_positions[v] = rotate(r, stretch(b.s0, b.s1, positions[v])) + t;
    if (!out_normals) continue;
    // The stretch's cofactor (S is symmetric: its columns are its rows), then the rotation.
    const glm::vec3 c0(b.s0.x, b.s0.w, b.s1.x), c1(b.s0.w, b.s0.y, b.s1.y), c2(b.s1.x, b.s1.y, b.s0.z);
    const glm::vec3 k0 = glm::cross(c1, c2), k1 = glm::cross(c2, c0), k2 = glm::cross(c0, c1);
    const glm::vec3 n = normals[v];
    glm::vec3 m = k0 * n.x + k1 * n.y + k2 * n.z;
    if (glm::dot(c0, k0) < 0.0f) m = -m;
    m = rotate(r, m);
    const float len = glm::length(m);
    out_normals[v] = (std::isfinite(len) && len > 0.0f) ? m / len : n;
  }
}

}  // namespace rig
