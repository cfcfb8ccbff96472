#pragma once
// Private to rig::Pose: included only by src/rig/sampler.cpp, sampling_lanes.cpp, pose.cpp and
// their tests; nothing outside src/rig/ may depend on this layout, which changes with the sampler.
//
// The fast path of sample_clip, after ozz-animation's sampling context: joints whose channels are
// linear or step tracks (or hold a single value) are sampled four at a time, one joint per SSE
// lane, from the key segments each channel used last, cached side by side in SoA layout. A
// segment is a time range and the blend that holds in it: between two keys, or before the first
// and after the last key as the channel's extrapolation says (held, continued along the end slope,
// or repeated), so playback never leaves the lanes. A frame of forward playback reads only these
// segments; a channel whose segment no longer holds the time is refilled from the clip through
// its timeline's index (key_timelines.h), the same O(1) lookup for a step and for a random seek.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "rig/clip.h"
#include "rig/detail/key_timelines.h"
#include "rig/transform.h"

namespace rig::detail {

// Four joints' cached segments. Channel c is 0 translation, 1 rotation, 2 scale; lane l is
// joint[l]. A channel's segment holds for the times [lo, hi) and blends its keys a and b by the
// factor (t - t0) / dt: dt is infinite for a held value (factor 0: a), and t0 + dt can lie
// before t (linear extrapolation after the last key). A channel with one key or none holds its
// value over (-inf, inf); an empty range (lo == hi) is refilled at the next sample.
struct LaneGroup {
  alignas(16) float lo[3][4];  // seconds: where the cached segment starts, per channel and lane
  alignas(16) float hi[3][4];  // seconds: where it ends (excluded)
  alignas(16) float t0[3][4];  // seconds: the blend's origin (the key before)
  alignas(16) float dt[3][4];  // seconds: the blend's span (to the key after), or infinity
  alignas(16) float translation_a[3][4], translation_b[3][4];  // keys before/after, by component
  alignas(16) float rotation_a[4][4], rotation_b[4][4];        // quaternion x, y, z, w
  alignas(16) float scale_a[3][4], scale_b[3][4];
  // What a refill needs of each lane's tracks, copied from the clip so that a refill reads only
  // the group and the keys.
  int32_t timeline[3][4];               // KeyTimelines index per channel and lane, -1 when held for good
  uint32_t value_first[3][4];           // the track's first value in the clip's value array
  uint32_t value_step[3][4];            // 1, or 0 for a constant track: key k is value_first + k * step
  int32_t joint[4] = {-1, -1, -1, -1};  // -1 for the unused lanes of the last group
  Extrapolation pre[4], post[4];        // per lane, the joint's
  unsigned step_lanes[3] = {0, 0, 0};   // per channel, the lanes whose track is a step track
  unsigned repeat_lanes = 0;            // lanes with a kRepeat extrapolation: their time wraps per track
  // Per channel, the timeline its keyed lanes (shared_lanes; the others hold one value for
  // good) share when they share one, one interpolation and the same extrapolation, else -1 (and
  // shared_lanes 0): such a channel refills those lanes from one lookup and one segment, and
  // reset() groups the joints so that most channels do.
  int32_t shared_timeline[3] = {-1, -1, -1};
  unsigned shared_lanes[3] = {0, 0, 0};
};

// The lane groups of one clip, the joints the general sampler takes instead, and the timelines
// the lanes refill through.
struct SamplingLanes {
  std::vector<LaneGroup> groups;
  std::vector<int32_t> other_joints;  // animated joints with a cubic-spline track
  KeyTimelines timelines;
  // Sorts the animated joints of `clip` into lane groups (joints whose tracks share timelines
  // side by side) and other_joints, with every segment
  // empty and every single value filled from `clip` or, for channels without keys, `rest`
  // (one per joint), and indexes the clip's key times. `clip` must validate and stay in place
  // until the next reset. Allocates.
  void reset(const Clip& clip, const Transform* rest);
};

// Samples the joints of `group` at clip time `t` (seconds, finite) as the general sampler does,
// extrapolation included, and writes their T * R * S matrices to out[joint], refilling stale
// segments from `clip` through `timelines` (the SamplingLanes the group belongs to). Returns true
// when a segment was stale (a seek, or playback crossing a key). Allocates nothing.
bool sample_lane_group(const Clip& clip, KeyTimelines* timelines, float t, LaneGroup* group, glm::mat4* out);

// Asks the CPU to fetch, ahead of sample_lane_group at time `t` (seconds, finite), the keys that
// `group`'s stale channels with one shared timeline will read, so that a seek over a clip larger
// than the caches overlaps those misses with the groups sampled before this one. Changes no
// result (a hint and the timeline's lookup memo only); skips groups with kRepeat lanes. Allocates
// nothing.
void prefetch_lane_group(const Clip& clip, KeyTimelines* timelines, float t, const LaneGroup& group);

}  // namespace rig::detail
