#pragma once
// Weighting schemes computed from the skeleton's bind pose: each vertex bound to its nearest
// joint, or to its two nearest joints by distance. Distances are Euclidean in model space
// (the seed project measured |offset * v|, which scaled offset matrices distort).

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "rig/mesh.h"
#include "rig/nearest_joints.h"
#include "rig/skeleton.h"
#include "rig/weights.h"

namespace rig {

// The three sources of weights a rig can be shown with.
enum class Scheme : uint8_t { kAuthored, kNearest, kTwoBone };

// Returns "authored", "nearest" or "two-bone".
const char* to_string(Scheme scheme);

// Parses the names to_string returns; returns false and leaves `out` alone otherwise.
bool parse_scheme(const std::string& name, Scheme* out);

// Which joints a computed scheme may bind to.
enum class Candidates : uint8_t {
  kBones,      // the joints the file binds vertices to (every joint when it binds none)
  kAllJoints,  // every joint of the skeleton
};

// Returns the candidate joint indices in ascending order.
std::vector<uint32_t> candidate_joints(const Skeleton& skeleton, Candidates which);

// Joint positions used by the schemes: candidates[i] sits at positions[i] (model units).
struct CandidateSet {
  std::vector<uint32_t> joints;
  std::vector<glm::vec3> positions;
};

// Builds the candidate set from the bind-time joint positions (bind_joint_positions).
CandidateSet make_candidates(const Skeleton& skeleton, Candidates which);

// Nearest: every vertex gets weight 1 on the candidate joint nearest to it; ties go to the lower
// joint index. With no candidate, every vertex gets no influence. Runs on every core with AVX2
// where available (see nearest_joints.h).
VertexWeights compute_nearest(const std::vector<glm::vec3>& positions, const CandidateSet& candidates);

// Two-bone: the two nearest candidates j1, j2 at distances d1 <= d2 get
// w1 = d2 / (d1 + d2) and w2 = d1 / (d1 + d2). A vertex on a joint gets (1, 0); equal distances
// (coincident joints included) give (0.5, 0.5); a single candidate gets weight 1. Influences
// of weight 0 are dropped, so a vertex has one or two influences, always summing to 1.
VertexWeights compute_two_bone(const std::vector<glm::vec3>& positions, const CandidateSet& candidates);

// compute_nearest and compute_two_bone through the plain one-thread scalar search: the reference
// their SIMD, multi-threaded path is tested against (same joints, same weights).
VertexWeights reference_nearest(const std::vector<glm::vec3>& positions, const CandidateSet& candidates);
VertexWeights reference_two_bone(const std::vector<glm::vec3>& positions, const CandidateSet& candidates);

// Returns the weights of `mesh` under `scheme`: a copy of the authored weights, or the computed
// ones over `candidates`.
VertexWeights compute_weights(Scheme scheme, const Mesh& mesh, const CandidateSet& candidates);

// Working memory of the computed schemes, kept between calls so that switching allocates nothing
// once the buffers have grown to the mesh.
struct SchemeScratch {
  std::vector<NearestPair> pairs;
};

// compute_weights into caller-owned storage: `out`'s and `scratch`'s vectors are reused, so a
// live switch on a loaded mesh neither allocates nor faults in fresh pages. Same results.
void compute_weights(Scheme scheme, const Mesh& mesh, const CandidateSet& candidates, SchemeScratch* scratch,
                     VertexWeights* out);

}  // namespace rig
