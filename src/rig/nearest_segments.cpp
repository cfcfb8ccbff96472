#include "rig/nearest_segments.h"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define RIGSCOPE_X86 1
#endif

namespace rig {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

bool has_segments(const CandidateSet& c) {
  return c.segment_first.size() == c.joints.size() + 1 && !c.segment_start.empty();
}

// axis / dot(axis, axis), so that t = dot(w, scaled); 0 for a segment of length 0 (then t = 0:
// the distance to its start).
glm::vec3 scaled_axis(const glm::vec3& axis) {
  const float l2 = axis.x * axis.x + axis.y * axis.y + axis.z * axis.z;
  const float inv = l2 > 0.0f ? 1.0f / l2 : 0.0f;
  return {axis.x * inv, axis.y * inv, axis.z * inv};
}

// The squared distance from p to one segment, with the fused multiply-adds of the SIMD kernels
// in the same places (one rounding each, as std::fma gives), so that both agree bit for bit.
float segment_distance2(const glm::vec3& p, const glm::vec3& a, const glm::vec3& axis, const glm::vec3& u) {
  const float wx = p.x - a.x, wy = p.y - a.y, wz = p.z - a.z;
  float t = std::fma(wz, u.z, std::fma(wy, u.y, wx * u.x));
  t = std::min(std::max(t, 0.0f), 1.0f);
  const float ex = std::fma(-t, axis.x, wx), ey = std::fma(-t, axis.y, wy), ez = std::fma(-t, axis.z, wz);
  return std::fma(ez, ez, std::fma(ey, ey, ex * ex));
}

// The box around each candidate's segments, which lets a block of vertices skip the candidates
// that cannot be nearest to any of them (below).
// Structure of arrays, `count` candidates each, padded with empty boxes (lo +inf, hi -inf) to a
// multiple of 16 so that the SIMD pass reads whole registers.
struct CandidateBoxes {
  const float *lo_x, *lo_y, *lo_z, *hi_x, *hi_y, *hi_z;
  size_t padded;
};

// A candidate is skipped for a block when the squared gap between the block's box and its box
// (no vertex of the block is nearer to any of its segments) exceeds the bound by more than
// rounding could account for: the kernels' fused distances may lie a few ulps below the exact
// ones.
inline float slack(float bound) {
  return bound * 1.0001f + 1e-30f;
}

// Writes to `list` (room for boxes.padded) the candidates, in index order, that the block
// [lo, hi] must evaluate against `bound`; returns how many. Branch-free, so the pattern of
// skips costs no mispredictions.
size_t scalar_survivors(const glm::vec3& lo, const glm::vec3& hi, const CandidateBoxes& b, size_t n, float bound,
                        uint32_t* list) {
  const float limit = slack(bound);
  size_t kept = 0;
  for (size_t i = 0; i < n; ++i) {
    const float gx = std::max(std::max(b.lo_x[i] - hi.x, lo.x - b.hi_x[i]), 0.0f);
    const float gy = std::max(std::max(b.lo_y[i] - hi.y, lo.y - b.hi_y[i]), 0.0f);
    const float gz = std::max(std::max(b.lo_z[i] - hi.z, lo.z - b.hi_z[i]), 0.0f);
    list[kept] = static_cast<uint32_t>(i);
    kept += (gx * gx + gy * gy + gz * gz > limit) ? 0 : 1;
  }
  return kept;
}

// The seed candidates of the next block: up to three distinct ones among what the last block's
// first and last vertices found nearest (then second nearest); `count` of them.
struct Seeds {
  uint32_t at[3] = {0, 0, 0};
  int count = 0;
  void add(uint32_t i) {
    for (int k = 0; k < count; ++k)
      if (at[k] == i) return;
    if (count < 3) at[count++] = i;
  }
};

Seeds next_seeds(const NearestPair& first, const NearestPair& last, bool two) {
  Seeds s;
  s.add(first.first);
  s.add(last.first);
  if (two) {
    s.add(first.second);
    s.add(last.second);
  }
  return s;
}

void scalar_range(const glm::vec3* p, size_t count, const CandidateSet& c, const glm::vec3* u, bool two,
                  NearestPair* out) {
  const size_t n = c.joints.size();
  for (size_t v = 0; v < count; ++v) {
    float d1 = kInf, d2 = kInf;
    uint32_t i1 = 0, i2 = 0;
    for (size_t i = 0; i < n; ++i) {
      float d = kInf;
      for (uint32_t s = c.segment_first[i]; s < c.segment_first[i + 1]; ++s)
        d = std::min(d, segment_distance2(p[v], c.segment_start[s], c.segment_axis[s], u[s]));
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
    if (n == 1 || !two) i2 = i1;
    out[v] = {i1, i2, d1, two ? d2 : kInf};
  }
}

#ifdef RIGSCOPE_X86
// Sixteen vertices per step, as two groups of eight whose chains of dependent operations overlap
// (as in nearest_joints.cpp); the segments broadcast one at a time. Per candidate, the minimum over
// its segments, then nearest_joints' update (m1 = d < d1, m2 = d < d2) with masks. Candidate
// indices travel as floats (exact below 2^24).
struct Lanes8 {
  __m256 x, y, z, d1, d2, i1, i2, d;
};

__attribute__((target("avx2,fma"), always_inline)) inline void load8(const glm::vec3* p, Lanes8* g) {
  alignas(32) float xs[8], ys[8], zs[8];
  for (int k = 0; k < 8; ++k) xs[k] = p[k].x, ys[k] = p[k].y, zs[k] = p[k].z;
  g->x = _mm256_load_ps(xs);
  g->y = _mm256_load_ps(ys);
  g->z = _mm256_load_ps(zs);
  g->d = g->d1 = g->d2 = _mm256_set1_ps(kInf);
  g->i1 = g->i2 = _mm256_setzero_ps();
}

// The squared distance to one segment, folded into g->d by minimum, fused as the scalar loop:
// t = fma(wz, uz, fma(wy, uy, wx*ux)) with u = axis / |axis|^2, e = fma(-t, axis, w),
// fma(ez, ez, fma(ey, ey, ex*ex)). The first segment of a candidate sets g->d (`first`).
__attribute__((target("avx2,fma"), always_inline)) inline void segment8(Lanes8* g, __m256 px, __m256 py, __m256 pz,
                                                                        __m256 ax, __m256 ay, __m256 az, __m256 ux,
                                                                        __m256 uy, __m256 uz, bool first) {
  const __m256 wx = _mm256_sub_ps(g->x, px), wy = _mm256_sub_ps(g->y, py), wz = _mm256_sub_ps(g->z, pz);
  __m256 t = _mm256_fmadd_ps(wz, uz, _mm256_fmadd_ps(wy, uy, _mm256_mul_ps(wx, ux)));
  t = _mm256_min_ps(_mm256_max_ps(t, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
  const __m256 ex = _mm256_fnmadd_ps(t, ax, wx), ey = _mm256_fnmadd_ps(t, ay, wy), ez = _mm256_fnmadd_ps(t, az, wz);
  const __m256 e = _mm256_fmadd_ps(ez, ez, _mm256_fmadd_ps(ey, ey, _mm256_mul_ps(ex, ex)));
  g->d = first ? e : _mm256_min_ps(g->d, e);
}

__attribute__((target("avx2,fma"), always_inline)) inline void update8(Lanes8* g, __m256 index, bool two) {
  const __m256 m1 = _mm256_cmp_ps(g->d, g->d1, _CMP_LT_OQ);
  if (two) {
    const __m256 m2 = _mm256_cmp_ps(g->d, g->d2, _CMP_LT_OQ);
    g->d2 = _mm256_blendv_ps(_mm256_blendv_ps(g->d2, g->d, m2), g->d1, m1);
    g->i2 = _mm256_blendv_ps(_mm256_blendv_ps(g->i2, index, m2), g->i1, m1);
  }
  g->d1 = _mm256_blendv_ps(g->d1, g->d, m1);
  g->i1 = _mm256_blendv_ps(g->i1, index, m1);
}

__attribute__((target("avx2,fma"), always_inline)) inline void store8(const Lanes8& g, size_t n, bool two,
                                                                      NearestPair* out) {
  alignas(32) float d1s[8], d2s[8], i1s[8], i2s[8];
  _mm256_store_ps(d1s, g.d1);
  _mm256_store_ps(d2s, g.d2);
  _mm256_store_ps(i1s, g.i1);
  _mm256_store_ps(i2s, g.i2);
  for (int k = 0; k < 8; ++k) {
    const uint32_t first = static_cast<uint32_t>(i1s[k]);
    out[k] = {first, (!two || n == 1) ? first : static_cast<uint32_t>(i2s[k]), d1s[k], two ? d2s[k] : kInf};
  }
}

// The squared distances of a candidate's segments folded by minimum into both groups' `d`.
__attribute__((target("avx2,fma"), always_inline)) inline void candidate8(Lanes8* a, Lanes8* b, const CandidateSet& c,
                                                                          const glm::vec3* u, size_t i) {
  const uint32_t* first = c.segment_first.data();
  const glm::vec3* start = c.segment_start.data();
  const glm::vec3* axis = c.segment_axis.data();
  if (first[i] == first[i + 1]) a->d = b->d = _mm256_set1_ps(kInf);  // no segment: never nearer
  for (uint32_t s = first[i]; s < first[i + 1]; ++s) {
    const __m256 px = _mm256_set1_ps(start[s].x), py = _mm256_set1_ps(start[s].y), pz = _mm256_set1_ps(start[s].z);
    const __m256 ax = _mm256_set1_ps(axis[s].x), ay = _mm256_set1_ps(axis[s].y), az = _mm256_set1_ps(axis[s].z);
    const __m256 ux = _mm256_set1_ps(u[s].x), uy = _mm256_set1_ps(u[s].y), uz = _mm256_set1_ps(u[s].z);
    const bool begins = s == first[i];
    segment8(a, px, py, pz, ax, ay, az, ux, uy, uz, begins);
    segment8(b, px, py, pz, ax, ay, az, ux, uy, uz, begins);
  }
}

__attribute__((target("avx2,fma"), always_inline)) inline float lane_max8(__m256 x) {
  alignas(32) float xs[8];
  _mm256_store_ps(xs, x);
  float m = xs[0];
  for (int k = 1; k < 8; ++k) m = std::max(m, xs[k]);
  return m;
}

// Per block of 16 vertices (`list`: room for boxes.padded candidate indices): a bound first, the
// largest over the lanes of each lane's nearest (or second nearest) among a few seed candidates
// (those the previous block found, so the bound is tight where the mesh is stored in order), then
// every candidate in index order as the plain loop takes them, skipping those whose box lies
// beyond the bound for the whole block. A skipped candidate is farther than each lane's nearest
// (or second nearest) and takes part in no tie, so the results are the plain loop's exactly.
__attribute__((target("avx2,fma"))) void avx2_range(const glm::vec3* p, size_t count, const CandidateSet& c,
                                                    const glm::vec3* u, const CandidateBoxes& boxes, bool two,
                                                    uint32_t* list, NearestPair* out) {
  const size_t n = c.joints.size();
  Seeds seeds;
  seeds.add(0);
  if (n > 1) seeds.add(1);
  size_t v = 0;
  for (; v + 16 <= count; v += 16) {
    Lanes8 a, b;
    load8(p + v, &a);
    load8(p + v + 8, &b);
    glm::vec3 lo = p[v], hi = p[v];
    for (size_t k = v + 1; k < v + 16; ++k) lo = glm::min(lo, p[k]), hi = glm::max(hi, p[k]);
    // m1, m2: per lane the smallest and second smallest seed distance; the seeds' distances are
    // kept for their turn in index order below.
    __m256 seed_a[3], seed_b[3];
    __m256 m1a = _mm256_set1_ps(kInf), m2a = m1a, m1b = m1a, m2b = m1a;
    for (int k = 0; k < seeds.count; ++k) {
      candidate8(&a, &b, c, u, seeds.at[k]);
      seed_a[k] = a.d;
      seed_b[k] = b.d;
      m2a = _mm256_min_ps(m2a, _mm256_max_ps(m1a, a.d));
      m1a = _mm256_min_ps(m1a, a.d);
      m2b = _mm256_min_ps(m2b, _mm256_max_ps(m1b, b.d));
      m1b = _mm256_min_ps(m1b, b.d);
    }
    const float bound = two ? std::max(lane_max8(m2a), lane_max8(m2b)) : std::max(lane_max8(m1a), lane_max8(m1b));
    const size_t kept = scalar_survivors(lo, hi, boxes, n, bound, list);
    for (size_t k = 0; k < kept; ++k) {
      const uint32_t i = list[k];
      int seed = -1;
      for (int q = 0; q < seeds.count; ++q) seed = seeds.at[q] == i ? q : seed;
      if (seed >= 0) {
        a.d = seed_a[seed];
        b.d = seed_b[seed];
      } else {
        candidate8(&a, &b, c, u, i);
      }
      const __m256 index = _mm256_set1_ps(static_cast<float>(i));
      update8(&a, index, two);
      update8(&b, index, two);
    }
    store8(a, n, two, out + v);
    store8(b, n, two, out + v + 8);
    seeds = next_seeds(out[v], out[v + 15], two);
  }
  _mm256_zeroupper();  // see nearest_joints.cpp
  scalar_range(p + v, count - v, c, u, two, out + v);
}

// The same sixteen lanes wide with mask registers, as two groups of sixteen. GCC 12 warns that
// the undefined pass-through operand of its own _mm512_min_ps / _mm512_max_ps is uninitialised.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
struct Lanes16 {
  __m512 x, y, z, d1, d2, i1, i2, d;
};

__attribute__((target("avx512f,fma"), always_inline)) inline void load16(const glm::vec3* p, Lanes16* g) {
  alignas(64) float xs[16], ys[16], zs[16];
  for (int k = 0; k < 16; ++k) xs[k] = p[k].x, ys[k] = p[k].y, zs[k] = p[k].z;
  g->x = _mm512_load_ps(xs);
  g->y = _mm512_load_ps(ys);
  g->z = _mm512_load_ps(zs);
  g->d = g->d1 = g->d2 = _mm512_set1_ps(kInf);
  g->i1 = g->i2 = _mm512_setzero_ps();
}

__attribute__((target("avx512f,fma"), always_inline)) inline void segment16(Lanes16* g, __m512 px, __m512 py, __m512 pz,
                                                                            __m512 ax, __m512 ay, __m512 az, __m512 ux,
                                                                            __m512 uy, __m512 uz, bool first) {
  const __m512 wx = _mm512_sub_ps(g->x, px), wy = _mm512_sub_ps(g->y, py), wz = _mm512_sub_ps(g->z, pz);
  __m512 t = _mm512_fmadd_ps(wz, uz, _mm512_fmadd_ps(wy, uy, _mm512_mul_ps(wx, ux)));
  t = _mm512_min_ps(_mm512_max_ps(t, _mm512_setzero_ps()), _mm512_set1_ps(1.0f));
  const __m512 ex = _mm512_fnmadd_ps(t, ax, wx), ey = _mm512_fnmadd_ps(t, ay, wy), ez = _mm512_fnmadd_ps(t, az, wz);
  const __m512 e = _mm512_fmadd_ps(ez, ez, _mm512_fmadd_ps(ey, ey, _mm512_mul_ps(ex, ex)));
  g->d = first ? e : _mm512_min_ps(g->d, e);
}

__attribute__((target("avx512f,fma"), always_inline)) inline void update16(Lanes16* g, __m512 index, bool two) {
  const __mmask16 m1 = _mm512_cmp_ps_mask(g->d, g->d1, _CMP_LT_OQ);
  if (two) {
    const __mmask16 m2 = _mm512_cmp_ps_mask(g->d, g->d2, _CMP_LT_OQ);
    g->d2 = _mm512_mask_blend_ps(m1, _mm512_mask_blend_ps(m2, g->d2, g->d), g->d1);
    g->i2 = _mm512_mask_blend_ps(m1, _mm512_mask_blend_ps(m2, g->i2, index), g->i1);
  }
  g->d1 = _mm512_mask_blend_ps(m1, g->d1, g->d);
  g->i1 = _mm512_mask_blend_ps(m1, g->i1, index);
}

__attribute__((target("avx512f,fma"), always_inline)) inline void store16(const Lanes16& g, size_t n, bool two,
                                                                          NearestPair* out) {
  alignas(64) float d1s[16], d2s[16], i1s[16], i2s[16];
  _mm512_store_ps(d1s, g.d1);
  _mm512_store_ps(d2s, g.d2);
  _mm512_store_ps(i1s, g.i1);
  _mm512_store_ps(i2s, g.i2);
  for (int k = 0; k < 16; ++k) {
    const uint32_t first = static_cast<uint32_t>(i1s[k]);
    out[k] = {first, (!two || n == 1) ? first : static_cast<uint32_t>(i2s[k]), d1s[k], two ? d2s[k] : kInf};
  }
}

__attribute__((target("avx512f,fma"), always_inline)) inline void candidate16(Lanes16* a, Lanes16* b,
                                                                              const CandidateSet& c, const glm::vec3* u,
                                                                              size_t i) {
  const uint32_t* first = c.segment_first.data();
  const glm::vec3* start = c.segment_start.data();
  const glm::vec3* axis = c.segment_axis.data();
  if (first[i] == first[i + 1]) a->d = b->d = _mm512_set1_ps(kInf);  // no segment: never nearer
  for (uint32_t s = first[i]; s < first[i + 1]; ++s) {
    const __m512 px = _mm512_set1_ps(start[s].x), py = _mm512_set1_ps(start[s].y), pz = _mm512_set1_ps(start[s].z);
    const __m512 ax = _mm512_set1_ps(axis[s].x), ay = _mm512_set1_ps(axis[s].y), az = _mm512_set1_ps(axis[s].z);
    const __m512 ux = _mm512_set1_ps(u[s].x), uy = _mm512_set1_ps(u[s].y), uz = _mm512_set1_ps(u[s].z);
    const bool begins = s == first[i];
    segment16(a, px, py, pz, ax, ay, az, ux, uy, uz, begins);
    segment16(b, px, py, pz, ax, ay, az, ux, uy, uz, begins);
  }
}

// scalar_survivors sixteen candidates per step, kept indices compressed into the list.
__attribute__((target("avx512f,fma"))) size_t avx512_survivors(const glm::vec3& lo, const glm::vec3& hi,
                                                               const CandidateBoxes& b, size_t n, float bound,
                                                               uint32_t* list) {
  const __m512 zero = _mm512_setzero_ps(), limit = _mm512_set1_ps(slack(bound));
  const __m512 lx = _mm512_set1_ps(lo.x), ly = _mm512_set1_ps(lo.y), lz = _mm512_set1_ps(lo.z);
  const __m512 hx = _mm512_set1_ps(hi.x), hy = _mm512_set1_ps(hi.y), hz = _mm512_set1_ps(hi.z);
  __m512i index = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512i step = _mm512_set1_epi32(16);
  size_t kept = 0;
  for (size_t i = 0; i < b.padded; i += 16) {
    const __m512 gx = _mm512_max_ps(
        _mm512_max_ps(_mm512_sub_ps(_mm512_loadu_ps(b.lo_x + i), hx), _mm512_sub_ps(lx, _mm512_loadu_ps(b.hi_x + i))),
        zero);
    const __m512 gy = _mm512_max_ps(
        _mm512_max_ps(_mm512_sub_ps(_mm512_loadu_ps(b.lo_y + i), hy), _mm512_sub_ps(ly, _mm512_loadu_ps(b.hi_y + i))),
        zero);
    const __m512 gz = _mm512_max_ps(
        _mm512_max_ps(_mm512_sub_ps(_mm512_loadu_ps(b.lo_z + i), hz), _mm512_sub_ps(lz, _mm512_loadu_ps(b.hi_z + i))),
        zero);
    const __m512 g = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(gx, gx), _mm512_mul_ps(gy, gy)), _mm512_mul_ps(gz, gz));
    // The padding past the n candidates never survives, even against an infinite bound.
    const __mmask16 real = static_cast<__mmask16>(n - i >= 16 ? 0xFFFFu : (1u << (n - i)) - 1u);
    const __mmask16 keep = _mm512_cmp_ps_mask(g, limit, _CMP_NGT_UQ) & real;  // NaN keeps
    _mm512_mask_compressstoreu_epi32(list + kept, keep, index);
    kept += static_cast<size_t>(__builtin_popcount(keep));
    index = _mm512_add_epi32(index, step);
  }
  return kept;
}

// avx2_range's blocks, 32 vertices each.
__attribute__((target("avx512f,fma"))) void avx512_range(const glm::vec3* p, size_t count, const CandidateSet& c,
                                                         const glm::vec3* u, const CandidateBoxes& boxes, bool two,
                                                         uint32_t* list, NearestPair* out) {
  const size_t n = c.joints.size();
  Seeds seeds;
  seeds.add(0);
  if (n > 1) seeds.add(1);
  size_t v = 0;
  for (; v + 32 <= count; v += 32) {
    Lanes16 a, b;
    load16(p + v, &a);
    load16(p + v + 16, &b);
    // The block's box from the lanes (a NaN coordinate only makes the box, and so the skipping,
    // useless for the block: see survivors).
    const glm::vec3 lo(std::min(_mm512_reduce_min_ps(a.x), _mm512_reduce_min_ps(b.x)),
                       std::min(_mm512_reduce_min_ps(a.y), _mm512_reduce_min_ps(b.y)),
                       std::min(_mm512_reduce_min_ps(a.z), _mm512_reduce_min_ps(b.z)));
    const glm::vec3 hi(std::max(_mm512_reduce_max_ps(a.x), _mm512_reduce_max_ps(b.x)),
                       std::max(_mm512_reduce_max_ps(a.y), _mm512_reduce_max_ps(b.y)),
                       std::max(_mm512_reduce_max_ps(a.z), _mm512_reduce_max_ps(b.z)));
    // The seeds' distances, kept for their turn in index order below.
    __m512 seed_a[3], seed_b[3];
    __m512 m1a = _mm512_set1_ps(kInf), m2a = m1a, m1b = m1a, m2b = m1a;
    for (int k = 0; k < seeds.count; ++k) {
      candidate16(&a, &b, c, u, seeds.at[k]);
      seed_a[k] = a.d;
      seed_b[k] = b.d;
      m2a = _mm512_min_ps(m2a, _mm512_max_ps(m1a, a.d));
      m1a = _mm512_min_ps(m1a, a.d);
      m2b = _mm512_min_ps(m2b, _mm512_max_ps(m1b, b.d));
      m1b = _mm512_min_ps(m1b, b.d);
    }
    const float bound =
        two ? _mm512_reduce_max_ps(_mm512_max_ps(m2a, m2b)) : _mm512_reduce_max_ps(_mm512_max_ps(m1a, m1b));
    const size_t kept = avx512_survivors(lo, hi, boxes, n, bound, list);
    for (size_t k = 0; k < kept; ++k) {
      const uint32_t i = list[k];
      int seed = -1;
      for (int q = 0; q < seeds.count; ++q) seed = seeds.at[q] == i ? q : seed;
      if (seed >= 0) {
        a.d = seed_a[seed];
        b.d = seed_b[seed];
      } else {
        candidate16(&a, &b, c, u, i);
      }
      const __m512 index = _mm512_set1_ps(static_cast<float>(i));
      update16(&a, index, two);
      update16(&b, index, two);
    }
    store16(a, n, two, out + v);
    store16(b, n, two, out + v + 16);
    seeds = next_seeds(out[v], out[v + 31], two);
  }
  _mm256_zeroupper();
  avx2_range(p + v, count - v, c, u, boxes, two, list, out + v);
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

bool has_avx512() {
  static const bool yes = __builtin_cpu_supports("avx512f");
  return yes;
}

bool has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return yes;
}
#endif

// The points search of nearest_joints for a set without segments.
void points(const glm::vec3* p, size_t count, const CandidateSet& c, bool two, NearestPair* out) {
  if (two) {
    nearest_two_serial(p, count, c.positions, out);
  } else {
    nearest_one_serial(p, count, c.positions, out);
  }
}

}  // namespace

void nearest_segments_serial(const glm::vec3* positions, size_t count, const CandidateSet& c, bool two,
                             NearestPair* out) {
  if (!has_segments(c)) return points(positions, count, c, two, out);
  // axis / length^2 per segment, on the stack for the common sizes (no allocation per call).
  constexpr size_t kStack = 512;
  glm::vec3 stack[kStack];
  std::vector<glm::vec3> heap;
  glm::vec3* u = stack;
  if (c.segment_axis.size() > kStack) {
    heap.resize(c.segment_axis.size());
    u = heap.data();
  }
  for (size_t s = 0; s < c.segment_axis.size(); ++s) u[s] = scaled_axis(c.segment_axis[s]);
#ifdef RIGSCOPE_X86
  if (has_avx512() || has_avx2()) {
    // Each candidate's box (six padded float arrays) and the survivors' list, on the stack
    // likewise.
    const size_t n = c.joints.size(), padded = (n + 15) / 16 * 16;
    float box_stack[7 * kStack];
    std::vector<float> box_heap;
    float* box = box_stack;
    if (padded > kStack) {
      box_heap.resize(7 * padded);
      box = box_heap.data();
    }
    for (size_t i = 0; i < padded; ++i) {
      glm::vec3 lo(kInf), hi(-kInf);
      for (uint32_t s = i < n ? c.segment_first[i] : 0; i < n && s < c.segment_first[i + 1]; ++s) {
        const glm::vec3 a = c.segment_start[s], b = a + c.segment_axis[s];
        lo = glm::min(lo, glm::min(a, b));
        hi = glm::max(hi, glm::max(a, b));
      }
      box[i] = lo.x, box[padded + i] = lo.y, box[2 * padded + i] = lo.z;
      box[3 * padded + i] = hi.x, box[4 * padded + i] = hi.y, box[5 * padded + i] = hi.z;
    }
    const CandidateBoxes boxes{
        box, box + padded, box + 2 * padded, box + 3 * padded, box + 4 * padded, box + 5 * padded, padded};
    uint32_t* list = reinterpret_cast<uint32_t*>(box + 6 * padded);
    if (has_avx512()) return avx512_range(positions, count, c, u, boxes, two, list, out);
    return avx2_range(positions, count, c, u, boxes, two, list, out);
  }
#endif
  scalar_range(positions, count, c, u, two, out);
}

void nearest_segments_reference(const glm::vec3* positions, size_t count, const CandidateSet& c, bool two,
                                NearestPair* out) {
  if (!has_segments(c)) {
    nearest_two_reference(positions, count, c.positions, out);
    if (!two)
      for (size_t v = 0; v < count; ++v) out[v].second = out[v].first, out[v].d2 = kInf;
    return;
  }
  std::vector<glm::vec3> u(c.segment_axis.size());
  for (size_t s = 0; s < u.size(); ++s) u[s] = scaled_axis(c.segment_axis[s]);
  scalar_range(positions, count, c, u.data(), two, out);
}

size_t segment_search_min_chunk(const CandidateSet& c) {
  return search_min_chunk(std::max<size_t>(c.segment_start.size(), c.positions.size()) * 2);
}

}  // namespace rig
