#pragma once
// An animation clip: per joint, separate translation, rotation and scale tracks, their keys
// stored flat (one time array for every channel, one value array per channel) so that sampling
// walks contiguous arrays, and tracks with equal times or one value share storage.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace rig {

// What a channel shows before its first key or after its last (Assimp's aiAnimBehaviour).
enum class Extrapolation : uint8_t {
  kDefault,   // the file says nothing; sampled like kConstant (see sampler.h for why)
  kConstant,  // hold the first / last key
  kLinear,    // continue the slope of the first / last two keys
  kRepeat,    // repeat the channel's key range
};

// How values between two keys are found. Assimp reports every channel as linear; glTF files
// state the mode per sampler, which the glTF reader restores.
enum class Interpolation : uint8_t { kLinear, kStep, kCubicSpline };

// One channel's keys: `count` key times, contiguous in Clip::key_times_s from times_first, and
// their values in the channel's value array from values_first. count 0 means the channel is not
// animated and the joint's rest component is used. Tracks whose times are equal bit for bit may
// share one time range (rig::share_keys), and a track whose keys all hold one value (and, for a
// cubic spline, one in- and one out-tangent) may store it once (`constant`): count and the times
// stay the file's, and every key k reads value value_index(k). Read keys only through
// time_index / value_index (or Clip::times_s), never by adding k to a first index by hand.
struct Track {
  uint32_t values_first = 0;  // the first key's value (and tangents) in the channel's arrays
  uint32_t count = 0;         // the keys, as the file has them
  uint32_t times_first = 0;   // the first key's time in Clip::key_times_s
  Interpolation interpolation = Interpolation::kLinear;
  uint8_t constant = 0;  // 1: one stored value (and tangent pair) serves every key; 0 or 1 only

  // The index of key k's time (k < count) in Clip::key_times_s.
  uint32_t time_index(uint32_t k) const { return times_first + k; }
  // The index of key k's value (k < count) in the channel's value and tangent arrays.
  uint32_t value_index(uint32_t k) const { return constant ? values_first : values_first + k; }
  // The values this track stores: 1 for a constant track, else count.
  uint32_t value_count() const { return constant && count > 0 ? 1u : count; }
};

// The three channels of a joint, in the order of JointChannels' tracks.
enum class Channel : uint8_t { kTranslation, kRotation, kScale };
inline constexpr int kChannelCount = 3;

// Returns "translation", "rotation" or "scale".
const char* to_string(Channel channel);

// The three tracks of one joint. Extrapolation is per joint as in Assimp's aiNodeAnim.
struct JointChannels {
  Track translation, rotation, scale;
  Extrapolation pre = Extrapolation::kDefault;
  Extrapolation post = Extrapolation::kDefault;
  bool animated() const { return translation.count + rotation.count + scale.count > 0; }
  // The track of `channel`.
  const Track& track(Channel channel) const {
    return channel == Channel::kTranslation ? translation : channel == Channel::kRotation ? rotation : scale;
  }
  Track& track(Channel channel) {
    return channel == Channel::kTranslation ? translation : channel == Channel::kRotation ? rotation : scale;
  }
};

// One animation. Key times are in seconds from the clip start, ascending within each track
// (the loader sorts and reports unsorted input). joints has one entry per skeleton joint.
struct Clip {
  std::string name;
  double duration_ticks = 0.0;
  double ticks_per_second_raw = 0.0;  // as the file gives it; 0 means "not given"
  double ticks_per_second = 25.0;     // effective: the raw value, or 25 when it is not given
  float duration_s = 0.0f;

  std::vector<JointChannels> joints;
  // Every track's key times in seconds, of every channel: a track's are key_times_s[times_first
  // .. times_first + count), ascending. Tracks may share a range (rig::share_keys).
  std::vector<float> key_times_s;
  std::vector<glm::vec3> translation_values;  // model units
  std::vector<glm::quat> rotation_values;     // unit quaternions
  std::vector<glm::vec3> scale_values;
  // Cubic-spline tangents (glTF): either empty or as long as the channel's value array; a
  // kCubicSpline track's key k has its in- and out-tangent, in units per second, at
  // value_index(k). Zeros for the other tracks.
  std::vector<glm::vec3> translation_in_tangents, translation_out_tangents;
  std::vector<glm::quat> rotation_in_tangents, rotation_out_tangents;
  std::vector<glm::vec3> scale_in_tangents, scale_out_tangents;

  // The `track.count` key times (seconds, ascending) of `track`, one of this clip's tracks.
  const float* times_s(const Track& track) const { return key_times_s.data() + track.times_first; }

  // Appends a track of `count` keys, times in seconds (ascending) and values, to the end of
  // the key arrays, sharing nothing, and returns it for a JointChannels. `channel` says which
  // value array; a rotation track takes rotation_values, translation and scale vec3 ones.
  // Allocates; the clip's tangent arrays, when not empty, grow with zeros alongside.
  Track append_track(Channel channel, const float* times_s, const glm::vec3* values, uint32_t count,
                     Interpolation interpolation = Interpolation::kLinear);
  Track append_track(const float* times_s, const glm::quat* values, uint32_t count,
                     Interpolation interpolation = Interpolation::kLinear);

  // Number of joints with at least one animated track.
  int channel_count() const;
  // Number of tracks with keys that use `mode`.
  int track_count(Interpolation mode) const;
};

// Rewrites the key arrays of `clip` (which must validate) so that tracks whose key times are
// equal bit for bit, of any channel, share one range of key_times_s, and a track of two keys or
// more whose values (and, when the clip has tangents, in- and out-tangents) are each equal bit
// for bit to its first key's is stored once (Track::constant). Key counts, times and every value
// any key reads stay as they were, so sampling gives the same bits at every time; arrays no track
// uses any more are dropped. Idempotent. Allocates.
void share_keys(Clip* clip);

// Returns "linear", "step" or "cubic spline".
const char* to_string(Interpolation mode);

// Returns the effective ticks per second for a raw value: the value itself when it is finite
// and positive, else 25 (what Assimp's own viewer assumes).
double effective_ticks_per_second(double raw);

// Returns an empty string when the clip has `joint_count` joint entries, every track's times and
// values lie inside the key arrays (constant 0 or 1), key times ascend and are finite, and
// each channel's two tangent arrays are both empty or both as long as its value array (cubic
// tracks need them); else the problem.
std::string validate(const Clip& clip, int joint_count);

}  // namespace rig
