#pragma once
// The segment schemes (issue 13): the distance from a vertex to a candidate is to its bone
// segments (rig/candidates.h: joint to child joint; a leaf continues its parent's bone) instead
// of to the joint's point, so the middle of a long bone binds to that bone, not to whichever joint
// point is nearer. Nearest segment with weight 1, and the two nearest segments' joints weighted
// by inverse distance as two-bone weights them.

#include <vector>

#include <glm/glm.hpp>

#include "rig/schemes.h"

namespace rig {

// The row functions (see SchemeFunction), through rig::nearest_segments_serial on every core:
// weight 1 on the candidate with the nearest segment; or the two nearest by segment, shared as
// two_bone_scheme shares them (a vertex on a segment gets weight 1 on its joint). Ties go to the
// lower candidate index; no candidate gives no influence.
void nearest_segment_scheme(const SchemeInput& input, SchemeScratch* scratch, VertexWeights* out);
void two_segment_scheme(const SchemeInput& input, SchemeScratch* scratch, VertexWeights* out);

// The same weights through the plain one-thread scalar search: the references the fast paths are
// tested against (same joints, same weights).
VertexWeights reference_nearest_segment(const std::vector<glm::vec3>& positions, const CandidateSet& candidates);
VertexWeights reference_two_segment(const std::vector<glm::vec3>& positions, const CandidateSet& candidates);

}  // namespace rig
