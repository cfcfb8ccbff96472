#pragma once
// Rewriting a clip as plain linear keys, the only kind Assimp's exporters can write: step and
// cubic-spline tracks, extrapolation and a duration past the last key become keys that play the
// same way under linear (slerp for rotations) interpolation.

#include "rig/clip.h"
#include "rig/skeleton.h"

namespace rig {

// What an exporter needs of the keys beyond their being linear.
struct LinearBakeOptions {
  // Key translation, rotation and scale of each animated joint at the same times (the union of
  // its tracks' times), each track filled in from the joint's sampled value. Collada's exporter
  // writes one matrix per key and FBX's importer interpolates Euler angles between the times of
  // other tracks, so both need it; tracks the clip does not animate then hold the rest value.
  bool shared_times = false;
  // Animate at least this many joints (fewer only when the skeleton has fewer), adding joints
  // that hold their rest transform: a clip with no channel is dropped by exporters, and Assimp's
  // Collada reader merges clips of one channel each into a single clip.
  int min_channels = 1;
};

// Returns `clip` (of `skeleton`) with every track linear and no tangents, sampling the original
// through rig::probe_joint at every key it writes, so that the result plays like the original:
// - a linear track keeps its keys;
// - a step track gets, before each key, a key holding the previous value a thousandth of the
//   interval earlier (at least a few float steps), so it jumps within that sliver;
// - a cubic-spline track is split at the midpoints of its intervals until linear interpolation
//   stays within 1e-5 (relative to the track's largest value; 1e-5 rad for rotations) of the
//   curve at the quarter points, at most 1024 pieces per interval;
// - extrapolation is written out: linear as keys at 0 and at the duration, repeat as copies of
//   the keys every period across the clip (at most 1000) with keys either side of each seam;
// - when no key reaches the duration, one joint gets a key at the duration holding its value, so
//   that formats whose clip length is their last key keep the length.
// Name, duration and ticks per second are kept. The clip must be valid for the skeleton
// (rig::validate); key times outside [0, duration] are kept as they are.
Clip bake_linear_clip(const Clip& clip, const Skeleton& skeleton, const LinearBakeOptions& options);

}  // namespace rig
