#include "rig/skinning.h"

#include <cassert>
#include <cmath>

#include "rig/denormals.h"
#include "rig/detail/skin_kernels.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define RIGSCOPE_X86 1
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
  ScopedFlushDenormals flush;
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
      col[c] =
          _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_loadu_ps(m0 + 4 * c), wx), _mm_mul_ps(_mm_loadu_ps(m1 + 4 * c), wy)),
                     _mm_add_ps(_mm_mul_ps(_mm_loadu_ps(m2 + 4 * c), wz), _mm_mul_ps(_mm_loadu_ps(m3 + 4 * c), ww)));
    }
    const glm::vec3& p = positions[v];
    const __m128 out =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(col[0], _mm_set1_ps(p.x)), _mm_mul_ps(col[1], _mm_set1_ps(p.y))),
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

#if defined(RIGSCOPE_X86)
// The packed loop with two matrix columns per AVX register and fused multiply-adds: half the
// blend instructions of the SSE loop. Chosen at run time where the CPU has AVX2 and FMA; the
// same 16-byte stores as the SSE loop, so the last vertex again goes through the portable loop.
//
// The normal's cross products stay in (z, x, y) order, a * yzx(b) - yzx(a) * b, until the one
// shuffle before the store: dot products and lengths do not depend on the order.
__attribute__((target("avx2,fma"))) inline __m128 yzx(__m128 a) {
  return _mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 0, 2, 1));
}

// x + y + z of v in every lane.
__attribute__((target("avx2,fma"))) inline __m128 sum3_all(__m128 v) {
  const __m128 zxy = _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 1, 0, 2));
  return _mm_add_ps(_mm_add_ps(v, yzx(v)), zxy);
}

// The weighted blend of one vertex's four matrices: columns 0 and 1 in c01, 2 and 3 in c23.
__attribute__((target("avx2,fma"))) inline void blend_columns(const glm::mat4* skinning, const glm::uvec4& j,
                                                              const float* k, __m256* c01, __m256* c23) {
  const float *m0 = &skinning[j.x][0][0], *m1 = &skinning[j.y][0][0], *m2 = &skinning[j.z][0][0],
              *m3 = &skinning[j.w][0][0];
  const __m256 w0 = _mm256_broadcast_ss(k), w1 = _mm256_broadcast_ss(k + 1), w2 = _mm256_broadcast_ss(k + 2),
               w3 = _mm256_broadcast_ss(k + 3);
  __m256 a = _mm256_mul_ps(_mm256_loadu_ps(m0), w0), b = _mm256_mul_ps(_mm256_loadu_ps(m0 + 8), w0);
  a = _mm256_fmadd_ps(_mm256_loadu_ps(m1), w1, a), b = _mm256_fmadd_ps(_mm256_loadu_ps(m1 + 8), w1, b);
  a = _mm256_fmadd_ps(_mm256_loadu_ps(m2), w2, a), b = _mm256_fmadd_ps(_mm256_loadu_ps(m2 + 8), w2, b);
  a = _mm256_fmadd_ps(_mm256_loadu_ps(m3), w3, a), b = _mm256_fmadd_ps(_mm256_loadu_ps(m3 + 8), w3, b);
  *c01 = a, *c23 = b;
}

__attribute__((target("avx2,fma"))) inline bool unweighted(const float* k) {
  // Weights are non-negative and sum to 1 or are all 0: no positive weight means unweighted.
  return _mm_movemask_ps(_mm_cmpgt_ps(_mm_loadu_ps(k), _mm_setzero_ps())) == 0;
}

// Vertex v alone: its columns in SSE registers.
__attribute__((target("avx2,fma"))) inline void skin_vertex_avx2(const glm::mat4* skinning,
                                                                 const PackedWeights& weights,
                                                                 const glm::vec3* positions, const glm::vec3* normals,
                                                                 size_t v, glm::vec3* out_positions,
                                                                 glm::vec3* out_normals) {
  const float* k = &weights.weights[v].x;
  if (unweighted(k)) {
    out_positions[v] = positions[v];
    if (out_normals) out_normals[v] = normals[v];
    return;
  }
  __m256 c01, c23;
  blend_columns(skinning, weights.joints[v], k, &c01, &c23);
  const __m128 col0 = _mm256_castps256_ps128(c01), col1 = _mm256_extractf128_ps(c01, 1);
  const __m128 col2 = _mm256_castps256_ps128(c23), col3 = _mm256_extractf128_ps(c23, 1);
  const float* p = &positions[v].x;
  const __m128 out =
      _mm_fmadd_ps(col0, _mm_broadcast_ss(p),
                   _mm_fmadd_ps(col1, _mm_broadcast_ss(p + 1), _mm_fmadd_ps(col2, _mm_broadcast_ss(p + 2), col3)));
  _mm_storeu_ps(&out_positions[v].x, out);  // writes out_positions[v + 1].x too, rewritten next
  if (!out_normals) return;
  const __m128 s0 = yzx(col0), s1 = yzx(col1), s2 = yzx(col2);
  // The cofactor columns col1 x col2, col2 x col0, col0 x col1, in (z, x, y) order.
  const __m128 k0 = _mm_fmsub_ps(col1, s2, _mm_mul_ps(s1, col2));
  const __m128 k1 = _mm_fmsub_ps(col2, s0, _mm_mul_ps(s2, col0));
  const __m128 k2 = _mm_fmsub_ps(col0, s1, _mm_mul_ps(s0, col1));
  const float* n = &normals[v].x;
  __m128 r = _mm_fmadd_ps(k0, _mm_broadcast_ss(n),
                          _mm_fmadd_ps(k1, _mm_broadcast_ss(n + 1), _mm_mul_ps(k2, _mm_broadcast_ss(n + 2))));
  // Mirrored blends (negative determinant col2 . (col0 x col1)) flip the normal back outwards.
  const __m128 det = sum3_all(_mm_mul_ps(_mm_shuffle_ps(col2, col2, _MM_SHUFFLE(3, 1, 0, 2)), k2));
  r = _mm_xor_ps(r, _mm_and_ps(det, _mm_castsi128_ps(_mm_set1_epi32(static_cast<int>(0x80000000u)))));
  const __m128 len2 = sum3_all(_mm_mul_ps(r, r));
  if (_mm_cvtss_f32(len2) > 0.0f) {
    // 1/sqrt to float rounding: the estimate and one Newton step.
    const __m128 y = _mm_rsqrt_ps(len2);
    const __m128 inv =
        _mm_mul_ps(_mm_mul_ps(_mm_set1_ps(0.5f), y), _mm_fnmadd_ps(_mm_mul_ps(len2, y), y, _mm_set1_ps(3.0f)));
    _mm_storeu_ps(&out_normals[v].x, yzx(_mm_mul_ps(r, inv)));
  } else {
    out_normals[v] = normals[v];
  }
}

// Two 3-vectors' x, y and z each broadcast into its half: (a.x x4 | b.x x4), ...
__attribute__((target("avx2,fma"))) inline void broadcast_pair(const float* a, const float* b, __m256* x, __m256* y,
                                                               __m256* z) {
  *x = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_broadcast_ss(a)), _mm_broadcast_ss(b), 1);
  *y = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_broadcast_ss(a + 1)), _mm_broadcast_ss(b + 1), 1);
  *z = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_broadcast_ss(a + 2)), _mm_broadcast_ss(b + 2), 1);
}

__attribute__((target("avx2,fma"))) inline __m256 yzx2(__m256 a) {
  return _mm256_shuffle_ps(a, a, _MM_SHUFFLE(3, 0, 2, 1));
}
__attribute__((target("avx2,fma"))) inline __m256 zxy2(__m256 a) {
  return _mm256_shuffle_ps(a, a, _MM_SHUFFLE(3, 1, 0, 2));
}

// Vertices v and v + 1 together: after the blend, each register holds the same column of both
// (v in the low half), so the position and normal math runs once for two vertices. The normal
// of a degenerate blend (zero length) falls back to the bind normal through a blend mask.
// Reads and writes 4 bytes past vertex v + 1, so v + 2 must exist.
__attribute__((target("avx2,fma"))) inline void skin_pair_avx2(const glm::mat4* skinning, const PackedWeights& weights,
                                                               const glm::vec3* positions, const glm::vec3* normals,
                                                               size_t v, glm::vec3* out_positions,
                                                               glm::vec3* out_normals) {
  __m256 a01, a23, b01, b23;
  blend_columns(skinning, weights.joints[v], &weights.weights[v].x, &a01, &a23);
  blend_columns(skinning, weights.joints[v + 1], &weights.weights[v + 1].x, &b01, &b23);
  const __m256 col0 = _mm256_permute2f128_ps(a01, b01, 0x20), col1 = _mm256_permute2f128_ps(a01, b01, 0x31);
  const __m256 col2 = _mm256_permute2f128_ps(a23, b23, 0x20), col3 = _mm256_permute2f128_ps(a23, b23, 0x31);
  __m256 px, py, pz;
  broadcast_pair(&positions[v].x, &positions[v + 1].x, &px, &py, &pz);
  const __m256 out = _mm256_fmadd_ps(col0, px, _mm256_fmadd_ps(col1, py, _mm256_fmadd_ps(col2, pz, col3)));
  // Vertex v first: its 16-byte store spills into v + 1's x, which the second store rewrites.
  _mm_storeu_ps(&out_positions[v].x, _mm256_castps256_ps128(out));
  _mm_storeu_ps(&out_positions[v + 1].x, _mm256_extractf128_ps(out, 1));
  if (!out_normals) return;
  const __m256 s0 = yzx2(col0), s1 = yzx2(col1), s2 = yzx2(col2);
  const __m256 k0 = _mm256_fmsub_ps(col1, s2, _mm256_mul_ps(s1, col2));
  const __m256 k1 = _mm256_fmsub_ps(col2, s0, _mm256_mul_ps(s2, col0));
  const __m256 k2 = _mm256_fmsub_ps(col0, s1, _mm256_mul_ps(s0, col1));
  __m256 nx, ny, nz;
  broadcast_pair(&normals[v].x, &normals[v + 1].x, &nx, &ny, &nz);
  __m256 r = _mm256_fmadd_ps(k0, nx, _mm256_fmadd_ps(k1, ny, _mm256_mul_ps(k2, nz)));
  const __m256 dm = _mm256_mul_ps(zxy2(col2), k2);
  const __m256 det = _mm256_add_ps(_mm256_add_ps(dm, yzx2(dm)), zxy2(dm));
  r = _mm256_xor_ps(r, _mm256_and_ps(det, _mm256_castsi256_ps(_mm256_set1_epi32(static_cast<int>(0x80000000u)))));
  const __m256 r2 = _mm256_mul_ps(r, r);
  const __m256 len2 = _mm256_add_ps(_mm256_add_ps(r2, yzx2(r2)), zxy2(r2));
  const __m256 y = _mm256_rsqrt_ps(len2);
  const __m256 inv = _mm256_mul_ps(_mm256_mul_ps(_mm256_set1_ps(0.5f), y),
                                   _mm256_fnmadd_ps(_mm256_mul_ps(len2, y), y, _mm256_set1_ps(3.0f)));
  const __m256 unit = yzx2(_mm256_mul_ps(r, inv));
  const __m256 bind =
      _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(&normals[v].x)), _mm_loadu_ps(&normals[v + 1].x), 1);
  const __m256 usable = _mm256_cmp_ps(len2, _mm256_setzero_ps(), _CMP_GT_OQ);
  const __m256 result = _mm256_blendv_ps(bind, unit, usable);
  _mm_storeu_ps(&out_normals[v].x, _mm256_castps256_ps128(result));
  _mm_storeu_ps(&out_normals[v + 1].x, _mm256_extractf128_ps(result, 1));
}

__attribute__((target("avx2,fma"))) void skin_packed_avx2(const glm::mat4* skinning, const PackedWeights& weights,
                                                          const glm::vec3* positions, const glm::vec3* normals,
                                                          size_t count, glm::vec3* out_positions,
                                                          glm::vec3* out_normals) {
  const size_t fast = count > 0 ? count - 1 : 0;  // the 16-byte accesses need one vertex after
  size_t v = 0;
  for (; v + 1 < fast; v += 2) {
    if (unweighted(&weights.weights[v].x) || unweighted(&weights.weights[v + 1].x)) {
      skin_vertex_avx2(skinning, weights, positions, normals, v, out_positions, out_normals);
      skin_vertex_avx2(skinning, weights, positions, normals, v + 1, out_positions, out_normals);
    } else {
      skin_pair_avx2(skinning, weights, positions, normals, v, out_positions, out_normals);
    }
  }
  for (; v < fast; ++v) skin_vertex_avx2(skinning, weights, positions, normals, v, out_positions, out_normals);
  skin_packed_portable(skinning, weights, positions, normals, fast, count, out_positions, out_normals);
}

bool detect_avx2_fma() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}
#endif

}  // namespace

void classify_similarity(const glm::mat4* skinning, int count, uint8_t* out_similar) {
  for (int j = 0; j < count; ++j) {
    const glm::mat4& m = skinning[j];
    const glm::vec3 a(m[0]), b(m[1]), c(m[2]);
    const float aa = glm::dot(a, a), bb = glm::dot(b, b), cc = glm::dot(c, c);
    const float ab = glm::dot(a, b), bc = glm::dot(b, c), ca = glm::dot(c, a);
    const float s2 = (aa + bb + cc) / 3.0f;
    // G = A^T A / s^2 - I; its Frobenius norm bounds how far A n turns from the cofactor's n.
    bool similar = s2 > 0.0f && std::isfinite(s2) && glm::dot(a, glm::cross(b, c)) > 0.0f;
    if (similar) {
      const float inv = 1.0f / s2;
      const float g00 = aa * inv - 1.0f, g11 = bb * inv - 1.0f, g22 = cc * inv - 1.0f;
      const float g01 = ab * inv, g12 = bc * inv, g20 = ca * inv;
      const float frobenius2 = g00 * g00 + g11 * g11 + g22 * g22 + 2.0f * (g01 * g01 + g12 * g12 + g20 * g20);
      similar = frobenius2 <= kSimilarityTolerance * kSimilarityTolerance;
    }
    out_similar[j] = similar ? 1 : 0;
  }
}

SkinKernel best_skin_kernel() {
#if defined(RIGSCOPE_X86)
  if (detail::avx512_skinning_available()) return SkinKernel::kAvx512;
  static const bool avx2 = detect_avx2_fma();
  if (avx2) return SkinKernel::kAvx2;
#endif
#if defined(__SSE2__)
  return SkinKernel::kSse;
#else
  return SkinKernel::kPortable;
#endif
}

SkinKernel skin_packed_with(SkinKernel kernel, const glm::mat4* skinning, const uint8_t* similar,
                            const PackedWeights& weights, const glm::vec3* positions, const glm::vec3* normals,
                            size_t count, glm::vec3* out_positions, glm::vec3* out_normals) {
  ScopedFlushDenormals flush;
  const SkinKernel best = best_skin_kernel();
  if (kernel == SkinKernel::kBest || static_cast<int>(kernel) > static_cast<int>(best)) kernel = best;
  switch (kernel) {
#if defined(RIGSCOPE_X86)
    case SkinKernel::kAvx512:
      detail::skin_packed_avx512(skinning, similar, weights, positions, normals, count, out_positions, out_normals);
      return kernel;
    case SkinKernel::kAvx2:
      skin_packed_avx2(skinning, weights, positions, normals, count, out_positions, out_normals);
      return kernel;
#endif
#if defined(__SSE2__)
    case SkinKernel::kSse:
      skin_packed_sse(skinning, weights, positions, normals, count, out_positions, out_normals);
      return kernel;
#endif
    default:
      skin_packed_portable(skinning, weights, positions, normals, 0, count, out_positions, out_normals);
      return SkinKernel::kPortable;
  }
}

void skin_packed(const glm::mat4* skinning, const uint8_t* similar, const PackedWeights& weights,
                 const glm::vec3* positions, const glm::vec3* normals, size_t count, glm::vec3* out_positions,
                 glm::vec3* out_normals) {
  skin_packed_with(SkinKernel::kBest, skinning, similar, weights, positions, normals, count, out_positions,
                   out_normals);
}

}  // namespace rig
