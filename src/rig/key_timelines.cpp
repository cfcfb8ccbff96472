#include "rig/detail/key_timelines.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

#include "rig/detail/time_hash.h"

namespace rig::detail {

namespace {

// The bucket of time t. Monotonic in t (a subtraction, a product by a positive factor, a clamp
// and a truncation all keep the order), which is what makes the index a bound (see reset). NaN
// from 0 * inf (keys closer than float can divide) goes to bucket 0, as do times before origin.
inline uint32_t bucket_of(const KeyTimeline& tl, float t) {
  const float x = (t - tl.origin_s) * tl.buckets_per_s;
  const float last = static_cast<float>(tl.bucket_count - 1);
  return x > 0.0f ? static_cast<uint32_t>(x < last ? x : last) : 0u;
}

}  // namespace

void KeyTimelines::reset(const Clip& clip) {
  timelines.clear();
  bucket_keys.clear();
  std::unordered_map<uint64_t, std::vector<int32_t>> by_hash;
  for (int c = 0; c < kChannelCount; ++c) {
    const Channel channel = static_cast<Channel>(c);
    track_timeline[c].assign(clip.joints.size(), -1);
    for (size_t j = 0; j < clip.joints.size(); ++j) {
      const Track& track = clip.joints[j].track(channel);
      if (track.count < 2) continue;
      const float* times = clip.times_s(track);
      std::vector<int32_t>& same_hash = by_hash[hash_times(times, track.count)];
      int32_t id = -1;
      for (int32_t candidate : same_hash) {
        const KeyTimeline& tl = timelines[static_cast<size_t>(candidate)];
        if (tl.count == track.count && std::memcmp(tl.times_s, times, track.count * sizeof(float)) == 0) {
          id = candidate;
          break;
        }
      }
      if (id < 0) {
        id = static_cast<int32_t>(timelines.size());
        same_hash.push_back(id);
        KeyTimeline tl;
        tl.times_s = times;
        tl.count = track.count;
        tl.bucket_count = track.count - 1;  // one bucket per key interval: about one key each
        tl.origin_s = times[0];
        const float span = times[track.count - 1] - times[0];
        tl.buckets_per_s = span > 0.0f ? static_cast<float>(tl.bucket_count) / span : 0.0f;
        tl.bucket_first = static_cast<uint32_t>(bucket_keys.size());
        // bucket_keys[b] = (keys whose bucket is below b) - 1. Since bucket_of is monotonic, a
        // time t in bucket b lies after each of those keys and at or before none of the keys of
        // later buckets, so its last key at or before t is within [bucket_keys[b],
        // bucket_keys[b + 1]].
        bucket_keys.resize(bucket_keys.size() + tl.bucket_count + 1, 0);
        int32_t* keys = bucket_keys.data() + tl.bucket_first;
        for (uint32_t k = 0; k < track.count; ++k) ++keys[bucket_of(tl, times[k]) + 1];
        keys[0] = -1;
        for (uint32_t b = 1; b <= tl.bucket_count; ++b) keys[b] += keys[b - 1];
        timelines.push_back(tl);
      }
      track_timeline[c][j] = id;
    }
  }
}

int32_t KeyTimelines::locate(int32_t id, float t) {
  KeyTimeline& tl = timelines[static_cast<size_t>(id)];
  if (tl.memo_valid && tl.memo_time_s == t) return tl.memo_key;
  const float* times = tl.times_s;
  const int32_t* keys = bucket_keys.data() + tl.bucket_first;
  const uint32_t b = bucket_of(tl, t);
  int32_t k = keys[b];
  const int32_t end = keys[b + 1];
  if (end - k > 8) {
    k = static_cast<int32_t>(std::upper_bound(times + k + 1, times + end + 1, t) - times) - 1;
  } else {
    while (k < end && times[k + 1] <= t) ++k;
  }
  tl.memo_time_s = t;
  tl.memo_key = k;
  tl.memo_valid = true;
  return k;
}

size_t KeyTimelines::bytes() const {
  size_t n = timelines.size() * sizeof(KeyTimeline) + bucket_keys.size() * sizeof(int32_t);
  for (const std::vector<int32_t>& m : track_timeline) n += m.size() * sizeof(int32_t);
  return n;
}

}  // namespace rig::detail
