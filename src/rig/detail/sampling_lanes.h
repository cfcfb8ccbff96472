#pragma once
// Private to rig::Pose: included only by src/rig/sampler.cpp, sampling_lanes.cpp, pose.cpp and
// their tests; nothing outside src/rig/ may depend on this layout, which changes with the sampler.
//
// The fast path of sample_clip, after ozz-animation's sampling context: joints whose channels are
// linear tracks (or hold a single value) are sampled four at a time, one joint per SSE lane, from
// the key segments each channel used last, cached side by side in SoA layout. A frame of forward
// playback reads only these segments; a channel whose segment no longer holds the time is
// refilled from the clip (the cursor's next segments first, then a binary search).

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "rig/clip.h"
#include "rig/transform.h"

namespace rig::detail {

// Four joints' cached segments. Channel c is 0 translation, 1 rotation, 2 scale; lane l is
// joint[l]. A channel with one key or none holds its value over (-FLT_MAX, FLT_MAX).
struct LaneGroup {
  alignas(16) float t0[3][4];  // seconds: the segment's first key time per channel and lane
  alignas(16) float t1[3][4];  // seconds: its second key time; the segment is [t0, t1)
  alignas(16) float translation_a[3][4], translation_b[3][4];  // keys before/after, by component
  alignas(16) float rotation_a[4][4], rotation_b[4][4];        // quaternion x, y, z, w
  alignas(16) float scale_a[3][4], scale_b[3][4];
  int32_t joint[4] = {-1, -1, -1, -1};  // -1 for the unused lanes of the last group
};

// The lane groups of one clip and the joints the general sampler takes instead.
struct SamplingLanes {
  std::vector<LaneGroup> groups;
  std::vector<int32_t> other_joints;  // animated joints with a step or cubic-spline track
  // Sorts the animated joints of `clip` into lane groups and other_joints, with every segment
  // empty and every single value filled from `clip` or, for channels without keys, `rest`
  // (one per joint). Allocates.
  void reset(const Clip& clip, const Transform* rest);
};

// Samples the joints of `group` at clip time `t` (seconds, finite) and writes their T * R * S
// matrices to out[joint], refilling segments from `clip` and moving the per-joint cursors
// (`cursor_*`, see SamplingCursor). Returns a 4-bit mask of the lanes left unwritten because `t`
// lies outside one of their tracks' key ranges, where extrapolation rules apply: the caller
// samples those with the general sampler. Allocates nothing.
unsigned sample_lane_group(const Clip& clip, float t, LaneGroup* group, uint32_t* cursor_translation,
                           uint32_t* cursor_rotation, uint32_t* cursor_scale, glm::mat4* out);

}  // namespace rig::detail
