#pragma once
// Comparing a rig with the rig read back from an export of it: joints by name and structure,
// clips and durations, and posed vertices at five times per clip.

#include <string>
#include <vector>

#include "rig/rig.h"

namespace rig_compare {

// How the read-back rig is expected to differ from the original.
struct Expectations {
  // The name each original joint has in the read-back rig (one per original joint).
  std::vector<std::string> joint_names;
  // When > 0, the original is posed with each vertex's influences cut to this many (the largest,
  // rig::keep_largest_influences), as the format keeps no more.
  int max_influences = 0;
  float duration_tolerance_s = 1e-6f;
  float vertex_tolerance = 1e-4f;  // a share of the original's bounding-box diagonal
};

// The outcome: an empty `problem` when the rigs match, else the first mismatch found. The worst
// errors seen are kept for the test's output.
struct Result {
  std::string problem;
  float worst_duration_s = 0.0f;
  float worst_vertex = 0.0f;  // a share of the diagonal
  int poses_compared = 0;
};

// Compares `back` (read from an export of `original`) with `original`:
// - every original joint is found in `back` under its expected name; joints of one name are
//   told apart by their parents; `back` may have more joints (a scene root, a mesh holder), but
//   each matched joint's nearest matched ancestor must be its original parent's match;
// - `back` has as many clips, each as long within the tolerance (by index);
// - `back` has as many meshes with as many triangles (by index), each with the original's colour
//   (RGBA within 1e-5) where it has one. Vertices are matched through
//   the triangles (corner k of one is corner k of the other), since some writers and readers
//   merge identical vertices (glTF) or give every corner its own (Collada, FBX); matched bind
//   positions must agree;
// - skinned with the authored weights (rig::skin_linear_blend) at 0, 1/4, 1/2, 3/4 and all of
//   each clip's duration (or in the rest pose when there are no clips), every matched corner's
//   vertex lands within vertex_tolerance x the original's bounding-box diagonal.
Result compare(const rig::Rig& original, const rig::Rig& back, const Expectations& expect);

}  // namespace rig_compare
