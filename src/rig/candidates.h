#pragma once
// The joints a computed weighting scheme may bind vertices to, with their bind-pose positions.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "rig/skeleton.h"

namespace rig {

// Which joints a computed scheme may bind to.
enum class Candidates : uint8_t {
  kBones,      // the joints the file binds vertices to (every joint when it binds none)
  kAllJoints,  // every joint of the skeleton
};

// Returns "bones" or "all".
const char* to_string(Candidates candidates);

// Returns the candidate joint indices in ascending order (empty only for an empty skeleton).
std::vector<uint32_t> candidate_joints(const Skeleton& skeleton, Candidates which);

// Joint positions used by the schemes: candidates[i] sits at positions[i] (model units).
//
// Each candidate also owns the bone segments the segment schemes measure to, in bind pose:
// segments segment_first[i] .. segment_first[i + 1] - 1 (at least one per candidate), each from
// segment_start[s] (the joint) along segment_axis[s] (start + axis is the segment's other end).
// A joint's segments run to each of its child joints that lies elsewhere; a joint without one
// (a leaf) gets one segment that continues its parent's bone, as long as that bone; a lone
// joint, or one whose parent lies on it, gets a segment of length 0 (its point).
struct CandidateSet {
  std::vector<uint32_t> joints;
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> segment_first;  // joints.size() + 1 entries
  std::vector<glm::vec3> segment_start, segment_axis;
};

// Builds the candidate set from the bind-time joint positions (bind_joint_positions). Allocates.
CandidateSet make_candidates(const Skeleton& skeleton, Candidates which);

}  // namespace rig
