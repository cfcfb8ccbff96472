#pragma once
// A 4x4 matrix product for the pose's per-joint passes, one column per SSE register. It rounds
// exactly like glm's operator* (the same products summed in the same order, no fused
// multiply-add), so the two are interchangeable bit for bit; tests/rig/mat4_product_test.cpp
// checks that.

#include <glm/glm.hpp>

#if defined(__SSE2__)
#include <xmmintrin.h>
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
    _mm_storeu_ps(&(*out)[c][0], _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(a0, s0), _mm_mul_ps(a1, s1)),
                                                      _mm_mul_ps(a2, s2)),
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

}  // namespace rig
