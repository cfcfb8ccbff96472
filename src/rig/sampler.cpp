#include "rig/sampler.h"

#include <algorithm>
#include <cmath>

#include "rig/detail/sampling_cursor.h"
#include "rig/key_search.h"
#include "rig/slerp_series.h"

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

void detail::SamplingCursor::reset(const Clip& clip, const Skeleton& skeleton) {
  translation.assign(clip.joints.size(), 0);
  rotation.assign(clip.joints.size(), 0);
  scale.assign(clip.joints.size(), 0);
  lanes.reset(clip, skeleton.rest_trs.data());
}

const char* to_string(SampleMethod m) {
  switch (m) {
    case SampleMethod::kRest:
      return "rest";
    case SampleMethod::kSingleKey:
      return "single key";
    case SampleMethod::kHoldFirst:
      return "hold first";
    case SampleMethod::kHoldLast:
      return "hold last";
    case SampleMethod::kExtrapolate:
      return "extrapolate";
    case SampleMethod::kStep:
      return "step";
    case SampleMethod::kLinear:
      return "linear";
    case SampleMethod::kSlerp:
      return "slerp";
    case SampleMethod::kCubicSpline:
      return "cubic spline";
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

glm::vec4 as_vec4(const glm::vec3& v) {
  return glm::vec4(v, 0.0f);
}
glm::vec4 as_vec4(const glm::quat& q) {
  return glm::vec4(q.x, q.y, q.z, q.w);
}

// Slerp without trigonometry for keys less than 1 radian apart and t in [0,1] (the series of
// slerp_series.h); wider arcs and other factors take the exact formula.
glm::quat slerp_fast(const glm::quat& a, const glm::quat& b_in, float t, bool* negated) {
  float x = glm::dot(a, b_in);
  const bool neg = x < 0.0f;
  const glm::quat b = neg ? -b_in : b_in;
  if (negated) *negated = neg;
  x = neg ? -x : x;
  using namespace slerp_series;
  if (x < kMinDot || !(t >= 0.0f && t <= 1.0f)) return slerp_shortest(a, b_in, t, nullptr);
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
glm::vec3 blend(const glm::vec3& a, const glm::vec3& b, float t, bool*) {
  return a + (b - a) * t;
}
glm::quat blend(const glm::quat& a, const glm::quat& b, float t, bool* negated) {
  return slerp_fast(a, b, t, negated);
}
glm::vec3 finish(const glm::vec3& v) {
  return v;
}
glm::quat finish(const glm::quat& q) {
  const float len = glm::length(q);
  return (std::isfinite(len) && len > 0.0f) ? q / len : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}
SampleMethod blend_method(const glm::vec3&) {
  return SampleMethod::kLinear;
}
SampleMethod blend_method(const glm::quat&) {
  return SampleMethod::kSlerp;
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
  const float* all_times;  // Clip::key_times_s
  const T* all_values;     // the channel's value array
  const T* in_tangents;    // null unless cubic spline
  const T* out_tangents;
};

template <class T>
T sample_track(const Track& track, const Keys<T>& keys, Extrapolation pre, Extrapolation post, const T& rest, float t,
               uint32_t* cursor, ChannelProbe* probe) {
  const uint32_t n = track.count;
  if (n == 0) {
    if (probe) {
      probe->method = SampleMethod::kRest;
      probe->sample_time_s = t;
      probe->result = as_vec4(rest);
    }
    return rest;
  }
  const float* times = keys.all_times + track.time_index(0);
  // Key k's value; a constant track keeps one value for all of its keys.
  const T* const all = keys.all_values;
  auto values = [&track, all](uint32_t k) -> const T& { return all[track.value_index(k)]; };
  if (n == 1) {
    if (probe) {
      probe->method = SampleMethod::kSingleKey;
      probe->key_before = probe->key_after = 0;
      probe->time_before_s = probe->time_after_s = times[0];
      probe->value_before = probe->value_after = probe->result = as_vec4(values(0));
      probe->sample_time_s = t;
    }
    return values(0);
  }
  const float first = times[0], last = times[n - 1];
  const float span = last - first;
  bool extrapolate = false;
  SampleMethod hold = SampleMethod::kLinear;
  if (t < first || t > last) {
    const Extrapolation mode = t < first ? pre : post;
    if (mode == Extrapolation::kRepeat && span > 0.0f) {
      t = wrap_into_keys(t, first, span);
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
    value = values(0);
    factor = 0.0f;
    method = hold;
  } else if (hold == SampleMethod::kHoldLast) {
    value = values(n - 1);
    factor = 1.0f;
    method = hold;
  } else if (extrapolate) {
    factor = raw;
    value = blend(values(k), values(k + 1), factor, &negated);
    method = SampleMethod::kExtrapolate;
  } else if (track.interpolation == Interpolation::kStep) {
    factor = raw >= 1.0f ? 1.0f : 0.0f;
    value = factor >= 1.0f ? values(k + 1) : values(k);
    method = SampleMethod::kStep;
  } else if (track.interpolation == Interpolation::kCubicSpline && keys.in_tangents && keys.out_tangents) {
    factor = std::clamp(raw, 0.0f, 1.0f);
    const T m0 = keys.out_tangents[track.value_index(k)] * dt;
    const T m1 = keys.in_tangents[track.value_index(k + 1)] * dt;
    value = finish(hermite(values(k), m0, values(k + 1), m1, factor));
    method = SampleMethod::kCubicSpline;
  } else {
    factor = std::clamp(raw, 0.0f, 1.0f);
    value = blend(values(k), values(k + 1), factor, &negated);  // slerp results are already unit
    method = blend_method(value);
  }
  if (probe) {
    probe->method = method;
    probe->key_before = static_cast<int>(k);
    probe->key_after = static_cast<int>(k + 1);
    probe->time_before_s = t0;
    probe->time_after_s = t1;
    probe->sample_time_s = t;
    probe->value_before = as_vec4(values(k));
    probe->value_after = as_vec4(values(k + 1));
    probe->factor_raw = raw;
    probe->factor = factor;
    probe->negated = negated;
    probe->result = as_vec4(value);
  }
  return value;
}

template <class T>
Keys<T> keys_of(const std::vector<float>& times, const std::vector<T>& values, const std::vector<T>& in,
                const std::vector<T>& out) {  // times: Clip::key_times_s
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
      keys_of(clip.key_times_s, clip.translation_values, clip.translation_in_tangents, clip.translation_out_tangents),
      ch.pre, ch.post, rest.translation, t, ct, probe ? &probe->translation : nullptr);
  out.rotation = sample_track(
      ch.rotation,
      keys_of(clip.key_times_s, clip.rotation_values, clip.rotation_in_tangents, clip.rotation_out_tangents), ch.pre,
      ch.post, rest.rotation, t, cr, probe ? &probe->rotation : nullptr);
  out.scale = sample_track(
      ch.scale, keys_of(clip.key_times_s, clip.scale_values, clip.scale_in_tangents, clip.scale_out_tangents), ch.pre,
      ch.post, rest.scale, t, cs, probe ? &probe->scale : nullptr);
  return out;
}

}  // namespace

void detail::sample_clip(const Clip& clip, const Skeleton& skeleton, float time_s, SamplingCursor* cursor,
                         std::vector<glm::mat4>* local) {
  const int n = skeleton.joint_count();
  glm::mat4* out = local->data();
  for (int j = 0; j < n; ++j)
    if (!clip.joints[j].animated()) out[j] = skeleton.rest_local[j];
  // Joints with a cubic-spline track; every other animated joint is in a lane group.
  for (int32_t j : cursor->lanes.other_joints)
    out[j] = to_matrix(sample_joint(clip, skeleton, j, time_s, &cursor->translation[j], &cursor->rotation[j],
                                    &cursor->scale[j], nullptr));
  // A seek refills every group from keys far apart in a large clip: a group that had to refill
  // asks for the keys of the group four ahead (about one memory latency of sampling at 1024
  // joints), and a frame that refills nothing asks for none.
  constexpr size_t kPrefetchGroups = 4;
  std::vector<LaneGroup>& groups = cursor->lanes.groups;
  for (size_t i = 0; i < groups.size(); ++i)
    if (sample_lane_group(clip, &cursor->lanes.timelines, time_s, &groups[i], out) &&
        i + kPrefetchGroups < groups.size())
      prefetch_lane_group(clip, &cursor->lanes.timelines, time_s, groups[i + kPrefetchGroups]);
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
