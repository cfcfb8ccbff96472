#pragma once
// Private to rig::Pose (see sampling_cursor.h): the distinct key-time arrays of one clip, each
// with an index that finds the keys around any time in O(1), so that a random seek costs about
// what a step of forward playback does (issue 14: ozz-animation gets there with snapshots of its
// sampling cache, "iframes"; a time index per distinct time array is smaller and exact).
//
// Tracks whose key times are equal bit for bit (importers key every channel of a joint, and
// often every joint, at the same times) share one timeline: it is indexed once, and a frame
// looks each timeline up once whatever number of channels use it. In a clip that went through
// rig::share_keys such tracks already share one range of Clip::key_times_s, which the timeline
// points into; the comparison here also serves clips that did not.

#include <cstdint>
#include <vector>

#include "rig/clip.h"

namespace rig::detail {

// One distinct array of ascending key times (at least two keys) and its bucket index: bucket b
// holds the times t with floor((t - origin_s) * buckets_per_s) == b (clamped to the buckets),
// and KeyTimelines::bucket_keys[bucket_first + b] is the last key before bucket b (-1 if none).
struct KeyTimeline {
  const float* times_s = nullptr;  // into the clip's key arrays: `count` ascending seconds
  uint32_t count = 0;              // at least 2
  uint32_t bucket_first = 0;       // this timeline's bucket_count + 1 entries of bucket_keys
  uint32_t bucket_count = 0;       // at least 1
  float origin_s = 0.0f;           // the first key's time
  float buckets_per_s = 0.0f;      // 0 when every key has the same time (one bucket)
  // The last lookup, reused by every channel that shares the timeline in the same frame.
  float memo_time_s = 0.0f;
  int32_t memo_key = -1;
  bool memo_valid = false;
};

// The timelines of one clip and, per joint and channel, which one its track uses.
struct KeyTimelines {
  std::vector<KeyTimeline> timelines;
  std::vector<int32_t> bucket_keys;  // every timeline's index, back to back
  // Per channel (0 translation, 1 rotation, 2 scale), per joint: the timeline index of the
  // joint's track, or -1 for a track with fewer than two keys.
  std::vector<int32_t> track_timeline[kChannelCount];

  // Finds the distinct key-time arrays of `clip` (tracks of two keys or more, compared bit for
  // bit) and builds their indexes: one bucket per key interval, 4 bytes each. `clip` must
  // validate (rig::validate) and stay where it is and unchanged until the next reset, since the
  // timelines point into its arrays. Allocates.
  void reset(const Clip& clip);

  // Returns the last key of timeline `id` at or before `t` (seconds, finite): k in [0, count-1]
  // with times_s[k] <= t (and t < times_s[k+1] when k < count - 1), or -1 when t lies before the
  // first key. The same as std::upper_bound over the times, minus one, for every t; O(1) when the
  // keys are about evenly spaced (a binary search over one bucket's keys otherwise). Allocates
  // nothing; remembers the result for the next call at the same time.
  int32_t locate(int32_t id, float t);

  // The bytes this index holds: timelines and buckets (the track map included).
  size_t bytes() const;
};

}  // namespace rig::detail
