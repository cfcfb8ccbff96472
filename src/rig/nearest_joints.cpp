#include "rig/nearest_joints.h"

#include <algorithm>
#include <limits>

#include "rig/parallel_for.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define RIGSCOPE_X86 1
#endif

namespace rig {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

void scalar_range(const glm::vec3* p, size_t begin, size_t end, const std::vector<glm::vec3>& c, NearestPair* out) {
  const size_t n = c.size();
  for (size_t v = begin; v < end; ++v) {
    float d1 = kInf, d2 = kInf;
    uint32_t i1 = 0, i2 = 0;
    for (size_t i = 0; i < n; ++i) {
      const float dx = p[v].x - c[i].x, dy = p[v].y - c[i].y, dz = p[v].z - c[i].z;
      const float d = dx * dx + dy * dy + dz * dz;
      if (d < d1) {
        d2 = d1;
        i2 = i1;
        d1 = d;
        i1 = static_cast<uint32_t>(i);
      } else if (d < d2) {
        d2 = d;
        i2 = static_cast<uint32_t>(i);
      }
    }
    if (n == 1) i2 = i1;
    out[v] = {i1, i2, d1, d2};
  }
}

#ifdef RIGSCOPE_X86
// Sixteen vertices per step, as two independent groups of eight so that the loop-carried blends
// of one group overlap the other's arithmetic. The update is the scalar one written with masks:
// m1 = d < d1, m2 = d < d2; d2 takes d where m2 and d1 where m1, d1 takes d where m1 (kTwo
// false skips the second-nearest). Candidate indices travel as floats (exact below 2^24).
struct Group {
  __m256 x, y, z, d1, d2, i1, i2;
};

template <bool kTwo>
__attribute__((target("avx2"), always_inline)) inline void step(Group* g, __m256 cx, __m256 cy, __m256 cz,
                                                                __m256 index) {
  const __m256 dx = _mm256_sub_ps(g->x, cx), dy = _mm256_sub_ps(g->y, cy), dz = _mm256_sub_ps(g->z, cz);
  // Not fused: (dx*dx + dy*dy) + dz*dz, rounded like the scalar loop.
  const __m256 d = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)), _mm256_mul_ps(dz, dz));
  const __m256 m1 = _mm256_cmp_ps(d, g->d1, _CMP_LT_OQ);
  if (kTwo) {
    const __m256 m2 = _mm256_cmp_ps(d, g->d2, _CMP_LT_OQ);
    g->d2 = _mm256_blendv_ps(_mm256_blendv_ps(g->d2, d, m2), g->d1, m1);
    g->i2 = _mm256_blendv_ps(_mm256_blendv_ps(g->i2, index, m2), g->i1, m1);
  }
  g->d1 = _mm256_blendv_ps(g->d1, d, m1);
  g->i1 = _mm256_blendv_ps(g->i1, index, m1);
}

template <bool kTwo>
__attribute__((target("avx2"))) void load_group(const glm::vec3* p, Group* g) {
  alignas(32) float xs[8], ys[8], zs[8];
  for (int k = 0; k < 8; ++k) {
    xs[k] = p[k].x;
    ys[k] = p[k].y;
    zs[k] = p[k].z;
  }
  g->x = _mm256_load_ps(xs);
  g->y = _mm256_load_ps(ys);
  g->z = _mm256_load_ps(zs);
  g->d1 = g->d2 = _mm256_set1_ps(kInf);
  g->i1 = g->i2 = _mm256_setzero_ps();
}

template <bool kTwo>
__attribute__((target("avx2"))) void store_group(const Group& g, size_t n, NearestPair* out) {
  alignas(32) float d1s[8], d2s[8], i1s[8], i2s[8];
  _mm256_store_ps(d1s, g.d1);
  _mm256_store_ps(d2s, g.d2);
  _mm256_store_ps(i1s, g.i1);
  _mm256_store_ps(i2s, g.i2);
  for (int k = 0; k < 8; ++k) {
    const uint32_t a = static_cast<uint32_t>(i1s[k]);
    out[k] = {a, (!kTwo || n == 1) ? a : static_cast<uint32_t>(i2s[k]), d1s[k], kTwo ? d2s[k] : kInf};
  }
}

template <bool kTwo>
__attribute__((target("avx2"))) void avx2_range(const glm::vec3* p, size_t begin, size_t end,
                                                const std::vector<glm::vec3>& c, NearestPair* out) {
  const size_t n = c.size();
  size_t v = begin;
  for (; v + 16 <= end; v += 16) {
    Group a, b;
    load_group<kTwo>(p + v, &a);
    load_group<kTwo>(p + v + 8, &b);
    for (size_t i = 0; i < n; ++i) {
      const __m256 cx = _mm256_set1_ps(c[i].x), cy = _mm256_set1_ps(c[i].y), cz = _mm256_set1_ps(c[i].z);
      const __m256 index = _mm256_set1_ps(static_cast<float>(i));
      step<kTwo>(&a, cx, cy, cz, index);
      step<kTwo>(&b, cx, cy, cz, index);
    }
    store_group<kTwo>(a, n, out + v);
    store_group<kTwo>(b, n, out + v + 8);
  }
  // Leaving 256-bit code with dirty upper halves makes the SSE code after it several times
  // slower on some processors (seen here: the seed baseline ran 7x slower after this kernel).
  _mm256_zeroupper();
  scalar_range(p, v, end, c, out);
  if (!kTwo)
    for (size_t k = v; k < end; ++k) out[k].second = out[k].first, out[k].d2 = kInf;
}

// The same search sixteen lanes wide with mask registers, as two groups of sixteen.
struct Group16 {
  __m512 x, y, z, d1, d2, i1, i2;
};

__attribute__((target("avx512f"))) void load16(const glm::vec3* p, Group16* g) {
  alignas(64) float xs[16], ys[16], zs[16];
  for (int k = 0; k < 16; ++k) {
    xs[k] = p[k].x;
    ys[k] = p[k].y;
    zs[k] = p[k].z;
  }
  g->x = _mm512_load_ps(xs);
  g->y = _mm512_load_ps(ys);
  g->z = _mm512_load_ps(zs);
  g->d1 = g->d2 = _mm512_set1_ps(kInf);
  g->i1 = g->i2 = _mm512_setzero_ps();
}

template <bool kTwo>
__attribute__((target("avx512f"), always_inline)) inline void step16(Group16* g, __m512 cx, __m512 cy, __m512 cz,
                                                                     __m512 index) {
  const __m512 dx = _mm512_sub_ps(g->x, cx), dy = _mm512_sub_ps(g->y, cy), dz = _mm512_sub_ps(g->z, cz);
  const __m512 d = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)), _mm512_mul_ps(dz, dz));
  const __mmask16 m1 = _mm512_cmp_ps_mask(d, g->d1, _CMP_LT_OQ);
  if (kTwo) {
    const __mmask16 m2 = _mm512_cmp_ps_mask(d, g->d2, _CMP_LT_OQ);
    g->d2 = _mm512_mask_blend_ps(m1, _mm512_mask_blend_ps(m2, g->d2, d), g->d1);
    g->i2 = _mm512_mask_blend_ps(m1, _mm512_mask_blend_ps(m2, g->i2, index), g->i1);
  }
  g->d1 = _mm512_mask_blend_ps(m1, g->d1, d);
  g->i1 = _mm512_mask_blend_ps(m1, g->i1, index);
}

template <bool kTwo>
__attribute__((target("avx512f"))) void store16(const Group16& g, size_t n, NearestPair* out) {
  alignas(64) float d1s[16], d2s[16], i1s[16], i2s[16];
  _mm512_store_ps(d1s, g.d1);
  _mm512_store_ps(d2s, g.d2);
  _mm512_store_ps(i1s, g.i1);
  _mm512_store_ps(i2s, g.i2);
  for (int k = 0; k < 16; ++k) {
    const uint32_t a = static_cast<uint32_t>(i1s[k]);
    out[k] = {a, (!kTwo || n == 1) ? a : static_cast<uint32_t>(i2s[k]), d1s[k], kTwo ? d2s[k] : kInf};
  }
}

template <bool kTwo>
__attribute__((target("avx512f"))) void avx512_range(const glm::vec3* p, size_t begin, size_t end,
                                                     const std::vector<glm::vec3>& c, NearestPair* out) {
  const size_t n = c.size();
  size_t v = begin;
  for (; v + 32 <= end; v += 32) {
    Group16 a, b;
    load16(p + v, &a);
    load16(p + v + 16, &b);
    for (size_t i = 0; i < n; ++i) {
      const __m512 cx = _mm512_set1_ps(c[i].x), cy = _mm512_set1_ps(c[i].y), cz = _mm512_set1_ps(c[i].z);
      const __m512 index = _mm512_set1_ps(static_cast<float>(i));
      step16<kTwo>(&a, cx, cy, cz, index);
      step16<kTwo>(&b, cx, cy, cz, index);
    }
    store16<kTwo>(a, n, out + v);
    store16<kTwo>(b, n, out + v + 16);
  }
  _mm256_zeroupper();
  avx2_range<kTwo>(p, v, end, c, out);
}

bool detect_avx512() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f");
}

bool detect_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}
#endif

}  // namespace

bool nearest_two_uses_simd() {
#ifdef RIGSCOPE_X86
  static const bool avx2 = detect_avx2();
  return avx2;
#else
  return false;
#endif
}

void nearest_two_reference(const glm::vec3* positions, size_t count, const std::vector<glm::vec3>& candidates,
                           NearestPair* out) {
  scalar_range(positions, 0, count, candidates, out);
}

namespace {

template <bool kTwo>
void search_serial(const glm::vec3* positions, size_t count, const std::vector<glm::vec3>& candidates,
                   NearestPair* out) {
#ifdef RIGSCOPE_X86
  if (nearest_two_uses_simd()) {
    static const bool avx512 = detect_avx512();
    avx512 ? avx512_range<kTwo>(positions, 0, count, candidates, out)
           : avx2_range<kTwo>(positions, 0, count, candidates, out);
    return;
  }
#endif
  scalar_range(positions, 0, count, candidates, out);
  if (!kTwo)
    for (size_t k = 0; k < count; ++k) out[k].second = out[k].first, out[k].d2 = kInf;
}

template <bool kTwo>
void search(const glm::vec3* positions, size_t count, const std::vector<glm::vec3>& candidates, NearestPair* out) {
  parallel_for(count, search_min_chunk(candidates.size()), [&](size_t begin, size_t end) {
    search_serial<kTwo>(positions + begin, end - begin, candidates, out + begin);
  });
}

}  // namespace

size_t search_min_chunk(size_t candidates) {
  return std::max<size_t>(64, 50000 / std::max<size_t>(candidates, 1));
}

void nearest_two_serial(const glm::vec3* positions, size_t count, const std::vector<glm::vec3>& candidates,
                        NearestPair* out) {
  search_serial<true>(positions, count, candidates, out);
}

void nearest_one_serial(const glm::vec3* positions, size_t count, const std::vector<glm::vec3>& candidates,
                        NearestPair* out) {
  search_serial<false>(positions, count, candidates, out);
}

void nearest_two(const glm::vec3* positions, size_t count, const std::vector<glm::vec3>& candidates, NearestPair* out) {
  search<true>(positions, count, candidates, out);
}

void nearest_one(const glm::vec3* positions, size_t count, const std::vector<glm::vec3>& candidates, NearestPair* out) {
  search<false>(positions, count, candidates, out);
}

}  // namespace rig
