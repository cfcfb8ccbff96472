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
struct CandidateSet {
  std::vector<uint32_t> joints;
  std::vector<glm::vec3> positions;
};

// Builds the candidate set from the bind-time joint positions (bind_joint_positions). Allocates.
CandidateSet make_candidates(const Skeleton& skeleton, Candidates which);

}  // namespace rig
