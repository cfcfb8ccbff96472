#include "rig/sampler.h"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <xmmintrin.h>
#include <emmintrin.h>
#endif

namespace rig {

float clip_time(const Clip& clip, float time_s, bool loop) {
  const float d = clip.duration_s;
  if (!std::isfinite(time_s) || !std::isfinite(d) || d <= 0.0f) return 0.0f;
  if (loop) {
    float t = std::fmod(time_s, d);
    if (t < 0.0f) t += d;
    return t >= d ? 0.0f : t;
  }
  return std::clamp(time_s, 0.0f, d);
}

void SamplingCursor::reset(const Clip& clip) {
  translation.assign(clip.joints.size(), 0);
  rotation.assign(clip.joints.size(), 0);
  scale.assign(clip.joints.size(), 0);
}

const char* to_string(SampleMethod m) {
  switch (m) {
    case SampleMethod::kRest: return "rest";
    case SampleMethod::kSingleKey: return "single key";
    case SampleMethod::kHoldFirst: return "hold first";
    case SampleMethod::kHoldLast: return "hold last";
    case SampleMethod::kExtrapolate: return "extrapolate";
    case SampleMethod::kStep: return "step";
    case SampleMethod::kLinear: return "linear";
    case SampleMethod::kSlerp: return "slerp";
    case SampleMethod::kCubicSpline: return "cubic spline";
  }
  return "?";
}

glm::quat slerp_shortest(const glm::quat& a, const glm::quat& b_in, float t, bool* negated) {
  glm::quat b = b_in;
  float d = glm::dot(a, b);
  const bool neg = d < 0.0f;
  if (neg) {
    b = -b;
    d = -d;
  }
  if (negated) *negated = neg;
  glm::quat r;
  if (d > 0.9995f) {
    r = a * (1.0f - t) + b * t;
  } else {
    const float theta = std::acos(std::min(d, 1.0f));
    const float s = std::sin(theta);
    r = a * (std::sin((1.0f - t) * theta) / s) + b * (std::sin(t * theta) / s);
  }
  const float len = glm::length(r);
  return (std::isfinite(len) && len > 0.0f) ? r / len : a;
}

namespace {

glm::vec4 as_vec4(const glm::vec3& v) { return glm::vec4(v, 0.0f); }
glm::vec4 as_vec4(const glm::quat& q) { return glm::vec4(q.x, q.y, q.z, q.w); }

// Slerp without trigonometry for keys less than 1 radian apart and t in [0,1]: the weights
// sin((1-t)θ)/sin θ and sin(tθ)/sin θ as polynomials in x = cos θ (D. Eberly, "A Fast and
// Accurate Algorithm for Computing SLERP", 2011, degree 8). Within 1e-6 of the exact weights up
// to θ = 1 (tested), about the float rounding of the exact formula; wider arcs use the exact one.
// Up to θ = 0.35 (keys up to 40 degrees apart, nearly every real clip) the first four terms
// already reach float rounding (1.3e-7, measured), so the series stops there.
constexpr float kFastSlerpMinDot = 0.5403023f;  // cos(1 rad)
constexpr float kShortSeriesMinDot = 0.9393727f;  // cos(0.35 rad)

glm::quat slerp_fast(const glm::quat& a, const glm::quat& b_in, float t, bool* negated) {
  float x = glm::dot(a, b_in);
  const bool neg = x < 0.0f;
  const glm::quat b = neg ? -b_in : b_in;
  if (negated) *negated = neg;
  x = neg ? -x : x;
  if (x < kFastSlerpMinDot || !(t >= 0.0f && t <= 1.0f)) return slerp_shortest(a, b_in, t, nullptr);
  static constexpr float kMu = 1.85298109240830f;
  static constexpr float kU[8] = {1.0f / 3, 1.0f / 10, 1.0f / 21, 1.0f / 36, 1.0f / 55, 1.0f / 78, 1.0f / 105,
                                  kMu / 136};
  static constexpr float kV[8] = {1.0f / 3, 2.0f / 5, 3.0f / 7, 4.0f / 9, 5.0f / 11, 6.0f / 13, 7.0f / 15,
                                  kMu * 8 / 17};
  const float xm1 = x - 1.0f, d = 1.0f - t, t2 = t * t, d2 = d * d;
  float bt = 1.0f, bd = 1.0f;
  for (int i = x >= kShortSeriesMinDot ? 3 : 7; i >= 0; --i) {
    bt = 1.0f + (kU[i] * t2 - kV[i]) * xm1 * bt;
    bd = 1.0f + (kU[i] * d2 - kV[i]) * xm1 * bd;
  }
  const glm::quat r = a * (d * bd) + b * (t * bt);
  const float len2 = glm::dot(r, r);
  return len2 > 0.0f ? r * (1.0f / std::sqrt(len2)) : a;
}

// Value-type policy: linear blend for vectors, shortest-arc slerp for quaternions.
glm::vec3 blend(const glm::vec3& a, const glm::vec3& b, float t, bool*) { return a + (b - a) * t; }
glm::quat blend(const glm::quat& a, const glm::quat& b, float t, bool* negated) {
  return slerp_fast(a, b, t, negated);
}
glm::vec3 finish(const glm::vec3& v) { return v; }
glm::quat finish(const glm::quat& q) {
  const float len = glm::length(q);
  return (std::isfinite(len) && len > 0.0f) ? q / len : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}
SampleMethod blend_method(const glm::vec3&) { return SampleMethod::kLinear; }
SampleMethod blend_method(const glm::quat&) { return SampleMethod::kSlerp; }

// Finds k with times[k] <= t < times[k+1] (0 <= k <= n-2) for times[0] <= t <= times[n-1];
// t at the last key gives k = n-2. `hint` is the segment of the previous sample.
uint32_t find_segment(const float* times, uint32_t n, float t, uint32_t hint) {
  if (hint + 1 < n && times[hint] <= t) {
    // Forward playback moves at most a few keys per frame.
    for (int step = 0; step < 4 && hint + 1 < n; ++step, ++hint) {
      if (t < times[hint + 1]) return hint;
    }
  }
  const float* it = std::upper_bound(times, times + n, t);
  uint32_t k = static_cast<uint32_t>(it - times);
  k = k == 0 ? 0 : k - 1;
  return std::min(k, n - 2);
}

// glTF 2.0 spec, Appendix C (cubic spline interpolation): Hermite basis with tangents scaled by
// the key interval.
template <class T>
T hermite(const T& p0, const T& m0, const T& p1, const T& m1, float s) {
  const float s2 = s * s, s3 = s2 * s;
  return p0 * (2.0f * s3 - 3.0f * s2 + 1.0f) + m0 * (s3 - 2.0f * s2 + s) + p1 * (-2.0f * s3 + 3.0f * s2) +
         m1 * (s3 - s2);
}

template <class T>
struct Keys {
  const float* times;
  const T* values;
  const T* in_tangents;   // null unless cubic spline
  const T* out_tangents;
};

template <class T>
T sample_track(const Track& track, const Keys<T>& keys, Extrapolation pre, Extrapolation post, const T& rest,
               float t, uint32_t* cursor, ChannelProbe* probe) {
  const uint32_t n = track.count;
  if (n == 0) {
    if (probe) {
      probe->method = SampleMethod::kRest;
      probe->sample_time_s = t;
      probe->result = as_vec4(rest);
    }
    return rest;
  }
  const float* times = keys.times + track.first;
  const T* values = keys.values + track.first;
  if (n == 1) {
    if (probe) {
      probe->method = SampleMethod::kSingleKey;
      probe->key_before = probe->key_after = 0;
      probe->time_before_s = probe->time_after_s = times[0];
      probe->value_before = probe->value_after = probe->result = as_vec4(values[0]);
      probe->sample_time_s = t;
    }
    return values[0];
  }
  const float first = times[0], last = times[n - 1];
  const float span = last - first;
  bool extrapolate = false;
  SampleMethod hold = SampleMethod::kLinear;
  if (t < first || t > last) {
    const Extrapolation mode = t < first ? pre : post;
    if (mode == Extrapolation::kRepeat && span > 0.0f) {
      float u = std::fmod(t - first, span);
      if (u < 0.0f) u += span;
      t = first + u;
    } else if (mode == Extrapolation::kLinear && track.interpolation != Interpolation::kStep) {
      extrapolate = true;
    } else {
      hold = t < first ? SampleMethod::kHoldFirst : SampleMethod::kHoldLast;
    }
  }

  uint32_t k;
  if (hold != SampleMethod::kLinear || extrapolate) {
    k = t < first ? 0 : n - 2;
  } else {
    k = find_segment(times, n, t, *cursor);
  }
  *cursor = k;
  const float t0 = times[k], t1 = times[k + 1];
  const float dt = t1 - t0;
  const float raw = dt > 0.0f ? (t - t0) / dt : (t >= t1 ? 1.0f : 0.0f);

  T value;
  float factor;
  bool negated = false;
  SampleMethod method;
  if (hold == SampleMethod::kHoldFirst) {
    value = values[0];
    factor = 0.0f;
    method = hold;
  } else if (hold == SampleMethod::kHoldLast) {
    value = values[n - 1];
    factor = 1.0f;
    method = hold;
  } else if (extrapolate) {
    factor = raw;
    value = blend(values[k], values[k + 1], factor, &negated);
    method = SampleMethod::kExtrapolate;
  } else if (track.interpolation == Interpolation::kStep) {
    factor = raw >= 1.0f ? 1.0f : 0.0f;
    value = factor >= 1.0f ? values[k + 1] : values[k];
    method = SampleMethod::kStep;
  } else if (track.interpolation == Interpolation::kCubicSpline && keys.in_tangents && keys.out_tangents) {
    factor = std::clamp(raw, 0.0f, 1.0f);
    const T m0 = keys.out_tangents[track.first + k] * dt;
    const T m1 = keys.in_tangents[track.first + k + 1] * dt;
    value = finish(hermite(values[k], m0, values[k + 1], m1, factor));
    method = SampleMethod::kCubicSpline;
  } else {
    factor = std::clamp(raw, 0.0f, 1.0f);
    value = blend(values[k], values[k + 1], factor, &negated);  // slerp results are already unit
    method = blend_method(value);
  }
  if (probe) {
    probe->method = method;
    probe->key_before = static_cast<int>(k);
    probe->key_after = static_cast<int>(k + 1);
    probe->time_before_s = t0;
    probe->time_after_s = t1;
    probe->sample_time_s = t;
    probe->value_before = as_vec4(values[k]);
    probe->value_after = as_vec4(values[k + 1]);
    probe->factor_raw = raw;
    probe->factor = factor;
    probe->negated = negated;
    probe->result = as_vec4(value);
  }
  return value;
}

template <class T>
Keys<T> keys_of(const std::vector<float>& times, const std::vector<T>& values, const std::vector<T>& in,
                const std::vector<T>& out) {
  const bool tangents = !in.empty() && in.size() == values.size() && out.size() == values.size();
  return {times.data(), values.data(), tangents ? in.data() : nullptr, tangents ? out.data() : nullptr};
}

Transform sample_joint(const Clip& clip, const Skeleton& skeleton, int j, float t, uint32_t* ct, uint32_t* cr,
                       uint32_t* cs, JointProbe* probe) {
  const JointChannels& ch = clip.joints[j];
  const Transform& rest = skeleton.rest_trs[j];
  Transform out;
  out.translation = sample_track(
      ch.translation,
      keys_of(clip.translation_times_s, clip.translation_values, clip.translation_in_tangents,
              clip.translation_out_tangents),
      ch.pre, ch.post, rest.translation, t, ct, probe ? &probe->translation : nullptr);
  out.rotation = sample_track(
      ch.rotation,
      keys_of(clip.rotation_times_s, clip.rotation_values, clip.rotation_in_tangents, clip.rotation_out_tangents),
      ch.pre, ch.post, rest.rotation, t, cr, probe ? &probe->rotation : nullptr);
  out.scale = sample_track(
      ch.scale, keys_of(clip.scale_times_s, clip.scale_values, clip.scale_in_tangents, clip.scale_out_tangents),
      ch.pre, ch.post, rest.scale, t, cs, probe ? &probe->scale : nullptr);
  return out;
}

// The segment of a linear track that holds t strictly inside its key range, or -1 (fewer than two
// keys, another interpolation, or t outside [first key, last key)): the cursor's segment or one
// of the next few during forward playback, a binary search after any other jump. These tracks
// then skip the probe and extrapolation machinery of sample_track and give exactly its values.
inline int linear_segment(const Track& track, const float* all_times, float t, uint32_t cursor) {
  if (track.interpolation != Interpolation::kLinear || track.count < 2) return -1;
  const float* times = all_times + track.first;
  const uint32_t n = track.count;
  if (!(t >= times[0] && t < times[n - 1])) return -1;
  uint32_t k = cursor;
  if (k + 1 < n && times[k] <= t) {
    for (int step = 0; step < 4; ++step, ++k)
      if (t < times[k + 1]) return static_cast<int>(k);
  }
  return static_cast<int>(find_segment(times, n, t, UINT32_MAX - 1));
}

template <class T>
inline bool sample_linear_fast(const Track& track, const float* all_times, const T* all_values, float t,
                               uint32_t* cursor, T* out) {
  const int k = linear_segment(track, all_times, t, *cursor);
  if (k < 0) return false;
  const float* times = all_times + track.first;
  const float raw = (t - times[k]) / (times[k + 1] - times[k]);
  const T* values = all_values + track.first;
  *out = blend(values[k], values[k + 1], raw, nullptr);
  *cursor = static_cast<uint32_t>(k);
  return true;
}

// Like sample_linear_fast for a rotation track, but returns the two keys and the factor instead
// of blending, so that four joints' slerps can be computed together.
inline bool rotation_segment_fast(const Track& track, const float* all_times, const glm::quat* all_values, float t,
                                  uint32_t* cursor, glm::quat* a, glm::quat* b, float* f) {
  const int k = linear_segment(track, all_times, t, *cursor);
  if (k < 0) return false;
  const float* times = all_times + track.first;
  *f = (t - times[k]) / (times[k + 1] - times[k]);
  *a = all_values[track.first + k];
  *b = all_values[track.first + k + 1];
  *cursor = static_cast<uint32_t>(k);
  return true;
}

// Joints whose three channels took the fast path, waiting to be finished four at a time.
struct PendingJoint {
  int joint;
  glm::vec3 translation, scale;
  glm::quat a, b;
  float factor;
};

#if defined(__SSE2__)
// Slerp (the same series as slerp_fast) and T * R * S for four joints at once, one joint per SSE
// lane. Lanes whose keys are a radian or more apart take the exact scalar slerp instead.
void finish_four(const PendingJoint* p, int count, glm::mat4* out) {
  PendingJoint lanes[4];
  for (int l = 0; l < 4; ++l) lanes[l] = p[l < count ? l : 0];
  __m128 ax = _mm_loadu_ps(&lanes[0].a.x), ay = _mm_loadu_ps(&lanes[1].a.x), az = _mm_loadu_ps(&lanes[2].a.x),
         aw = _mm_loadu_ps(&lanes[3].a.x);
  _MM_TRANSPOSE4_PS(ax, ay, az, aw);  // now ax = the four x, ...
  __m128 bx = _mm_loadu_ps(&lanes[0].b.x), by = _mm_loadu_ps(&lanes[1].b.x), bz = _mm_loadu_ps(&lanes[2].b.x),
         bw = _mm_loadu_ps(&lanes[3].b.x);
  _MM_TRANSPOSE4_PS(bx, by, bz, bw);
  const __m128 f = _mm_setr_ps(lanes[0].factor, lanes[1].factor, lanes[2].factor, lanes[3].factor);
  const __m128 dot = _mm_add_ps(_mm_add_ps(_mm_mul_ps(ax, bx), _mm_mul_ps(ay, by)),
                                _mm_add_ps(_mm_mul_ps(az, bz), _mm_mul_ps(aw, bw)));
  const __m128 sign = _mm_and_ps(dot, _mm_castsi128_ps(_mm_set1_epi32(static_cast<int>(0x80000000u))));
  const __m128 x = _mm_xor_ps(dot, sign);  // |dot|; b is negated where dot < 0 through wb's sign
  alignas(16) float xs[4];
  _mm_store_ps(xs, x);
  bool exact[4];
  bool long_series = false;
  for (int l = 0; l < 4; ++l) {
    exact[l] = !(xs[l] >= kFastSlerpMinDot);
    long_series = long_series || xs[l] < kShortSeriesMinDot;
  }
  static constexpr float kMu = 1.85298109240830f;
  static constexpr float kU[8] = {1.0f / 3, 1.0f / 10, 1.0f / 21, 1.0f / 36, 1.0f / 55, 1.0f / 78, 1.0f / 105,
                                  kMu / 136};
  static constexpr float kV[8] = {1.0f / 3, 2.0f / 5, 3.0f / 7, 4.0f / 9, 5.0f / 11, 6.0f / 13, 7.0f / 15,
                                  kMu * 8 / 17};
  const __m128 one = _mm_set1_ps(1.0f);
  const __m128 xm1 = _mm_sub_ps(x, one), d = _mm_sub_ps(one, f);
  const __m128 t2 = _mm_mul_ps(f, f), d2 = _mm_mul_ps(d, d);
  __m128 bt = one, bd = one;
  for (int i = long_series ? 7 : 3; i >= 0; --i) {
    const __m128 u = _mm_set1_ps(kU[i]), v = _mm_set1_ps(kV[i]);
    bt = _mm_add_ps(one, _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(_mm_mul_ps(u, t2), v), xm1), bt));
    bd = _mm_add_ps(one, _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(_mm_mul_ps(u, d2), v), xm1), bd));
  }
  const __m128 wa = _mm_mul_ps(d, bd), wb = _mm_xor_ps(_mm_mul_ps(f, bt), sign);
  __m128 qx = _mm_add_ps(_mm_mul_ps(ax, wa), _mm_mul_ps(bx, wb));
  __m128 qy = _mm_add_ps(_mm_mul_ps(ay, wa), _mm_mul_ps(by, wb));
  __m128 qz = _mm_add_ps(_mm_mul_ps(az, wa), _mm_mul_ps(bz, wb));
  __m128 qw = _mm_add_ps(_mm_mul_ps(aw, wa), _mm_mul_ps(bw, wb));
  const __m128 len2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(qx, qx), _mm_mul_ps(qy, qy)),
                                 _mm_add_ps(_mm_mul_ps(qz, qz), _mm_mul_ps(qw, qw)));
  const __m128 inv = _mm_div_ps(one, _mm_sqrt_ps(len2));
  qx = _mm_mul_ps(qx, inv), qy = _mm_mul_ps(qy, inv), qz = _mm_mul_ps(qz, inv), qw = _mm_mul_ps(qw, inv);
  if (exact[0] || exact[1] || exact[2] || exact[3]) {
    alignas(16) float rx[4], ry[4], rz[4], rw[4];
    _mm_store_ps(rx, qx), _mm_store_ps(ry, qy), _mm_store_ps(rz, qz), _mm_store_ps(rw, qw);
    for (int l = 0; l < 4; ++l) {
      if (!exact[l]) continue;
      const glm::quat q = slerp_shortest(lanes[l].a, lanes[l].b, lanes[l].factor, nullptr);
      rx[l] = q.x, ry[l] = q.y, rz[l] = q.z, rw[l] = q.w;
    }
    qx = _mm_load_ps(rx), qy = _mm_load_ps(ry), qz = _mm_load_ps(rz), qw = _mm_load_ps(rw);
  }
  // glm::mat3_cast's layout, column c, row r: m[c][r].
  const __m128 two = _mm_set1_ps(2.0f);
  const __m128 xx = _mm_mul_ps(qx, qx), yy = _mm_mul_ps(qy, qy), zz = _mm_mul_ps(qz, qz);
  const __m128 xy = _mm_mul_ps(qx, qy), xz = _mm_mul_ps(qx, qz), yz = _mm_mul_ps(qy, qz);
  const __m128 wx = _mm_mul_ps(qw, qx), wy = _mm_mul_ps(qw, qy), wz = _mm_mul_ps(qw, qz);
  const __m128 sx = _mm_setr_ps(lanes[0].scale.x, lanes[1].scale.x, lanes[2].scale.x, lanes[3].scale.x);
  const __m128 sy = _mm_setr_ps(lanes[0].scale.y, lanes[1].scale.y, lanes[2].scale.y, lanes[3].scale.y);
  const __m128 sz = _mm_setr_ps(lanes[0].scale.z, lanes[1].scale.z, lanes[2].scale.z, lanes[3].scale.z);
  __m128 c00 = _mm_mul_ps(_mm_sub_ps(one, _mm_mul_ps(two, _mm_add_ps(yy, zz))), sx);
  __m128 c01 = _mm_mul_ps(_mm_mul_ps(two, _mm_add_ps(xy, wz)), sx);
  __m128 c02 = _mm_mul_ps(_mm_mul_ps(two, _mm_sub_ps(xz, wy)), sx);
  __m128 c10 = _mm_mul_ps(_mm_mul_ps(two, _mm_sub_ps(xy, wz)), sy);
  __m128 c11 = _mm_mul_ps(_mm_sub_ps(one, _mm_mul_ps(two, _mm_add_ps(xx, zz))), sy);
  __m128 c12 = _mm_mul_ps(_mm_mul_ps(two, _mm_add_ps(yz, wx)), sy);
  __m128 c20 = _mm_mul_ps(_mm_mul_ps(two, _mm_add_ps(xz, wy)), sz);
  __m128 c21 = _mm_mul_ps(_mm_mul_ps(two, _mm_sub_ps(yz, wx)), sz);
  __m128 c22 = _mm_mul_ps(_mm_sub_ps(one, _mm_mul_ps(two, _mm_add_ps(xx, yy))), sz);
  __m128 z0 = _mm_setzero_ps(), z1 = z0, z2 = z0;
  _MM_TRANSPOSE4_PS(c00, c01, c02, z0);  // c00 = lane 0's column 0, c01 = lane 1's, ...
  _MM_TRANSPOSE4_PS(c10, c11, c12, z1);
  _MM_TRANSPOSE4_PS(c20, c21, c22, z2);
  const __m128 col0[4] = {c00, c01, c02, z0}, col1[4] = {c10, c11, c12, z1}, col2[4] = {c20, c21, c22, z2};
  for (int l = 0; l < count; ++l) {
    glm::mat4& m = out[p[l].joint];
    _mm_storeu_ps(&m[0][0], col0[l]);
    _mm_storeu_ps(&m[1][0], col1[l]);
    _mm_storeu_ps(&m[2][0], col2[l]);
    m[3] = glm::vec4(p[l].translation, 1.0f);
  }
}
#else
void finish_four(const PendingJoint* p, int count, glm::mat4* out) {
  for (int l = 0; l < count; ++l) {
    Transform tr;
    tr.translation = p[l].translation;
    tr.scale = p[l].scale;
    tr.rotation = slerp_fast(p[l].a, p[l].b, p[l].factor, nullptr);
    out[p[l].joint] = to_matrix(tr);
  }
}
#endif

}  // namespace

void sample_clip(const Clip& clip, const Skeleton& skeleton, float time_s, SamplingCursor* cursor,
                 std::vector<glm::mat4>* local) {
  const int n = skeleton.joint_count();
  glm::mat4* out = local->data();
  PendingJoint pending[4];
  int count = 0;
  for (int j = 0; j < n; ++j) {
    const JointChannels& ch = clip.joints[j];
    if (!ch.animated()) {
      out[j] = skeleton.rest_local[j];
      continue;
    }
    PendingJoint& p = pending[count];
    // The cursors only move when all three channels take the fast path, so a fall-back to the
    // general sampler below starts from the same cursors.
    uint32_t ct = cursor->translation[j], cr = cursor->rotation[j], cs = cursor->scale[j];
    if (sample_linear_fast(ch.translation, clip.translation_times_s.data(), clip.translation_values.data(), time_s,
                           &ct, &p.translation) &&
        rotation_segment_fast(ch.rotation, clip.rotation_times_s.data(), clip.rotation_values.data(), time_s, &cr,
                              &p.a, &p.b, &p.factor) &&
        sample_linear_fast(ch.scale, clip.scale_times_s.data(), clip.scale_values.data(), time_s, &cs, &p.scale)) {
      cursor->translation[j] = ct, cursor->rotation[j] = cr, cursor->scale[j] = cs;
      p.joint = j;
      if (++count == 4) {
        finish_four(pending, 4, out);
        count = 0;
      }
      continue;
    }
    out[j] = to_matrix(sample_joint(clip, skeleton, j, time_s, &cursor->translation[j], &cursor->rotation[j],
                                    &cursor->scale[j], nullptr));
  }
  if (count > 0) finish_four(pending, count, out);
}

JointProbe probe_joint(const Clip& clip, const Skeleton& skeleton, int joint, float time_s) {
  JointProbe p;
  if (joint < 0 || joint >= skeleton.joint_count() || joint >= static_cast<int>(clip.joints.size())) return p;
  p.animated = clip.joints[joint].animated();
  // A hint past every key forces the binary search.
  uint32_t ct = UINT32_MAX - 1, cr = UINT32_MAX - 1, cs = UINT32_MAX - 1;
  p.local = sample_joint(clip, skeleton, joint, time_s, &ct, &cr, &cs, &p);
  if (!p.animated) decompose(skeleton.rest_local[joint], &p.local);
  return p;
}

}  // namespace rig
