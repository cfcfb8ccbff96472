#pragma once
// Finding the key segment around a time in one track's ascending key times: shared by the
// general sampler and the four-joint fast path.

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

// The segment of a linear track that holds t strictly inside its key range, or -1 (fewer than
// two keys, another interpolation, or t outside [first key, last key)). Inside that range every
// extrapolation mode samples alike, so such a track needs none of the general sampler's cases.
inline int linear_segment(const Track& track, const float* all_times, float t, uint32_t hint) {
  if (track.interpolation != Interpolation::kLinear || track.count < 2) return -1;
  const float* times = all_times + track.first;
  const uint32_t n = track.count;
  // Forward playback: the hint's segment or one of the next few. A segment found there lies
  // inside the key range, so the end keys (another cache line) are only read after a jump.
  if (hint + 1 < n && times[hint] <= t) {
    for (int step = 0; step < 4 && hint + 1 < n; ++step, ++hint)
      if (t < times[hint + 1]) return static_cast<int>(hint);
  }
  if (!(t >= times[0] && t < times[n - 1])) return -1;
  return static_cast<int>(find_segment(times, n, t, UINT32_MAX - 1));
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
