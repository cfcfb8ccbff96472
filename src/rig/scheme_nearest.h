#pragma once
// The nearest-joint scheme (the seed project's first): every vertex gets weight 1 on the
// candidate joint nearest to it. Distances are Euclidean in model space (the seed measured
// |offset * v|, which scaled offset matrices distort).

#include <vector>

#include <glm/glm.hpp>

#include "rig/schemes.h"

namespace rig {

// The scheme's row function (see SchemeFunction): ties go to the lower joint index; with no
// candidate, every vertex gets no influence. Runs on every core, with the widest SIMD search
// this CPU has (see nearest_joints.h).
void nearest_scheme(const SchemeInput& input, SchemeScratch* scratch, VertexWeights* out);

// The same weights through the plain one-thread scalar search: the reference the fast path is
// tested against (same joints, same weights).
VertexWeights reference_nearest(const std::vector<glm::vec3>& positions, const CandidateSet& candidates);

}  // namespace rig
