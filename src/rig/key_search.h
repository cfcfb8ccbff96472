#pragma once
// Finding the key segment around a time in one track's ascending key times (the general
// sampler; the four-joint fast path finds them through rig/detail/key_timelines.h), and the
// kRepeat wrap both share.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "rig/clip.h"

namespace rig {

// Returns k with times[k] <= t < times[k+1] (0 <= k <= n-2) for times[0] <= t <= times[n-1]
// (n >= 2); t at the last key gives k = n-2. `hint` is the segment of the previous sample: forward
// playback finds its segment within four steps of it, anything else takes a binary search.
inline uint32_t find_segment(const float* times, uint32_t n, float t, uint32_t hint) {
  if (hint + 1 < n && times[hint] <= t) {
    for (int step = 0; step < 4 && hint + 1 < n; ++step, ++hint) {
      if (t < times[hint + 1]) return hint;
    }
  }
  const float* it = std::upper_bound(times, times + n, t);
  uint32_t k = static_cast<uint32_t>(it - times);
  k = k == 0 ? 0 : k - 1;
  return std::min(k, n - 2);
}

// Where kRepeat extrapolation looks a time up: t wrapped into the key range [first, first +
// span) of a track (span > 0, both finite), the same arithmetic for the general sampler and the
// lanes so that both find the same keys.
inline float wrap_into_keys(float t, float first, float span) {
  float u = std::fmod(t - first, span);
  if (u < 0.0f) u += span;
  return first + u;
}

}  // namespace rig
