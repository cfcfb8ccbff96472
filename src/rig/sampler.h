#pragma once
// Sampling a clip at a time: per joint and channel, find the keys around the time, the factor
// between them and the interpolated value, reported step by step for the inspector. Playback
// samples through rig::Pose, whose cache and fast path are private (rig/detail/).

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "rig/clip.h"
#include "rig/skeleton.h"
#include "rig/transform.h"

namespace rig {

// Maps a playback time in seconds to clip time: wrapped into [0, duration) when looping
// (negative times wrap too), clamped to [0, duration] otherwise. A clip of zero or non-finite
// duration, or a non-finite time, gives 0.
float clip_time(const Clip& clip, float time_s, bool loop);

// How a channel's value was obtained.
enum class SampleMethod : uint8_t {
  kRest,         // the channel has no keys: the joint's rest component
  kSingleKey,    // one key: its value at every time
  kHoldFirst,    // before the first key, holding it (constant or default extrapolation)
  kHoldLast,     // after the last key, holding it
  kExtrapolate,  // before the first or after the last key, continuing the end slope
  kStep,         // the key before, unchanged until the next key
  kLinear,       // linear blend of the keys before and after (translation, scale)
  kSlerp,        // spherical linear blend along the shortest arc (rotation)
  kCubicSpline,  // glTF cubic Hermite spline through the keys with their tangents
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
  // The probe of `c`.
  const ChannelProbe& channel(Channel c) const {
    return c == Channel::kTranslation ? translation : c == Channel::kRotation ? rotation : scale;
  }
};

// Samples joint `joint` of `skeleton` in `clip` at clip time `time_s` (seconds, see clip_time)
// as rig::Pose::evaluate does (equal to float rounding), and reports every step. Uses a binary search, no cache;
// a joint index outside the skeleton or the clip gives a default JointProbe (not animated).
// Before the first or after the last key, kDefault is sampled like kConstant: importers (Collada,
// FBX, glTF) leave kDefault on every channel, and snapping to the rest pose outside the key range
// is what no exporter means; Assimp's own viewer also holds the end keys.
JointProbe probe_joint(const Clip& clip, const Skeleton& skeleton, int joint, float time_s);

// Spherical linear interpolation from a to b along the shorter arc: b is negated when
// dot(a, b) < 0 (reported through `negated` when non-null), nearly parallel keys fall back to a
// normalised lerp, and the result is normalised. t outside [0,1] extrapolates along the arc.
glm::quat slerp_shortest(const glm::quat& a, const glm::quat& b, float t, bool* negated = nullptr);

}  // namespace rig
