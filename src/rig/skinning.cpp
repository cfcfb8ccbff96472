#include "rig/skinning.h"

#include <cassert>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace rig {

namespace {

// A normal under the blended 3x3 whose columns are a, b, c: the cofactor columns (the inverse
// transpose up to scale), their determinant's sign keeping mirrored joints facing out; unit
// length, or `n` itself when the result is degenerate.
inline glm::vec3 blended_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& n) {
  const glm::vec3 k0 = glm::cross(b, c), k1 = glm::cross(c, a), k2 = glm::cross(a, b);
  glm::vec3 r = k0 * n.x + k1 * n.y + k2 * n.z;
  if (glm::dot(a, k0) < 0.0f) r = -r;
  const float len = glm::length(r);
  return (std::isfinite(len) && len > 0.0f) ? r / len : n;
}

}  // namespace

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
    if (out_normals) out_normals[v] = blended_normal(glm::vec3(c0), glm::vec3(c1), glm::vec3(c2), normals[v]);
  }
}

namespace {

// Portable version of the packed loop (also the reference for the SSE one in tests).
void skin_packed_portable(const glm::mat4* skinning, const PackedWeights& weights, const glm::vec3* positions,
                          const glm::vec3* normals, size_t begin, size_t end, glm::vec3* out_positions,
                          glm::vec3* out_normals) {
  const glm::uvec4* joints = weights.joints.data();
  const glm::vec4* w = weights.weights.data();
  for (size_t v = begin; v < end; ++v) {
    const glm::vec4 k = w[v];
    if (k.x + k.y + k.z + k.w <= 0.0f) {
      out_positions[v] = positions[v];
      if (out_normals) out_normals[v] = normals[v];
      continue;
    }
    const glm::mat4& m0 = skinning[joints[v].x];
    const glm::mat4& m1 = skinning[joints[v].y];
    const glm::mat4& m2 = skinning[joints[v].z];
    const glm::mat4& m3 = skinning[joints[v].w];
    const glm::vec4 c0 = m0[0] * k.x + m1[0] * k.y + m2[0] * k.z + m3[0] * k.w;
    const glm::vec4 c1 = m0[1] * k.x + m1[1] * k.y + m2[1] * k.z + m3[1] * k.w;
    const glm::vec4 c2 = m0[2] * k.x + m1[2] * k.y + m2[2] * k.z + m3[2] * k.w;
    const glm::vec4 c3 = m0[3] * k.x + m1[3] * k.y + m2[3] * k.z + m3[3] * k.w;
    const glm::vec3 p = positions[v];
    out_positions[v] = glm::vec3(c0 * p.x + c1 * p.y + c2 * p.z + c3);
    if (out_normals) out_normals[v] = blended_normal(glm::vec3(c0), glm::vec3(c1), glm::vec3(c2), normals[v]);
  }
}

#if defined(__SSE2__)
inline __m128 cross3(__m128 a, __m128 b) {
  const __m128 a_yzx = _mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 0, 2, 1));
  const __m128 b_yzx = _mm_shuffle_ps(b, b, _MM_SHUFFLE(3, 0, 2, 1));
  const __m128 c = _mm_sub_ps(_mm_mul_ps(a, b_yzx), _mm_mul_ps(a_yzx, b));
  return _mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 0, 2, 1));
}

inline float sum3(__m128 v) {
  const __m128 y = _mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 1, 1, 1));
  const __m128 z = _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 2, 2, 2));
  return _mm_cvtss_f32(_mm_add_ss(_mm_add_ss(v, y), z));
}

// The packed loop with one SSE register per matrix column (SSE2: every x86-64 has it). Loads
// and stores of the 12-byte vectors are 16 bytes wide, so the last vertex goes through the
// portable loop instead, and nothing past the arrays is touched.
void skin_packed_sse(const glm::mat4* skinning, const PackedWeights& weights, const glm::vec3* positions,
                     const glm::vec3* normals, size_t count, glm::vec3* out_positions, glm::vec3* out_normals) {
  const glm::uvec4* joints = weights.joints.data();
  const float* w = &weights.weights.data()[0].x;
  const size_t fast = count > 0 ? count - 1 : 0;
  for (size_t v = 0; v < fast; ++v) {
    const __m128 k = _mm_loadu_ps(w + 4 * v);
    const float kx = w[4 * v], ky = w[4 * v + 1], kz = w[4 * v + 2], kw = w[4 * v + 3];
    if (kx + ky + kz + kw <= 0.0f) {
      out_positions[v] = positions[v];
      if (out_normals) out_normals[v] = normals[v];
      continue;
    }
    const float* m0 = &skinning[joints[v].x][0][0];
    const float* m1 = &skinning[joints[v].y][0][0];
    const float* m2 = &skinning[joints[v].z][0][0];
    const float* m3 = &skinning[joints[v].w][0][0];
    const __m128 wx = _mm_shuffle_ps(k, k, _MM_SHUFFLE(0, 0, 0, 0)), wy = _mm_shuffle_ps(k, k, _MM_SHUFFLE(1, 1, 1, 1));
    const __m128 wz = _mm_shuffle_ps(k, k, _MM_SHUFFLE(2, 2, 2, 2)), ww = _mm_shuffle_ps(k, k, _MM_SHUFFLE(3, 3, 3, 3));
    __m128 col[4];
    for (int c = 0; c < 4; ++c) {
      col[c] = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_loadu_ps(m0 + 4 * c), wx), _mm_mul_ps(_mm_loadu_ps(m1 + 4 * c), wy)),
                          _mm_add_ps(_mm_mul_ps(_mm_loadu_ps(m2 + 4 * c), wz), _mm_mul_ps(_mm_loadu_ps(m3 + 4 * c), ww)));
    }
    const glm::vec3& p = positions[v];
    const __m128 out = _mm_add_ps(_mm_add_ps(_mm_mul_ps(col[0], _mm_set1_ps(p.x)), _mm_mul_ps(col[1], _mm_set1_ps(p.y))),
                                  _mm_add_ps(_mm_mul_ps(col[2], _mm_set1_ps(p.z)), col[3]));
    _mm_storeu_ps(&out_positions[v].x, out);  // writes out_positions[v + 1].x too, rewritten next
    if (out_normals) {
      const __m128 k0 = cross3(col[1], col[2]), k1 = cross3(col[2], col[0]), k2 = cross3(col[0], col[1]);
      const glm::vec3& n = normals[v];
      __m128 r = _mm_add_ps(_mm_add_ps(_mm_mul_ps(k0, _mm_set1_ps(n.x)), _mm_mul_ps(k1, _mm_set1_ps(n.y))),
                            _mm_mul_ps(k2, _mm_set1_ps(n.z)));
      if (sum3(_mm_mul_ps(col[0], k0)) < 0.0f) r = _mm_sub_ps(_mm_setzero_ps(), r);
      const float len2 = sum3(_mm_mul_ps(r, r));
      if (len2 > 0.0f) {
        _mm_storeu_ps(&out_normals[v].x, _mm_mul_ps(r, _mm_set1_ps(1.0f / std::sqrt(len2))));
      } else {
        out_normals[v] = n;
      }
    }
  }
  skin_packed_portable(skinning, weights, positions, normals, fast, count, out_positions, out_normals);
}
#endif

}  // namespace

void skin_packed(const glm::mat4* skinning, const PackedWeights& weights, const glm::vec3* positions,
                 const glm::vec3* normals, size_t count, glm::vec3* out_positions, glm::vec3* out_normals) {
#if defined(__SSE2__)
  skin_packed_sse(skinning, weights, positions, normals, count, out_positions, out_normals);
#else
  skin_packed_portable(skinning, weights, positions, normals, 0, count, out_positions, out_normals);
#endif
}

}  // namespace rig
