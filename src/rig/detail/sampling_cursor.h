#pragma once
// Private to rig::Pose: the sampling cache a Pose keeps between evaluations and the sampler that
// uses it (implemented in src/rig/sampler.cpp). Included only by src/rig/ sources and their tests;
// everything else samples through rig::Pose (playback) or rig::probe_joint (the inspector).

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "rig/clip.h"
#include "rig/detail/sampling_lanes.h"
#include "rig/skeleton.h"

namespace rig::detail {

// The sampling cache of one clip: the lane groups (their cached segments and the clip's key
// timelines), and, for the joints the general sampler takes (cubic-spline tracks), the key
// segment each channel used last, so that forward playback finds its keys within a few steps
// (any other jump takes a binary search). Sized by reset().
struct SamplingCursor {
  std::vector<uint32_t> translation, rotation, scale;  // key index within the track, per joint
  SamplingLanes lanes;                                 // the four-joint fast path's segments and index
  // Sizes the cursor for `clip` on `skeleton` (allocates) and points every channel at its first
  // key. `clip` must have one entry per joint of `skeleton`.
  void reset(const Clip& clip, const Skeleton& skeleton);
};

// Samples every joint of `skeleton` at clip time `time_s` (seconds, already mapped by
// rig::clip_time) and writes local matrices into `local` (joint_count() entries, caller-owned,
// not resized): animated joints get T*R*S of their sampled channels (missing channels from
// rest_trs), other joints their rest_local. `cursor` must have been reset for this clip; nothing
// checks it here (rig::Pose does). Allocates nothing.
//
// Before the first or after the last key, kDefault is sampled like kConstant: importers (Collada,
// FBX, glTF) leave kDefault on every channel, and snapping to the rest pose outside the key range
// is what no exporter means; Assimp's own viewer also holds the end keys.
void sample_clip(const Clip& clip, const Skeleton& skeleton, float time_s, SamplingCursor* cursor,
                 std::vector<glm::mat4>* local);

}  // namespace rig::detail
