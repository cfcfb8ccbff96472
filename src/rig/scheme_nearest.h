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

// A search for the nearest candidate of `count` positions (nearest_one_serial's results: only
// first and d1 are read), run by nearest_by on each thread's share of the vertices.
using NearestSearch = void (*)(const glm::vec3* positions, size_t count, const CandidateSet& candidates,
                               NearestPair* out);

// nearest_scheme's weights from another measure of nearness (the segment schemes'): weight 1 on
// the candidate `search` finds. Splits the vertices over every core in chunks of at least
// `min_chunk`.
void nearest_by(const SchemeInput& input, NearestSearch search, size_t min_chunk, SchemeScratch* scratch,
                VertexWeights* out);

// The same weights through the plain one-thread scalar search: the reference the fast path is
// tested against (same joints, same weights).
VertexWeights reference_nearest(const std::vector<glm::vec3>& positions, const CandidateSet& candidates);

// The reference's weights from the pairs of any search (one per vertex): weight 1 on each
// vertex's first candidate, built the plainest way. No influence when there is no candidate.
VertexWeights reference_nearest_of(const std::vector<NearestPair>& pairs, const CandidateSet& candidates);

}  // namespace rig
