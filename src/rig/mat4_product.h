#pragma once
// A 4x4 matrix product for the pose's per-joint passes: one column per SSE register, or two per
// AVX register where the CPU has AVX (the caller dispatches, see has_avx). Both round exactly
// like glm's operator* (the same products summed in the same order, no fused multiply-add: the
// AVX target does not enable FMA), so all three are interchangeable bit for bit;
// tests/rig/mat4_product_test.cpp checks that.

#include <glm/glm.hpp>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define RIGSCOPE_MAT4_AVX 1
#endif

namespace rig {

// *out = a * b (column-major, as glm). `out` may alias `b` but not `a`.
inline void multiply(const glm::mat4& a, const glm::mat4& b, glm::mat4* out) {
#if defined(__SSE2__)
  const __m128 a0 = _mm_loadu_ps(&a[0][0]), a1 = _mm_loadu_ps(&a[1][0]), a2 = _mm_loadu_ps(&a[2][0]),
               a3 = _mm_loadu_ps(&a[3][0]);
  // Column c of the product only reads column c of b, so writing it at once is safe when out is b.
  auto column = [&](int c) {
    const __m128 bc = _mm_loadu_ps(&b[c][0]);
    const __m128 s0 = _mm_shuffle_ps(bc, bc, _MM_SHUFFLE(0, 0, 0, 0));
    const __m128 s1 = _mm_shuffle_ps(bc, bc, _MM_SHUFFLE(1, 1, 1, 1));
    const __m128 s2 = _mm_shuffle_ps(bc, bc, _MM_SHUFFLE(2, 2, 2, 2));
    const __m128 s3 = _mm_shuffle_ps(bc, bc, _MM_SHUFFLE(3, 3, 3, 3));
    _mm_storeu_ps(&(*out)[c][0],
                  _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(a0, s0), _mm_mul_ps(a1, s1)), _mm_mul_ps(a2, s2)),
                             _mm_mul_ps(a3, s3)));
  };
  column(0);
  column(1);
  column(2);
  column(3);
#else
  *out = a * b;
#endif
}

#if defined(RIGSCOPE_MAT4_AVX)
// True when this CPU runs multiply_avx (checked once).
inline bool has_avx() {
  static const bool avx = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx") != 0;
  }();
  return avx;
}

// Columns (c, c + 1) of a * b from those of b in `bb`, each half its own column.
__attribute__((target("avx"))) inline __m256 product_pair(__m256 a0, __m256 a1, __m256 a2, __m256 a3, __m256 bb) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(a0, _mm256_shuffle_ps(bb, bb, 0x00)),
                                                   _mm256_mul_ps(a1, _mm256_shuffle_ps(bb, bb, 0x55))),
                                     _mm256_mul_ps(a2, _mm256_shuffle_ps(bb, bb, 0xAA))),
                       _mm256_mul_ps(a3, _mm256_shuffle_ps(bb, bb, 0xFF)));
}

// multiply with columns 0-1 and 2-3 of b in one AVX register each: every column of a is
// broadcast to both halves, each half's own column element to all its lanes. Only call it where
// has_avx(). `out` may alias `b` but not `a`.
__attribute__((target("avx"))) inline void multiply_avx(const glm::mat4& a, const glm::mat4& b, glm::mat4* out) {
  const __m256 a0 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(&a[0][0]));
  const __m256 a1 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(&a[1][0]));
  const __m256 a2 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(&a[2][0]));
  const __m256 a3 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(&a[3][0]));
  const __m256 b01 = _mm256_loadu_ps(&b[0][0]), b23 = _mm256_loadu_ps(&b[2][0]);
  _mm256_storeu_ps(&(*out)[0][0], product_pair(a0, a1, a2, a3, b01));
  _mm256_storeu_ps(&(*out)[2][0], product_pair(a0, a1, a2, a3, b23));
}
#endif

}  // namespace rig
