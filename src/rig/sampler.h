#pragma once
// Sampling a clip at a time: per joint and channel, find the keys around the time, the factor
// between them and the interpolated value; optionally report every step for the inspector.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "rig/clip.h"
#include "rig/sampling_lanes.h"
#include "rig/skeleton.h"
#include "rig/transform.h"

namespace rig {

// Maps a playback time in seconds to clip time: wrapped into [0, duration) when looping
// (negative times wrap too), clamped to [0, duration] otherwise. A clip of zero or non-finite
// duration, or a non-finite time, gives 0.
float clip_time(const Clip& clip, float time_s, bool loop);

// Remembers, per joint and channel, the key segment used last, so that forward playback finds
// its keys in O(1) per channel; any other jump falls back to a binary search. Sized by reset().
struct SamplingCursor {
  std::vector<uint32_t> translation, rotation, scale;  // key index within the track, per joint
  SamplingLanes lanes;  // the four-joint fast path's cached segments
  // Sizes the cursor for `clip` on `skeleton` (allocates) and points every channel at its first
  // key. `clip` must have one entry per joint of `skeleton`.
  void reset(const Clip& clip, const Skeleton& skeleton);
};

// How a channel's value was obtained.
enum class SampleMethod : uint8_t {
  kRest,          // the channel has no keys: the joint's rest component
  kSingleKey,     // one key: its value at every time
  kHoldFirst,     // before the first key, holding it (constant or default extrapolation)
  kHoldLast,      // after the last key, holding it
  kExtrapolate,   // before the first or after the last key, continuing the end slope
  kStep,          // the key before, unchanged until the next key
  kLinear,        // linear blend of the keys before and after (translation, scale)
  kSlerp,         // spherical linear blend along the shortest arc (rotation)
  kCubicSpline,   // glTF cubic Hermite spline through the keys with their tangents
};

// Returns a short lowercase name for a method ("slerp", "hold first", ...).
const char* to_string(SampleMethod method);

// Everything one channel's sample did. Vectors are stored in xyz; rotations as (x, y, z, w).
// Key indices are within the track (0 = the track's first key), -1 where there is none.
struct ChannelProbe {
  SampleMethod method = SampleMethod::kRest;
  int key_before = -1, key_after = -1;
  float time_before_s = 0.0f, time_after_s = 0.0f;
  float sample_time_s = 0.0f;  // the time actually looked up (after repeat extrapolation)
  glm::vec4 value_before{0.0f}, value_after{0.0f};
  float factor_raw = 0.0f;  // (t - t_before) / (t_after - t_before), may leave [0,1]
  float factor = 0.0f;      // the factor used by the blend, clamped to [0,1] except when extrapolating
  bool negated = false;     // rotation only: the second key was negated to take the shorter arc
  glm::vec4 result{0.0f};
};

// The three channel probes of one joint and the local transform they make.
struct JointProbe {
  bool animated = false;
  ChannelProbe translation, rotation, scale;
  Transform local;
};

// Samples every joint of `skeleton` at clip time `time_s` (see clip_time) and writes local
// matrices into `local` (joint_count() entries, caller-owned, not resized): animated joints get
// T*R*S of their sampled channels (missing channels from rest_trs), other joints their rest_local.
// `cursor` must have been reset for this clip. Allocates nothing.
//
// Before the first or after the last key, kDefault is sampled like kConstant: importers (Collada,
// FBX, glTF) leave kDefault on every channel, and snapping to the rest pose outside the key range
// is what no exporter means; Assimp's own viewer also holds the end keys.
void sample_clip(const Clip& clip, const Skeleton& skeleton, float time_s, SamplingCursor* cursor,
                 std::vector<glm::mat4>* local);

// Samples one joint like sample_clip and reports every step. Uses a binary search, no cursor.
JointProbe probe_joint(const Clip& clip, const Skeleton& skeleton, int joint, float time_s);

// Spherical linear interpolation from a to b along the shorter arc: b is negated when
// dot(a, b) < 0 (reported through `negated` when non-null), nearly parallel keys fall back to a
// normalised lerp, and the result is normalised. t outside [0,1] extrapolates along the arc.
glm::quat slerp_shortest(const glm::quat& a, const glm::quat& b, float t, bool* negated = nullptr);

}  // namespace rig
