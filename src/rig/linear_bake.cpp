#include "rig/linear_bake.h"

#include <algorithm>
#include <cmath>

#include "rig/sampler.h"

namespace rig {

namespace {

constexpr float kRelativeTolerance = 1e-5f;  // cubic-spline subdivision, see the header
constexpr int kMaxSplitDepth = 10;           // 2^10 = 1024 pieces per key interval at most
constexpr float kStepSliver = 1e-3f;         // a step's hold key, as a share of its interval
constexpr int kMaxPeriods = 1000;            // repeat extrapolation written out at most this often

// A time a sliver (kStepSliver of `interval`, at least a few float steps) before or after `t`
// (direction -1 or +1), where a linear key can hold the value on that side of a jump at t.
float beside(float t, float interval, float direction) {
  const float few_steps = 4.0f * (std::nextafter(std::fabs(t), INFINITY) - std::fabs(t));
  return t + direction * std::max(interval * kStepSliver, few_steps);
}

// A track's value at time t as the original clip plays it, as a vec4 (x, y, z[, w]).
glm::vec4 sampled(const Clip& clip, const Skeleton& skeleton, int joint, Channel p, float t) {
  const Transform local = probe_joint(clip, skeleton, joint, t).local;
  if (p == Channel::kRotation) return glm::vec4(local.rotation.x, local.rotation.y, local.rotation.z, local.rotation.w);
  const glm::vec3 v = p == Channel::kTranslation ? local.translation : local.scale;
  return glm::vec4(v, 0.0f);
}

// What linear interpolation at factor f between a and b gives (slerp for rotations).
glm::vec4 linear_between(const glm::vec4& a, const glm::vec4& b, float f, Channel p) {
  if (p != Channel::kRotation) return a + (b - a) * f;
  const glm::quat q = slerp_shortest(glm::quat(a.w, a.x, a.y, a.z), glm::quat(b.w, b.x, b.y, b.z), f);
  return glm::vec4(q.x, q.y, q.z, q.w);
}

float distance(const glm::vec4& a, const glm::vec4& b, Channel p) {
  // q and -q are one rotation; for unit quaternions |q1 - q2| is about half the angle between.
  if (p == Channel::kRotation) return std::min(glm::length(a - b), glm::length(a + b));
  return glm::length(a - b);
}

struct Baker {
  const Clip& clip;
  const Skeleton& skeleton;
  int joint;

  // Adds the times inside (a, b) at which a linear track must be keyed to follow the cubic
  // curve of `p` within `tolerance`: midpoints, recursively, until the quarter points fit.
  void split(Channel p, float a, float b, const glm::vec4& va, const glm::vec4& vb, float tolerance, int depth,
             std::vector<float>* out) const {
    if (depth >= kMaxSplitDepth) return;
    const float mid = a + (b - a) * 0.5f;
    if (!(mid > a && mid < b)) return;
    bool fits = true;
    for (float f : {0.25f, 0.5f, 0.75f}) {
      const glm::vec4 truth = sampled(clip, skeleton, joint, p, a + (b - a) * f);
      if (distance(truth, linear_between(va, vb, f, p), p) > tolerance) fits = false;
    }
    if (fits) return;
    const glm::vec4 vm = sampled(clip, skeleton, joint, p, mid);
    split(p, a, mid, va, vm, tolerance, depth + 1, out);
    out->push_back(mid);
    split(p, mid, b, vm, vb, tolerance, depth + 1, out);
  }

  // Every time at which the linear version of track `p` needs a key. Unsorted, may repeat.
  std::vector<float> key_times(Channel p) const {
    const JointChannels& channels = clip.joints[static_cast<size_t>(joint)];
    const Track& track = channels.track(p);
    std::vector<float> out;
    if (track.count == 0) return out;
    const float* t = clip.times_s(track);
    const uint32_t n = track.count;
    out.assign(t, t + n);
    if (track.interpolation == Interpolation::kStep) {
      for (uint32_t k = 1; k < n; ++k) {
        const float before = beside(t[k], t[k] - t[k - 1], -1.0f);
        if (before > t[k - 1] && before < t[k]) out.push_back(before);
      }
    } else if (track.interpolation == Interpolation::kCubicSpline) {
      float largest = 1.0f;
      for (uint32_t k = 0; k < n; ++k) {
        const glm::vec4 v = sampled(clip, skeleton, joint, p, t[k]);
        largest = std::max({largest, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
      }
      const float tolerance = p == Channel::kRotation ? 0.5f * kRelativeTolerance : kRelativeTolerance * largest;
      for (uint32_t k = 0; k + 1 < n; ++k) {
        const glm::vec4 va = sampled(clip, skeleton, joint, p, t[k]);
        const glm::vec4 vb = sampled(clip, skeleton, joint, p, t[k + 1]);
        split(p, t[k], t[k + 1], va, vb, tolerance, 0, &out);
      }
    }
    extrapolation_times(channels, t, n, &out);
    return out;
  }

  // Keys that write linear and repeat extrapolation out inside [0, duration].
  void extrapolation_times(const JointChannels& channels, const float* t, uint32_t n, std::vector<float>* out) const {
    const float first = t[0], last = t[n - 1], span = last - first, end = clip.duration_s;
    if (n < 2) return;
    if (channels.pre == Extrapolation::kLinear && first > 0.0f) out->push_back(0.0f);
    if (channels.post == Extrapolation::kLinear && last < end) out->push_back(end);
    if (!(span > 0.0f)) return;
    // Each period repeats the keys shifted by the span. At each seam the value jumps from the last
    // key back to the first; keys a sliver either side of it hold the two sides.
    const float interval = span / static_cast<float>(n - 1);
    auto copy = [&](float shift) {
      for (uint32_t k = 0; k < n; ++k) {
        const float s = t[k] + shift;
        if (s >= 0.0f && s <= end) out->push_back(s);
      }
      for (float seam : {first + shift, last + shift}) {
        for (float side : {-1.0f, 1.0f}) {
          const float s = beside(seam, interval, side);
          if (s >= 0.0f && s <= end) out->push_back(s);
        }
      }
    };
    int periods = 0;  // a bound for keys of a tiny span in a long clip
    if (channels.post == Extrapolation::kRepeat)
      for (float shift = span; last + shift - span < end && periods < kMaxPeriods; shift += span, ++periods)
        copy(shift);
    if (channels.pre == Extrapolation::kRepeat)
      for (float shift = -span; first + shift + span > 0.0f && periods < kMaxPeriods; shift -= span, ++periods)
        copy(shift);
  }
};

void sort_unique(std::vector<float>* v) {
  std::sort(v->begin(), v->end());
  v->erase(std::unique(v->begin(), v->end()), v->end());
}

// Appends a linear track of `p` for `joint` keyed at `times` (sorted) with the original's values.
void append(const Clip& in, const Skeleton& skeleton, int joint, Channel p, const std::vector<float>& times, Clip* out,
            Track* track) {
  std::vector<glm::vec3> vectors;
  std::vector<glm::quat> rotations;
  for (float t : times) {
    const glm::vec4 v = sampled(in, skeleton, joint, p, t);
    if (p == Channel::kRotation) {
      rotations.emplace_back(v.w, v.x, v.y, v.z);
    } else {
      vectors.emplace_back(v.x, v.y, v.z);
    }
  }
  const uint32_t n = static_cast<uint32_t>(times.size());
  *track = p == Channel::kRotation ? out->append_track(times.data(), rotations.data(), n)
                                   : out->append_track(p, times.data(), vectors.data(), n);
}

}  // namespace

Clip bake_linear_clip(const Clip& clip, const Skeleton& skeleton, const LinearBakeOptions& options) {
  const int joints = skeleton.joint_count();
  const Channel parts[] = {Channel::kTranslation, Channel::kRotation, Channel::kScale};
  // Per joint and part, the key times of the result; empty where the result has no track.
  std::vector<std::vector<float>> times(static_cast<size_t>(joints) * 3);
  auto at = [&](int j, int p) -> std::vector<float>& { return times[static_cast<size_t>(j) * 3 + p]; };
  std::vector<uint8_t> animated(static_cast<size_t>(joints), 0);
  float latest = -INFINITY;
  for (int j = 0; j < joints; ++j) {
    if (!clip.joints[static_cast<size_t>(j)].animated()) continue;
    animated[j] = 1;
    const Baker baker{clip, skeleton, j};
    for (int p = 0; p < 3; ++p) {
      at(j, p) = baker.key_times(parts[p]);
      for (float t : at(j, p)) latest = std::max(latest, t);
    }
  }

  // Joints held at rest until min_channels are animated; their keys span the clip.
  int count = static_cast<int>(std::count(animated.begin(), animated.end(), 1));
  for (int j = 0; j < joints && count < options.min_channels; ++j) {
    if (animated[j]) continue;
    animated[j] = 1;
    ++count;
    for (int p = 0; p < 3; ++p)
      at(j, p) = clip.duration_s > 0.0f ? std::vector<float>{0.0f, clip.duration_s} : std::vector<float>{0.0f};
    latest = std::max(latest, clip.duration_s);
  }
  // A key at the duration on the first animated joint when no key reaches it.
  if (latest < clip.duration_s) {
    for (int j = 0; j < joints; ++j) {
      if (!animated[j]) continue;
      for (int p = 0; p < 3; ++p) {
        if (at(j, p).empty() && !options.shared_times) continue;
        at(j, p).push_back(clip.duration_s);
        if (!options.shared_times) break;
      }
      break;
    }
  }

  Clip out;
  out.name = clip.name;
  out.duration_ticks = clip.duration_ticks;
  out.ticks_per_second_raw = clip.ticks_per_second_raw;
  out.ticks_per_second = clip.ticks_per_second;
  out.duration_s = clip.duration_s;
  out.joints.resize(static_cast<size_t>(joints));
  for (int j = 0; j < joints; ++j) {
    if (!animated[j]) continue;
    if (options.shared_times) {
      std::vector<float> all;
      for (int p = 0; p < 3; ++p) all.insert(all.end(), at(j, p).begin(), at(j, p).end());
      for (int p = 0; p < 3; ++p) at(j, p) = all;
    }
    JointChannels& c = out.joints[static_cast<size_t>(j)];
    Track* tracks[] = {&c.translation, &c.rotation, &c.scale};
    for (int p = 0; p < 3; ++p) {
      sort_unique(&at(j, p));
      append(clip, skeleton, j, parts[p], at(j, p), &out, tracks[p]);
    }
  }
  share_keys(&out);
  return out;
}

}  // namespace rig
