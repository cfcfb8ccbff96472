#include "rig/detail/sampling_lanes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "rig/key_search.h"
#include "rig/sampler.h"
#include "rig/slerp_series.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif

namespace rig::detail {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// A track the lanes can sample: linear or step with keys to blend, or a single value (or none).
bool lane_track(const Track& track) {
  return track.count <= 1 || track.interpolation != Interpolation::kCubicSpline;
}

// Caches one segment of a channel in a lane: valid over [lo, hi), blending a and b by
// (t - t0) / dt.
template <int N, class V>
void set_segment(int channel, int lane, float lo, float hi, float t0, float dt, const V& va, const V& vb, LaneGroup* g,
                 float (*a)[4], float (*b)[4]) {
  g->lo[channel][lane] = lo;
  g->hi[channel][lane] = hi;
  g->t0[channel][lane] = t0;
  g->dt[channel][lane] = dt;
  const float *pa = &va.x, *pb = &vb.x;
  for (int i = 0; i < N; ++i) a[i][lane] = pa[i], b[i][lane] = pb[i];
}

// Holds `value` over the whole time line: the factor (t - 0) / inf is 0, the blend gives a.
template <int N, class V>
void hold(const V& value, int channel, int lane, LaneGroup* g, float (*a)[4], float (*b)[4]) {
  set_segment<N>(channel, lane, -kInf, kInf, 0.0f, kInf, value, value, g, a, b);
}

// A segment of one track: valid over [lo, hi), blending keys ka and kb (within the track) by
// (t - t0) / dt.
struct Segment {
  float lo, hi, t0, dt;
  int32_t ka, kb;
};

// The segment of a linear or step track (two keys or more at the times of `tl`) that holds the
// lookup time u, whose last key at or before u is k (KeyTimelines::locate), with the general
// sampler's cases: between keys, at the last key (the last segment's end), and before the first
// or after the last key by the channel's extrapolation (kRepeat has wrapped u already; a repeat
// over keys at one time holds, as in the general sampler).
inline Segment segment_of(const KeyTimeline& tl, int32_t k, float u, Extrapolation pre, Extrapolation post, bool step) {
  const float* times = tl.times_s;
  const int32_t n = static_cast<int32_t>(tl.count);
  if (k >= 0 && k + 1 < n) {  // times[k] <= u < times[k + 1]: inside the keys
    if (step) return {times[k], times[k + 1], 0.0f, kInf, k, k};
    return {times[k], times[k + 1], times[k], times[k + 1] - times[k], k, k + 1};
  }
  const float first = times[0], last = times[n - 1];
  if (k < 0) {  // before the first key
    const float dt = times[1] - first;
    if (pre == Extrapolation::kLinear && !step && dt > 0.0f) return {-kInf, first, first, dt, 0, 1};
    return {-kInf, first, 0.0f, kInf, 0, 0};
  }
  // At or after the last key. At it exactly the general sampler blends the last segment by 1;
  // keys at one time (dt 0) give the last key, as holding it does.
  const float after = std::nextafter(last, kInf);
  const float dt = last - times[n - 2];
  const float lo = u == last ? last : after, hi = u == last ? after : kInf;
  if (!step && dt > 0.0f && (u == last || post == Extrapolation::kLinear))
    return {lo, hi, times[n - 2], dt, n - 2, n - 1};
  return {lo, hi, 0.0f, kInf, n - 1, n - 1};
}

// Caches `seg` of the track whose first value is `v` in one lane; key k's value is v[k * step]
// (step 0 for a constant track, Track::value_index).
template <int N, class V>
void refill(const V* v, uint32_t step, const Segment& seg, int channel, int lane, LaneGroup* g, float (*a)[4],
            float (*b)[4]) {
  set_segment<N>(channel, lane, seg.lo, seg.hi, seg.t0, seg.dt, v[static_cast<uint32_t>(seg.ka) * step],
                 v[static_cast<uint32_t>(seg.kb) * step], g, a, b);
}

// Caches `seg` in the lanes of LaneGroup::shared_lanes, whose tracks share its timeline and
// cases, each from its own keys in `values`.
template <int N, class V>
void refill_shared(const V* values, const Segment& seg, int channel, LaneGroup* g, float (*a)[4], float (*b)[4]) {
  const unsigned lanes = g->shared_lanes[channel];
#if defined(__SSE2__)
  if (lanes == 0xFu) {
    _mm_store_ps(g->lo[channel], _mm_set1_ps(seg.lo));
    _mm_store_ps(g->hi[channel], _mm_set1_ps(seg.hi));
    _mm_store_ps(g->t0[channel], _mm_set1_ps(seg.t0));
    _mm_store_ps(g->dt[channel], _mm_set1_ps(seg.dt));
  } else
#endif
  {
    for (int l = 0; l < 4; ++l) {
      if (!((lanes >> l) & 1u)) continue;
      g->lo[channel][l] = seg.lo, g->hi[channel][l] = seg.hi;
      g->t0[channel][l] = seg.t0, g->dt[channel][l] = seg.dt;
    }
  }
  for (int l = 0; l < 4; ++l) {
    if (!((g->shared_lanes[channel] >> l) & 1u)) continue;
    const V* v = values + g->value_first[channel][l];
    const uint32_t step = g->value_step[channel][l];
    const float *pa = &v[static_cast<uint32_t>(seg.ka) * step].x, *pb = &v[static_cast<uint32_t>(seg.kb) * step].x;
    for (int i = 0; i < N; ++i) a[i][l] = pa[i], b[i][l] = pb[i];
  }
}

// Lanes (bits) of live joints whose cached segment of `channel` does not hold their time tc.
unsigned stale_lanes(const LaneGroup& g, int channel, const float* tc, unsigned live) {
#if defined(__SSE2__)
  const __m128 tv = _mm_load_ps(tc);
  const __m128 inside =
      _mm_and_ps(_mm_cmpge_ps(tv, _mm_load_ps(g.lo[channel])), _mm_cmplt_ps(tv, _mm_load_ps(g.hi[channel])));
  return ~static_cast<unsigned>(_mm_movemask_ps(inside)) & live;
#else
  unsigned stale = 0;
  for (int l = 0; l < 4; ++l)
    if (!(tc[l] >= g.lo[channel][l] && tc[l] < g.hi[channel][l])) stale |= 1u << l;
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

// Blends the four lanes at their channel times tc and writes the live ones (`store`) as T * R * S
// matrices: the linear blend of glm for vectors, the degree-8 slerp series of slerp_series.h for
// rotations (the exact slerp for lanes a radian or more apart and for factors outside [0, 1],
// linear extrapolation), glm::mat3_cast's layout for the rotation.
void blend_and_store(const LaneGroup& g, const float (*tc)[4], unsigned store, glm::mat4* out) {
  __m128 f[3];
  for (int c = 0; c < 3; ++c) f[c] = _mm_div_ps(_mm_sub_ps(row(tc[c]), row(g.t0[c])), row(g.dt[c]));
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
  const __m128 outside_unit = _mm_or_ps(_mm_cmpnge_ps(fr, _mm_setzero_ps()), _mm_cmpnle_ps(fr, _mm_set1_ps(1.0f)));
  const unsigned exact = static_cast<unsigned>(
      _mm_movemask_ps(_mm_or_ps(_mm_cmpnge_ps(x, _mm_set1_ps(slerp_series::kMinDot)), outside_unit)));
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
void blend_and_store(const LaneGroup& g, const float (*tc)[4], unsigned store, glm::mat4* out) {
  for (int l = 0; l < 4; ++l) {
    if (!(store & (1u << l))) continue;
    float f[3];
    for (int c = 0; c < 3; ++c) f[c] = (tc[c][l] - g.t0[c][l]) / g.dt[c][l];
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
  timelines.reset(clip);
  // The lane joints in the order of their tracks' timelines and cases, so that joints keyed at the
  // same times share groups and refill four lanes from one lookup; joint order within equals.
  std::vector<int32_t> lane_joints;
  for (int j = 0; j < static_cast<int>(clip.joints.size()); ++j) {
    const JointChannels& ch = clip.joints[j];
    if (!ch.animated()) continue;
    if (!lane_track(ch.translation) || !lane_track(ch.rotation) || !lane_track(ch.scale)) {
      other_joints.push_back(j);
    } else {
      lane_joints.push_back(j);
    }
  }
  auto signature = [&](int32_t j) {
    const JointChannels& ch = clip.joints[static_cast<size_t>(j)];
    const auto& map = timelines.track_timeline;
    return std::make_tuple(map[0][static_cast<size_t>(j)], map[1][static_cast<size_t>(j)],
                           map[2][static_cast<size_t>(j)], ch.translation.interpolation, ch.rotation.interpolation,
                           ch.scale.interpolation, ch.pre, ch.post);
  };
  std::stable_sort(lane_joints.begin(), lane_joints.end(),
                   [&](int32_t x, int32_t y) { return signature(x) < signature(y); });
  int lane = 4;
  for (int32_t j : lane_joints) {
    const JointChannels& ch = clip.joints[static_cast<size_t>(j)];
    if (lane == 4) {
      groups.emplace_back();
      LaneGroup& fresh = groups.back();
      for (int c = 0; c < 3; ++c)
        for (int l = 0; l < 4; ++l) {
          fresh.lo[c][l] = fresh.hi[c][l] = fresh.t0[c][l] = 0.0f;  // empty: every lane refills
          fresh.dt[c][l] = kInf;
          fresh.timeline[c][l] = -1;
          fresh.value_first[c][l] = 0;
          fresh.value_step[c][l] = 1;
        }
      lane = 0;
    }
    LaneGroup& g = groups.back();
    g.joint[lane] = j;
    for (int c = 0; c < 3; ++c) {
      const Track& track = ch.track(static_cast<Channel>(c));
      g.timeline[c][lane] = timelines.track_timeline[c][static_cast<size_t>(j)];
      g.value_first[c][lane] = track.values_first;
      g.value_step[c][lane] = track.constant ? 0u : 1u;
      if (track.interpolation == Interpolation::kStep) g.step_lanes[c] |= 1u << lane;
    }
    g.pre[lane] = ch.pre;
    g.post[lane] = ch.post;
    if (ch.pre == Extrapolation::kRepeat || ch.post == Extrapolation::kRepeat) g.repeat_lanes |= 1u << lane;
    // Channels without keys to blend hold their one value (or the rest component) for good.
    if (ch.translation.count <= 1)
      hold<3>(ch.translation.count ? clip.translation_values[ch.translation.value_index(0)] : rest[j].translation, 0,
              lane, &g, g.translation_a, g.translation_b);
    if (ch.rotation.count <= 1)
      hold<4>(ch.rotation.count ? clip.rotation_values[ch.rotation.value_index(0)] : rest[j].rotation, 1, lane, &g,
              g.rotation_a, g.rotation_b);
    if (ch.scale.count <= 1)
      hold<3>(ch.scale.count ? clip.scale_values[ch.scale.value_index(0)] : rest[j].scale, 2, lane, &g, g.scale_a,
              g.scale_b);
    ++lane;
  }
  // A channel whose keyed lanes have one timeline, one interpolation and the same extrapolation
  // finds one segment for all of them (a repeat wraps their time alike); its other lanes hold
  // one value for good and are never refilled.
  for (LaneGroup& g : groups)
    for (int c = 0; c < 3; ++c) {
      int first = -1;
      bool shared = true;
      g.shared_lanes[c] = 0;
      for (int l = 0; l < 4; ++l) {
        if (g.timeline[c][l] < 0) continue;
        g.shared_lanes[c] |= 1u << l;
        if (first < 0) first = l;
        shared = shared && g.timeline[c][l] == g.timeline[c][first] && g.pre[l] == g.pre[first] &&
                 g.post[l] == g.post[first];
      }
      const unsigned step = g.step_lanes[c] & g.shared_lanes[c];
      shared = shared && first >= 0 && (step == 0 || step == g.shared_lanes[c]);
      g.shared_timeline[c] = shared ? g.timeline[c][first] : -1;
      if (!shared) g.shared_lanes[c] = 0;
    }
  // The unused lanes of the last group blend the identity and are never stored.
  if (!groups.empty()) {
    LaneGroup& last = groups.back();
    for (int l = lane; l < 4; ++l) {
      hold<3>(glm::vec3(0.0f), 0, l, &last, last.translation_a, last.translation_b);
      hold<4>(glm::quat(1.0f, 0.0f, 0.0f, 0.0f), 1, l, &last, last.rotation_a, last.rotation_b);
      hold<3>(glm::vec3(1.0f), 2, l, &last, last.scale_a, last.scale_b);
    }
  }
}

void prefetch_lane_group(const Clip& clip, KeyTimelines* timelines, float t, const LaneGroup& g) {
  if (g.repeat_lanes != 0) return;  // their lookup times differ per lane and track
  alignas(16) const float tc[4] = {t, t, t, t};
  for (int c = 0; c < 3; ++c) {
    const int32_t id = g.shared_timeline[c];
    if (id < 0 || stale_lanes(g, c, tc, g.shared_lanes[c]) == 0) continue;
    const uint32_t k = static_cast<uint32_t>(std::max(timelines->locate(id, t), 0));
    const char* values = c == 0   ? reinterpret_cast<const char*>(clip.translation_values.data())
                         : c == 1 ? reinterpret_cast<const char*>(clip.rotation_values.data())
                                  : reinterpret_cast<const char*>(clip.scale_values.data());
    const size_t size = c == 1 ? sizeof(glm::quat) : sizeof(glm::vec3);
    for (unsigned lanes = g.shared_lanes[c]; lanes != 0; lanes &= lanes - 1) {
      const int l = __builtin_ctz(lanes);
      const char* key = values + (g.value_first[c][l] + k * g.value_step[c][l]) * size;
      __builtin_prefetch(key);
      __builtin_prefetch(key + 2 * size - 1);  // the key after, when it starts the next line
    }
  }
}

bool sample_lane_group(const Clip& clip, KeyTimelines* timelines, float t, LaneGroup* g, glm::mat4* out) {
  bool refilled = false;
  unsigned live = 0;
  for (int l = 0; l < 4; ++l)
    if (g->joint[l] >= 0) live |= 1u << l;
  // Each channel's lookup time per lane: t, except where kRepeat wraps it into the track's keys.
  alignas(16) float tc[3][4];
  for (int c = 0; c < 3; ++c)
    for (int l = 0; l < 4; ++l) tc[c][l] = t;
  for (unsigned wrap = g->repeat_lanes; wrap != 0; wrap &= wrap - 1) {
    const int l = __builtin_ctz(wrap);
    for (int c = 0; c < 3; ++c) {
      const int32_t id = g->timeline[c][l];
      if (id < 0) continue;
      const KeyTimeline& tl = timelines->timelines[static_cast<size_t>(id)];
      const float first = tl.times_s[0], last = tl.times_s[tl.count - 1];
      if ((t < first || t > last) && (t < first ? g->pre[l] : g->post[l]) == Extrapolation::kRepeat &&
          last - first > 0.0f)
        tc[c][l] = wrap_into_keys(t, first, last - first);
    }
  }
  for (int c = 0; c < 3; ++c) {
    unsigned stale = stale_lanes(*g, c, tc[c], live);
    if (stale == 0) continue;
    refilled = true;
    if (g->shared_timeline[c] >= 0 && stale == g->shared_lanes[c]) {
      const int32_t id = g->shared_timeline[c];
      const int l = __builtin_ctz(stale);
      const float u = tc[c][l];
      const KeyTimeline& tl = timelines->timelines[static_cast<size_t>(id)];
      const Segment seg =
          segment_of(tl, timelines->locate(id, u), u, g->pre[l], g->post[l], ((g->step_lanes[c] >> l) & 1u) != 0);
      if (c == 0) {
        refill_shared<3>(clip.translation_values.data(), seg, 0, g, g->translation_a, g->translation_b);
      } else if (c == 1) {
        refill_shared<4>(clip.rotation_values.data(), seg, 1, g, g->rotation_a, g->rotation_b);
      } else {
        refill_shared<3>(clip.scale_values.data(), seg, 2, g, g->scale_a, g->scale_b);
      }
      continue;
    }
    for (; stale != 0; stale &= stale - 1) {
      const int l = __builtin_ctz(stale);
      const int32_t id = g->timeline[c][l];
      if (id < 0) continue;  // held for good: stale only for a time that is not finite
      const float u = tc[c][l];
      const KeyTimeline& tl = timelines->timelines[static_cast<size_t>(id)];
      const Segment seg =
          segment_of(tl, timelines->locate(id, u), u, g->pre[l], g->post[l], ((g->step_lanes[c] >> l) & 1u) != 0);
      const uint32_t first = g->value_first[c][l], step = g->value_step[c][l];
      if (c == 0) {
        refill<3>(clip.translation_values.data() + first, step, seg, 0, l, g, g->translation_a, g->translation_b);
      } else if (c == 1) {
        refill<4>(clip.rotation_values.data() + first, step, seg, 1, l, g, g->rotation_a, g->rotation_b);
      } else {
        refill<3>(clip.scale_values.data() + first, step, seg, 2, l, g, g->scale_a, g->scale_b);
      }
    }
  }
  blend_and_store(*g, tc, live, out);
  return refilled;
}

}  // namespace rig::detail
