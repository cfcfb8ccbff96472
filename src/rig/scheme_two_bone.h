#pragma once
// The two-bone scheme (the seed project's second): each vertex bound to its two nearest
// candidate joints, weighted by inverse distance.

#include <vector>

#include <glm/glm.hpp>

#include "rig/schemes.h"

namespace rig {

// The scheme's row function (see SchemeFunction): the two nearest candidates j1, j2 at
// distances d1 <= d2 get w1 = d2 / (d1 + d2) and w2 = d1 / (d1 + d2). A vertex on a joint gets
// (1, 0); equal distances (coincident joints included) give (0.5, 0.5); a single candidate gets
// weight 1. Influences of weight 0 are dropped, so a vertex has one or two influences, always
// summing to 1; with no candidate it has none. Runs on every core with the widest SIMD search.
void two_bone_scheme(const SchemeInput& input, SchemeScratch* scratch, VertexWeights* out);

// A search for the two nearest candidates of `count` positions (nearest_two_serial's results),
// run by inverse_distance_pairs on each thread's share of the vertices.
using PairSearch = void (*)(const glm::vec3* positions, size_t count, const CandidateSet& candidates, NearestPair* out);

// two_bone_scheme's weights from another measure of nearness (the segment schemes'): the two
// nearest candidates by `search`, their squared distances turned into the shares above. Splits
// the vertices over every core in chunks of at least `min_chunk`.
void inverse_distance_pairs(const SchemeInput& input, PairSearch search, size_t min_chunk, SchemeScratch* scratch,
                            VertexWeights* out);

// The same weights through the plain one-thread scalar search: the reference the fast path is
// tested against (same joints, same weights).
VertexWeights reference_two_bone(const std::vector<glm::vec3>& positions, const CandidateSet& candidates);

// The reference's weights from the pairs of any search (one per vertex): the shares above,
// built the plainest way. No influence anywhere when there is no candidate.
VertexWeights reference_inverse_distance(const std::vector<NearestPair>& pairs, const CandidateSet& candidates);

}  // namespace rig
