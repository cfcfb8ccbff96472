// The AVX-512 skinning kernel: sixteen vertices per pass, one vertex per float lane, one loop per
// influence count, and the cofactor normal transform only where it is needed.
//
// Each vertex blends its matrices in one register (a whole 4x4: [col0 | col1 | col2 | col3]), in
// the AVX2 kernel's order of operations (rig/skinning.cpp); a 16 x 16 transpose then leaves one
// register per element of the affine part, holding it for all sixteen vertices, and positions
// and normals are deinterleaved likewise, so that the position and normal math runs once per
// component with no shuffles. Positions are the AVX2 kernel's bit for bit; normals differ from
// it by the last bits of the reciprocal square root. The last 1 to 15 vertices run through
// copies padded with unweighted vertices, so nothing outside the caller's arrays is touched.

#include "rig/detail/skin_kernels.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>

#include <cstring>

namespace rig::detail {

// GCC 12 warns, wrongly, that the undefined pass-through operand inside its own shuffles and
// permutes (_mm512_undefined_ps) is uninitialised.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

namespace {

#define RIGSCOPE_AVX512 __attribute__((target("avx512f,fma")))

// One vertex's matrices blended by its first kInfluences weights, in the AVX2 kernel's order
// (m0 w0, then one fused multiply-add per further influence). A trailing weight of 0 adds an
// exact 0, so stopping at the vertex's count changes no bit.
template <int kInfluences>
RIGSCOPE_AVX512 inline __m512 blend(const float* skinning, const uint32_t* joints, const float* weights) {
  __m512 a = _mm512_mul_ps(_mm512_loadu_ps(skinning + 16 * static_cast<size_t>(joints[0])), _mm512_set1_ps(weights[0]));
  for (int k = 1; k < kInfluences; ++k) {
    a = _mm512_fmadd_ps(_mm512_loadu_ps(skinning + 16 * static_cast<size_t>(joints[k])), _mm512_set1_ps(weights[k]), a);
  }
  return a;
}

// How a pass transforms normals.
enum class NormalMode { kNone, kCofactor, kMatrix };

// A lane mask (bit 4i + k: slot k of vertex i) reduced to one bit per vertex, set where any of
// its four bits is.
inline unsigned any_of_four(unsigned lanes) {
  const unsigned t = lanes | lanes >> 1 | lanes >> 2 | lanes >> 3;
  return (t & 1u) | ((t >> 3) & 2u) | ((t >> 6) & 4u) | ((t >> 9) & 8u);
}

// A permutation of three registers into one: lanes from the first two (`pair`, bit 4: the
// second), then, where `from_third` is set, from the third (`third`).
struct Permute3 {
  alignas(64) int32_t pair[16];
  alignas(64) int32_t third[16];
  uint16_t from_third;
};

// Adds to `d` that output lane `lane` takes float `src` of the 48 in the three registers.
constexpr void take(Permute3* d, int lane, int src) {
  d->pair[lane] = src < 32 ? src : 0;
  d->third[lane] = src < 32 ? 0 : src - 32;
  if (src >= 32) d->from_third = static_cast<uint16_t>(d->from_third | (1u << lane));
}

// Component c of 16 packed vec3 (48 floats in three registers) into one register.
constexpr Permute3 make_deinterleave(int c) {
  Permute3 d{};
  for (int i = 0; i < 16; ++i) take(&d, i, 3 * i + c);
  return d;
}

// Floats 16r .. 16r + 15 of the packed vec3 from the x, y and z registers.
constexpr Permute3 make_interleave(int r) {
  Permute3 d{};
  for (int f = 0; f < 16; ++f) {
    const int g = 16 * r + f;
    take(&d, f, g / 3 + 16 * (g % 3));
  }
  return d;
}

constexpr Permute3 kDeinterleave[3] = {make_deinterleave(0), make_deinterleave(1), make_deinterleave(2)};
constexpr Permute3 kInterleave[3] = {make_interleave(0), make_interleave(1), make_interleave(2)};

struct Soa3 {
  __m512 x, y, z;
};

RIGSCOPE_AVX512 inline __m512 permute3(__m512 a, __m512 b, __m512 c, const Permute3& d) {
  const __m512 t = _mm512_permutex2var_ps(a, _mm512_load_si512(d.pair), b);
  return _mm512_mask_permutexvar_ps(t, d.from_third, _mm512_load_si512(d.third), c);
}

RIGSCOPE_AVX512 inline Soa3 load_soa(const float* p) {
  const __m512 a = _mm512_loadu_ps(p), b = _mm512_loadu_ps(p + 16), c = _mm512_loadu_ps(p + 32);
  return {permute3(a, b, c, kDeinterleave[0]), permute3(a, b, c, kDeinterleave[1]),
          permute3(a, b, c, kDeinterleave[2])};
}

RIGSCOPE_AVX512 inline void store_soa(const Soa3& s, float* p) {
  for (int r = 0; r < 3; ++r) _mm512_storeu_ps(p + 16 * r, permute3(s.x, s.y, s.z, kInterleave[r]));
}

// The affine part of sixteen blended matrices, one register per element: c[k] is column k
// (k = 3: the translation).
struct Columns16 {
  Soa3 c[4];
};

// Rows 0..2 of the four columns of four vertices: row k of column L in lane L, vertex i in
// float i of the lane.
struct Rows4 {
  __m512 r0, r1, r2;
};

// Blends four consecutive vertices and transposes their elements within 128-bit lanes (the
// bottom row is not needed).
template <int kInfluences>
RIGSCOPE_AVX512 inline Rows4 blend_group(const float* skinning, const uint32_t* joints, const float* weights) {
  const __m512 a0 = blend<kInfluences>(skinning, joints, weights);
  const __m512 a1 = blend<kInfluences>(skinning, joints + 4, weights + 4);
  const __m512 a2 = blend<kInfluences>(skinning, joints + 8, weights + 8);
  const __m512 a3 = blend<kInfluences>(skinning, joints + 12, weights + 12);
  const __m512d lo01 = _mm512_castps_pd(_mm512_unpacklo_ps(a0, a1)),
                hi01 = _mm512_castps_pd(_mm512_unpackhi_ps(a0, a1));
  const __m512d lo23 = _mm512_castps_pd(_mm512_unpacklo_ps(a2, a3)),
                hi23 = _mm512_castps_pd(_mm512_unpackhi_ps(a2, a3));
  return {_mm512_castpd_ps(_mm512_unpacklo_pd(lo01, lo23)), _mm512_castpd_ps(_mm512_unpackhi_pd(lo01, lo23)),
          _mm512_castpd_ps(_mm512_unpacklo_pd(hi01, hi23))};
}

// The 4 x 4 transpose of 128-bit blocks: lane L of g0..g3 into *cL, which then holds one element
// of column L for all sixteen vertices.
RIGSCOPE_AVX512 inline void transpose_blocks(__m512 g0, __m512 g1, __m512 g2, __m512 g3, __m512* c0, __m512* c1,
                                             __m512* c2, __m512* c3) {
  const __m512 t0 = _mm512_shuffle_f32x4(g0, g1, 0x44), t1 = _mm512_shuffle_f32x4(g0, g1, 0xee);
  const __m512 t2 = _mm512_shuffle_f32x4(g2, g3, 0x44), t3 = _mm512_shuffle_f32x4(g2, g3, 0xee);
  *c0 = _mm512_shuffle_f32x4(t0, t2, 0x88);
  *c1 = _mm512_shuffle_f32x4(t0, t2, 0xdd);
  *c2 = _mm512_shuffle_f32x4(t1, t3, 0x88);
  *c3 = _mm512_shuffle_f32x4(t1, t3, 0xdd);
}

// kInfluences 0: every weighted vertex of the sixteen has one influence, on joint `rigid` (its
// weight is then 1, and m * 1 is m): each element broadcast, no blend and no transpose.
template <int kInfluences>
RIGSCOPE_AVX512 inline Columns16 blend16(const float* skinning, const uint32_t* joints, const float* weights,
                                         uint32_t rigid) {
  if constexpr (kInfluences == 0) {
    const float* e = skinning + 16 * static_cast<size_t>(rigid);
    Columns16 m;
    for (int c = 0; c < 4; ++c) {
      m.c[c] = {_mm512_set1_ps(e[4 * c]), _mm512_set1_ps(e[4 * c + 1]), _mm512_set1_ps(e[4 * c + 2])};
    }
    return m;
  } else {
    const Rows4 g0 = blend_group<kInfluences>(skinning, joints, weights);
    const Rows4 g1 = blend_group<kInfluences>(skinning, joints + 16, weights + 16);
    const Rows4 g2 = blend_group<kInfluences>(skinning, joints + 32, weights + 32);
    const Rows4 g3 = blend_group<kInfluences>(skinning, joints + 48, weights + 48);
    Columns16 m;
    transpose_blocks(g0.r0, g1.r0, g2.r0, g3.r0, &m.c[0].x, &m.c[1].x, &m.c[2].x, &m.c[3].x);
    transpose_blocks(g0.r1, g1.r1, g2.r1, g3.r1, &m.c[0].y, &m.c[1].y, &m.c[2].y, &m.c[3].y);
    transpose_blocks(g0.r2, g1.r2, g2.r2, g3.r2, &m.c[0].z, &m.c[1].z, &m.c[2].z, &m.c[3].z);
    return m;
  }
}

// Sixteen consecutive vertices: joints and weights 64 each, positions and normals 48 floats
// each; bit i of `unweighted` marks a vertex that keeps its bind position and normal. The
// position math is the AVX2 kernel's, in its order: equal to its results bit for bit.
template <int kInfluences, NormalMode kMode>
RIGSCOPE_AVX512 inline void skin_sixteen(const float* skinning, const uint32_t* joints, const float* weights,
                                         const float* positions, const float* normals, __mmask16 unweighted,
                                         uint32_t rigid, float* out_positions, float* out_normals) {
  const Columns16 m = blend16<kInfluences>(skinning, joints, weights, rigid);
  const Soa3 p = load_soa(positions);
  Soa3 o;
  o.x = _mm512_fmadd_ps(m.c[0].x, p.x, _mm512_fmadd_ps(m.c[1].x, p.y, _mm512_fmadd_ps(m.c[2].x, p.z, m.c[3].x)));
  o.y = _mm512_fmadd_ps(m.c[0].y, p.x, _mm512_fmadd_ps(m.c[1].y, p.y, _mm512_fmadd_ps(m.c[2].y, p.z, m.c[3].y)));
  o.z = _mm512_fmadd_ps(m.c[0].z, p.x, _mm512_fmadd_ps(m.c[1].z, p.y, _mm512_fmadd_ps(m.c[2].z, p.z, m.c[3].z)));
  if (unweighted) {
    o.x = _mm512_mask_blend_ps(unweighted, o.x, p.x);
    o.y = _mm512_mask_blend_ps(unweighted, o.y, p.y);
    o.z = _mm512_mask_blend_ps(unweighted, o.z, p.z);
  }
  store_soa(o, out_positions);
  if constexpr (kMode == NormalMode::kNone) return;

  const Soa3 n = load_soa(normals);
  const Soa3 &a = m.c[0], &b = m.c[1], &c = m.c[2];
  Soa3 r;
  __m512 flip = _mm512_setzero_ps();
  if constexpr (kMode == NormalMode::kCofactor) {
    // The cofactor columns b x c, c x a, a x b, each component as the AVX2 kernel computes it.
    const Soa3 k0 = {_mm512_fmsub_ps(b.y, c.z, _mm512_mul_ps(b.z, c.y)),
                     _mm512_fmsub_ps(b.z, c.x, _mm512_mul_ps(b.x, c.z)),
                     _mm512_fmsub_ps(b.x, c.y, _mm512_mul_ps(b.y, c.x))};
    const Soa3 k1 = {_mm512_fmsub_ps(c.y, a.z, _mm512_mul_ps(c.z, a.y)),
                     _mm512_fmsub_ps(c.z, a.x, _mm512_mul_ps(c.x, a.z)),
                     _mm512_fmsub_ps(c.x, a.y, _mm512_mul_ps(c.y, a.x))};
    const Soa3 k2 = {_mm512_fmsub_ps(a.y, b.z, _mm512_mul_ps(a.z, b.y)),
                     _mm512_fmsub_ps(a.z, b.x, _mm512_mul_ps(a.x, b.z)),
                     _mm512_fmsub_ps(a.x, b.y, _mm512_mul_ps(a.y, b.x))};
    r.x = _mm512_fmadd_ps(k0.x, n.x, _mm512_fmadd_ps(k1.x, n.y, _mm512_mul_ps(k2.x, n.z)));
    r.y = _mm512_fmadd_ps(k0.y, n.x, _mm512_fmadd_ps(k1.y, n.y, _mm512_mul_ps(k2.y, n.z)));
    r.z = _mm512_fmadd_ps(k0.z, n.x, _mm512_fmadd_ps(k1.z, n.y, _mm512_mul_ps(k2.z, n.z)));
    // A mirrored blend (negative determinant c . (a x b)) flips the normal back outwards.
    const __m512 det = _mm512_fmadd_ps(c.y, k2.y, _mm512_fmadd_ps(c.x, k2.x, _mm512_mul_ps(c.z, k2.z)));
    flip = _mm512_castsi512_ps(
        _mm512_and_si512(_mm512_castps_si512(det), _mm512_set1_epi32(static_cast<int>(0x80000000u))));
  } else {
    r.x = _mm512_fmadd_ps(a.x, n.x, _mm512_fmadd_ps(b.x, n.y, _mm512_mul_ps(c.x, n.z)));
    r.y = _mm512_fmadd_ps(a.y, n.x, _mm512_fmadd_ps(b.y, n.y, _mm512_mul_ps(c.y, n.z)));
    r.z = _mm512_fmadd_ps(a.z, n.x, _mm512_fmadd_ps(b.z, n.y, _mm512_mul_ps(c.z, n.z)));
  }
  const __m512 len2 = _mm512_fmadd_ps(r.z, r.z, _mm512_fmadd_ps(r.y, r.y, _mm512_mul_ps(r.x, r.x)));
  const __m512 y = _mm512_rsqrt14_ps(len2);
  __m512 inv = _mm512_mul_ps(_mm512_mul_ps(_mm512_set1_ps(0.5f), y),
                             _mm512_fnmadd_ps(_mm512_mul_ps(len2, y), y, _mm512_set1_ps(3.0f)));
  if constexpr (kMode == NormalMode::kCofactor) {
    inv = _mm512_castsi512_ps(_mm512_xor_si512(_mm512_castps_si512(inv), _mm512_castps_si512(flip)));
  }
  // A zero, infinite or NaN length (a degenerate blend, an unweighted vertex) keeps the bind
  // normal; so does an unweighted vertex among rigid ones, which has its joint's matrix.
  const __mmask16 counted = kInfluences == 0 ? static_cast<__mmask16>(~unweighted) : static_cast<__mmask16>(0xffff);
  const __mmask16 positive = _mm512_mask_cmp_ps_mask(counted, len2, _mm512_setzero_ps(), _CMP_GT_OQ);
  const __mmask16 usable = _mm512_mask_cmp_ps_mask(positive, len2, _mm512_set1_ps(__builtin_inff()), _CMP_LT_OQ);
  const Soa3 unit = {_mm512_mask_blend_ps(usable, n.x, _mm512_mul_ps(r.x, inv)),
                     _mm512_mask_blend_ps(usable, n.y, _mm512_mul_ps(r.y, inv)),
                     _mm512_mask_blend_ps(usable, n.z, _mm512_mul_ps(r.z, inv))};
  store_soa(unit, out_normals);
}

template <NormalMode kMode>
RIGSCOPE_AVX512 inline void skin_sixteen_counted(int influences, const float* skinning, const uint32_t* joints,
                                                 const float* weights, const float* positions, const float* normals,
                                                 __mmask16 unweighted, float* out_positions, float* out_normals) {
  switch (influences) {
    case 1:
      skin_sixteen<1, kMode>(skinning, joints, weights, positions, normals, unweighted, 0, out_positions, out_normals);
      return;
    case 2:
      skin_sixteen<2, kMode>(skinning, joints, weights, positions, normals, unweighted, 0, out_positions, out_normals);
      return;
    case 3:
      skin_sixteen<3, kMode>(skinning, joints, weights, positions, normals, unweighted, 0, out_positions, out_normals);
      return;
    default:
      skin_sixteen<4, kMode>(skinning, joints, weights, positions, normals, unweighted, 0, out_positions, out_normals);
      return;
  }
}

// Sixteen consecutive vertices of any influence counts: the largest count among them picks the
// loop; sixteen of one influence on one joint take that joint's matrix without blending, and
// their normals skip the cofactor when the joint is similar. normals and out_normals are null
// together.
RIGSCOPE_AVX512 void skin_any_sixteen(const float* skinning, const uint8_t* similar, const uint32_t* joints,
                                      const float* weights, const float* positions, const float* normals,
                                      float* out_positions, float* out_normals) {
  unsigned slots = 0, weighted = 0, positive[4];
  for (int q = 0; q < 4; ++q) {
    positive[q] = _mm512_cmp_ps_mask(_mm512_loadu_ps(weights + 16 * q), _mm512_setzero_ps(), _CMP_GT_OQ);
    slots |= positive[q] | positive[q] >> 4 | positive[q] >> 8 | positive[q] >> 12;
    weighted |= any_of_four(positive[q]) << (4 * q);
  }
  slots &= 0xfu;
  if (slots == 0) {  // all sixteen unweighted
    std::memcpy(out_positions, positions, 48 * sizeof(float));
    if (out_normals) std::memcpy(out_normals, normals, 48 * sizeof(float));
    return;
  }
  const int influences = 32 - __builtin_clz(slots);
  const __mmask16 unweighted = static_cast<__mmask16>(~weighted & 0xffffu);
  // One influence everywhere, on one joint (a rigid part): that joint's matrix for all sixteen,
  // and where it is a similarity, the normals by it instead of its cofactor.
  if (influences == 1) {
    const uint32_t rigid = joints[4 * __builtin_ctz(weighted)];
    const __m512i broadcast = _mm512_set1_epi32(static_cast<int>(rigid));
    __mmask16 other = 0;
    for (int q = 0; q < 4; ++q) {
      other |= _mm512_mask_cmpneq_epi32_mask(static_cast<__mmask16>(positive[q] & 0x1111u),
                                             _mm512_loadu_si512(joints + 16 * q), broadcast);
    }
    if (!other) {
      if (!out_normals) {
        skin_sixteen<0, NormalMode::kNone>(skinning, joints, weights, positions, normals, unweighted, rigid,
                                           out_positions, out_normals);
      } else if (similar && similar[rigid]) {
        skin_sixteen<0, NormalMode::kMatrix>(skinning, joints, weights, positions, normals, unweighted, rigid,
                                             out_positions, out_normals);
      } else {
        skin_sixteen<0, NormalMode::kCofactor>(skinning, joints, weights, positions, normals, unweighted, rigid,
                                               out_positions, out_normals);
      }
      return;
    }
  }
  if (!out_normals) {
    skin_sixteen_counted<NormalMode::kNone>(influences, skinning, joints, weights, positions, normals, unweighted,
                                            out_positions, out_normals);
  } else {
    skin_sixteen_counted<NormalMode::kCofactor>(influences, skinning, joints, weights, positions, normals, unweighted,
                                                out_positions, out_normals);
  }
}

bool detect() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("fma");
}

}  // namespace

bool avx512_skinning_available() {
  static const bool available = detect();
  return available;
}

RIGSCOPE_AVX512 void skin_packed_avx512(const glm::mat4* skinning, const uint8_t* similar, const PackedWeights& weights,
                                        const glm::vec3* positions, const glm::vec3* normals, size_t count,
                                        glm::vec3* out_positions, glm::vec3* out_normals) {
  // The matrices as floats without indexing them: a rig without joints has none (null), and
  // then every vertex is unweighted and no matrix is read (found by fuzz_scene).
  const float* m = reinterpret_cast<const float*>(skinning);
  const uint32_t* j = count ? &weights.joints[0].x : nullptr;
  const float* w = count ? &weights.weights[0].x : nullptr;
  const bool with_normals = normals && out_normals;
  size_t v = 0;
  for (; v + 16 <= count; v += 16) {
    skin_any_sixteen(m, similar, j + 4 * v, w + 4 * v, &positions[v].x, with_normals ? &normals[v].x : nullptr,
                     &out_positions[v].x, with_normals ? &out_normals[v].x : nullptr);
  }
  if (v == count) return;
  const size_t left = count - v;
  alignas(64) uint32_t tail_j[64] = {};
  alignas(64) float tail_w[64] = {};
  float tail_p[48] = {}, tail_n[48] = {}, tail_op[48], tail_on[48];
  std::memcpy(tail_j, j + 4 * v, left * 4 * sizeof(uint32_t));
  std::memcpy(tail_w, w + 4 * v, left * 4 * sizeof(float));
  std::memcpy(tail_p, &positions[v].x, left * sizeof(glm::vec3));
  if (with_normals) std::memcpy(tail_n, &normals[v].x, left * sizeof(glm::vec3));
  skin_any_sixteen(m, similar, tail_j, tail_w, tail_p, with_normals ? tail_n : nullptr, tail_op,
                   with_normals ? tail_on : nullptr);
  std::memcpy(&out_positions[v].x, tail_op, left * sizeof(glm::vec3));
  if (with_normals) std::memcpy(&out_normals[v].x, tail_on, left * sizeof(glm::vec3));
}

#undef RIGSCOPE_AVX512

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

}  // namespace rig::detail

#else

namespace rig::detail {

bool avx512_skinning_available() {
  return false;
}

void skin_packed_avx512(const glm::mat4*, const uint8_t*, const PackedWeights&, const glm::vec3*, const glm::vec3*,
                        size_t, glm::vec3*, glm::vec3*) {}

}  // namespace rig::detail

#endif
