#include "rig/detail/sampling_lanes.h"

#include <cfloat>

#include "rig/key_search.h"
#include "rig/sampler.h"
#include "rig/slerp_series.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif

namespace rig::detail {

namespace {

// A track the lanes can sample: linear with keys to blend, or a single value (or none).
bool lane_track(const Track& track) {
  return track.count <= 1 || track.interpolation == Interpolation::kLinear;
}

// Holds `value` over the whole time line: the factor (t + FLT_MAX) / inf is 0, the blend gives a.
template <int N, class V>
void hold(const V& value, int channel, int lane, LaneGroup* g, float (*a)[4], float (*b)[4]) {
  g->t0[channel][lane] = -FLT_MAX;
  g->t1[channel][lane] = FLT_MAX;
  const float* p = &value.x;
  for (int i = 0; i < N; ++i) a[i][lane] = b[i][lane] = p[i];
}

// Loads the segment of `track` that holds t into the lane; false when t is outside its key range.
template <int N, class V>
bool refill(const Track& track, const float* all_times, const V* all_values, float t, uint32_t* cursor, int channel,
            int lane, LaneGroup* g, float (*a)[4], float (*b)[4]) {
  const int k = linear_segment(track, all_times, t, *cursor);
  if (k < 0) return false;
  *cursor = static_cast<uint32_t>(k);
  const uint32_t i = track.first + static_cast<uint32_t>(k);
  g->t0[channel][lane] = all_times[i];
  g->t1[channel][lane] = all_times[i + 1];
  const float *pa = &all_values[i].x, *pb = &all_values[i + 1].x;
  for (int c = 0; c < N; ++c) a[c][lane] = pa[c], b[c][lane] = pb[c];
  return true;
}

// Lanes (bits) of live joints whose cached segment of `channel` does not hold t.
unsigned stale_lanes(const LaneGroup& g, int channel, float t, unsigned live) {
#if defined(__SSE2__)
  const __m128 tv = _mm_set1_ps(t);
  const __m128 inside =
      _mm_and_ps(_mm_cmpge_ps(tv, _mm_load_ps(g.t0[channel])), _mm_cmplt_ps(tv, _mm_load_ps(g.t1[channel])));
  return ~static_cast<unsigned>(_mm_movemask_ps(inside)) & live;
#else
  unsigned stale = 0;
  for (int l = 0; l < 4; ++l)
    if (!(t >= g.t0[channel][l] && t < g.t1[channel][l])) stale |= 1u << l;
  return stale & live;
#endif
}

glm::quat lane_quat(const float (*q)[4], int l) {
  return glm::quat(q[3][l], q[0][l], q[1][l], q[2][l]);
}

#if defined(__SSE2__)
inline __m128 row(const float* p) {
  return _mm_load_ps(p);
}
inline __m128 lerp(__m128 a, __m128 b, __m128 f) {
  return _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(b, a), f));
}

// Blends the four lanes and writes the live ones (`store`) as T * R * S matrices: the linear
// blend of glm for vectors, the degree-8 slerp series of slerp_series.h for rotations (the exact
// slerp for lanes a radian or more apart), glm::mat3_cast's layout for the rotation.
void blend_and_store(const LaneGroup& g, float time, unsigned store, glm::mat4* out) {
  const __m128 t = _mm_set1_ps(time);
  __m128 f[3];
  for (int c = 0; c < 3; ++c) f[c] = _mm_div_ps(_mm_sub_ps(t, row(g.t0[c])), _mm_sub_ps(row(g.t1[c]), row(g.t0[c])));
  const __m128 tx = lerp(row(g.translation_a[0]), row(g.translation_b[0]), f[0]);
  const __m128 ty = lerp(row(g.translation_a[1]), row(g.translation_b[1]), f[0]);
  const __m128 tz = lerp(row(g.translation_a[2]), row(g.translation_b[2]), f[0]);
  const __m128 sx = lerp(row(g.scale_a[0]), row(g.scale_b[0]), f[2]);
  const __m128 sy = lerp(row(g.scale_a[1]), row(g.scale_b[1]), f[2]);
  const __m128 sz = lerp(row(g.scale_a[2]), row(g.scale_b[2]), f[2]);

  const __m128 ax = row(g.rotation_a[0]), ay = row(g.rotation_a[1]), az = row(g.rotation_a[2]),
               aw = row(g.rotation_a[3]);
  const __m128 bx = row(g.rotation_b[0]), by = row(g.rotation_b[1]), bz = row(g.rotation_b[2]),
               bw = row(g.rotation_b[3]);
  const __m128 fr = f[1];
  const __m128 dot = _mm_add_ps(_mm_add_ps(_mm_mul_ps(ax, bx), _mm_mul_ps(ay, by)),
                                _mm_add_ps(_mm_mul_ps(az, bz), _mm_mul_ps(aw, bw)));
  const __m128 sign = _mm_and_ps(dot, _mm_castsi128_ps(_mm_set1_epi32(static_cast<int>(0x80000000u))));
  const __m128 x = _mm_xor_ps(dot, sign);  // |dot|; b is negated where dot < 0 through wb's sign
  // NaN compares false, so a NaN lane takes the exact slerp, which handles it.
  const unsigned exact = static_cast<unsigned>(_mm_movemask_ps(_mm_cmpnge_ps(x, _mm_set1_ps(slerp_series::kMinDot))));
  const bool long_series = _mm_movemask_ps(_mm_cmplt_ps(x, _mm_set1_ps(slerp_series::kShortSeriesMinDot))) != 0;
  const __m128 one = _mm_set1_ps(1.0f);
  const __m128 xm1 = _mm_sub_ps(x, one), d = _mm_sub_ps(one, fr);
  const __m128 t2 = _mm_mul_ps(fr, fr), d2 = _mm_mul_ps(d, d);
  __m128 bt = one, bd = one;
  for (int i = long_series ? 7 : 3; i >= 0; --i) {
    const __m128 u = _mm_set1_ps(slerp_series::kU[i]), v = _mm_set1_ps(slerp_series::kV[i]);
    bt = _mm_add_ps(one, _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(_mm_mul_ps(u, t2), v), xm1), bt));
    bd = _mm_add_ps(one, _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(_mm_mul_ps(u, d2), v), xm1), bd));
  }
  const __m128 wa = _mm_mul_ps(d, bd), wb = _mm_xor_ps(_mm_mul_ps(fr, bt), sign);
  __m128 qx = _mm_add_ps(_mm_mul_ps(ax, wa), _mm_mul_ps(bx, wb));
  __m128 qy = _mm_add_ps(_mm_mul_ps(ay, wa), _mm_mul_ps(by, wb));
  __m128 qz = _mm_add_ps(_mm_mul_ps(az, wa), _mm_mul_ps(bz, wb));
  __m128 qw = _mm_add_ps(_mm_mul_ps(aw, wa), _mm_mul_ps(bw, wb));

  // Keys are unit (the loaders normalise them) and the series is within 1.3e-7 of the exact
  // weights, so the blend is unit to float rounding without a normalisation.
  if (exact & store) {
    alignas(16) float q[4][4], fs[4];
    _mm_store_ps(q[0], qx), _mm_store_ps(q[1], qy), _mm_store_ps(q[2], qz), _mm_store_ps(q[3], qw);
    _mm_store_ps(fs, fr);
    for (int l = 0; l < 4; ++l) {
      if (!(exact & store & (1u << l))) continue;
      const glm::quat r = slerp_shortest(lane_quat(g.rotation_a, l), lane_quat(g.rotation_b, l), fs[l], nullptr);
      q[0][l] = r.x, q[1][l] = r.y, q[2][l] = r.z, q[3][l] = r.w;
    }
    qx = row(q[0]), qy = row(q[1]), qz = row(q[2]), qw = row(q[3]);
  }
  const __m128 xx = _mm_mul_ps(qx, qx), yy = _mm_mul_ps(qy, qy), zz = _mm_mul_ps(qz, qz);
  const __m128 xy = _mm_mul_ps(qx, qy), xz = _mm_mul_ps(qx, qz), yz = _mm_mul_ps(qy, qz);
  const __m128 wx = _mm_mul_ps(qw, qx), wy = _mm_mul_ps(qw, qy), wz = _mm_mul_ps(qw, qz);
  // Column c, row r of each lane's matrix: m[c][r] = R[c][r] * scale[c], with the rotation's
  // factor 2 folded into the scale.
  const __m128 two = _mm_set1_ps(2.0f);
  const __m128 s2x = _mm_mul_ps(two, sx), s2y = _mm_mul_ps(two, sy), s2z = _mm_mul_ps(two, sz);
  __m128 c00 = _mm_sub_ps(sx, _mm_mul_ps(_mm_add_ps(yy, zz), s2x));
  __m128 c01 = _mm_mul_ps(_mm_add_ps(xy, wz), s2x);
  __m128 c02 = _mm_mul_ps(_mm_sub_ps(xz, wy), s2x);
  __m128 c10 = _mm_mul_ps(_mm_sub_ps(xy, wz), s2y);
  __m128 c11 = _mm_sub_ps(sy, _mm_mul_ps(_mm_add_ps(xx, zz), s2y));
  __m128 c12 = _mm_mul_ps(_mm_add_ps(yz, wx), s2y);
  __m128 c20 = _mm_mul_ps(_mm_add_ps(xz, wy), s2z);
  __m128 c21 = _mm_mul_ps(_mm_sub_ps(yz, wx), s2z);
  __m128 c22 = _mm_sub_ps(sz, _mm_mul_ps(_mm_add_ps(xx, yy), s2z));
  __m128 z0 = _mm_setzero_ps(), z1 = z0, z2 = z0;
  __m128 px = tx, py = ty, pz = tz, pw = one;
  _MM_TRANSPOSE4_PS(c00, c01, c02, z0);  // now c00 is lane 0's column 0, c01 lane 1's, ...
  _MM_TRANSPOSE4_PS(c10, c11, c12, z1);
  _MM_TRANSPOSE4_PS(c20, c21, c22, z2);
  _MM_TRANSPOSE4_PS(px, py, pz, pw);
  const __m128 col0[4] = {c00, c01, c02, z0}, col1[4] = {c10, c11, c12, z1}, col2[4] = {c20, c21, c22, z2},
               col3[4] = {px, py, pz, pw};
  for (int l = 0; l < 4; ++l) {
    if (!(store & (1u << l))) continue;
    glm::mat4& m = out[g.joint[l]];
    _mm_storeu_ps(&m[0][0], col0[l]);
    _mm_storeu_ps(&m[1][0], col1[l]);
    _mm_storeu_ps(&m[2][0], col2[l]);
    _mm_storeu_ps(&m[3][0], col3[l]);
  }
}
#else
void blend_and_store(const LaneGroup& g, float time, unsigned store, glm::mat4* out) {
  for (int l = 0; l < 4; ++l) {
    if (!(store & (1u << l))) continue;
    float f[3];
    for (int c = 0; c < 3; ++c) f[c] = (time - g.t0[c][l]) / (g.t1[c][l] - g.t0[c][l]);
    Transform tr;
    for (int c = 0; c < 3; ++c) {
      tr.translation[c] = g.translation_a[c][l] + (g.translation_b[c][l] - g.translation_a[c][l]) * f[0];
      tr.scale[c] = g.scale_a[c][l] + (g.scale_b[c][l] - g.scale_a[c][l]) * f[2];
    }
    tr.rotation = slerp_shortest(lane_quat(g.rotation_a, l), lane_quat(g.rotation_b, l), f[1], nullptr);
    out[g.joint[l]] = to_matrix(tr);
  }
}
#endif

}  // namespace

void SamplingLanes::reset(const Clip& clip, const Transform* rest) {
  groups.clear();
  other_joints.clear();
  int lane = 4;
  for (int j = 0; j < static_cast<int>(clip.joints.size()); ++j) {
    const JointChannels& ch = clip.joints[j];
    if (!ch.animated()) continue;
    if (!lane_track(ch.translation) || !lane_track(ch.rotation) || !lane_track(ch.scale)) {
      other_joints.push_back(j);
      continue;
    }
    if (lane == 4) {
      groups.emplace_back();
      LaneGroup& fresh = groups.back();
      for (int c = 0; c < 3; ++c)
        for (int l = 0; l < 4; ++l) fresh.t0[c][l] = fresh.t1[c][l] = 0.0f;  // empty: every lane refills
      lane = 0;
    }
    LaneGroup& g = groups.back();
    g.joint[lane] = j;
    // Channels without keys to blend hold their one value (or the rest component) for good.
    if (ch.translation.count <= 1)
      hold<3>(ch.translation.count ? clip.translation_values[ch.translation.first] : rest[j].translation, 0, lane, &g,
              g.translation_a, g.translation_b);
    if (ch.rotation.count <= 1)
      hold<4>(ch.rotation.count ? clip.rotation_values[ch.rotation.first] : rest[j].rotation, 1, lane, &g, g.rotation_a,
              g.rotation_b);
    if (ch.scale.count <= 1)
      hold<3>(ch.scale.count ? clip.scale_values[ch.scale.first] : rest[j].scale, 2, lane, &g, g.scale_a, g.scale_b);
    ++lane;
  }
  // The unused lanes of the last group blend zeros and are never stored.
  if (!groups.empty()) {
    LaneGroup& last = groups.back();
    for (int l = lane; l < 4; ++l) {
      for (int c = 0; c < 3; ++c) last.t0[c][l] = -FLT_MAX, last.t1[c][l] = FLT_MAX;
      for (int c = 0; c < 4; ++c) last.rotation_a[c][l] = last.rotation_b[c][l] = c == 3 ? 1.0f : 0.0f;
      for (int c = 0; c < 3; ++c) {
        last.translation_a[c][l] = last.translation_b[c][l] = 0.0f;
        last.scale_a[c][l] = last.scale_b[c][l] = 1.0f;
      }
    }
  }
}

unsigned sample_lane_group(const Clip& clip, float t, LaneGroup* g, uint32_t* cursor_translation,
                           uint32_t* cursor_rotation, uint32_t* cursor_scale, glm::mat4* out) {
  unsigned live = 0;
  for (int l = 0; l < 4; ++l)
    if (g->joint[l] >= 0) live |= 1u << l;
  unsigned general = 0;
  for (int c = 0; c < 3; ++c) {
    for (unsigned stale = stale_lanes(*g, c, t, live); stale != 0; stale &= stale - 1) {
      const int l = __builtin_ctz(stale);
      const int j = g->joint[l];
      const JointChannels& ch = clip.joints[j];
      bool ok;
      if (c == 0) {
        ok = refill<3>(ch.translation, clip.translation_times_s.data(), clip.translation_values.data(), t,
                       &cursor_translation[j], 0, l, g, g->translation_a, g->translation_b);
      } else if (c == 1) {
        ok = refill<4>(ch.rotation, clip.rotation_times_s.data(), clip.rotation_values.data(), t, &cursor_rotation[j],
                       1, l, g, g->rotation_a, g->rotation_b);
      } else {
        ok = refill<3>(ch.scale, clip.scale_times_s.data(), clip.scale_values.data(), t, &cursor_scale[j], 2, l, g,
                       g->scale_a, g->scale_b);
      }
      if (!ok) general |= 1u << l;
    }
  }
  blend_and_store(*g, t, live & ~general, out);
  return general;
}

}  // namespace rig::detail
