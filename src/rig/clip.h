#pragma once
// An animation clip: per joint, separate translation, rotation and scale keys with their own
// times, stored flat so that sampling walks contiguous arrays.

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

// A range of keys in one of the clip's key arrays. count 0 means the channel is not animated and
// the joint's rest component is used.
struct Track {
  uint32_t first = 0;
  uint32_t count = 0;
  Interpolation interpolation = Interpolation::kLinear;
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
  std::vector<float> translation_times_s;
  std::vector<glm::vec3> translation_values;  // model units
  std::vector<float> rotation_times_s;
  std::vector<glm::quat> rotation_values;  // unit quaternions
  std::vector<float> scale_times_s;
  std::vector<glm::vec3> scale_values;
  // Cubic-spline tangents (glTF): for a kCubicSpline track, entries first..first+count hold the
  // in- and out-tangent of each key in units per second. Empty for other tracks.
  std::vector<glm::vec3> translation_in_tangents, translation_out_tangents;
  std::vector<glm::quat> rotation_in_tangents, rotation_out_tangents;
  std::vector<glm::vec3> scale_in_tangents, scale_out_tangents;

  // The key times (seconds) of every track of `channel`; a track's keys are
  // times_s(channel)[track.first .. track.first + track.count).
  const std::vector<float>& times_s(Channel channel) const {
    return channel == Channel::kTranslation ? translation_times_s
           : channel == Channel::kRotation  ? rotation_times_s
                                            : scale_times_s;
  }

  // Number of joints with at least one animated track.
  int channel_count() const;
  // Number of tracks with keys that use `mode`.
  int track_count(Interpolation mode) const;
};

// Returns "linear", "step" or "cubic spline".
const char* to_string(Interpolation mode);

// Returns the effective ticks per second for a raw value: the value itself when it is finite
// and positive, else 25 (what Assimp's own viewer assumes).
double effective_ticks_per_second(double raw);

// Returns an empty string when the clip has `joint_count` joint entries, every track lies inside
// its key arrays, key times ascend and are finite, and tangent arrays match; else the problem.
std::string validate(const Clip& clip, int joint_count);

}  // namespace rig
