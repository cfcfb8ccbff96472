#pragma once
// The search of the segment schemes: for every vertex, the nearest and second-nearest candidate
// joints by squared distance to their bone segments (CandidateSet's segments, in bind pose), a
// candidate's distance being that of its nearest segment. An AVX-512 or AVX2 + FMA path (chosen at run time) and
// the plain loop it must agree with exactly.

#include <cstddef>

#include <glm/glm.hpp>

#include "rig/candidates.h"
#include "rig/nearest_joints.h"

namespace rig {

// Fills out[v] for each of the `count` positions against the segments of `candidates` (at least
// one candidate). Results as nearest_two's: candidate indices, squared distances, ties to the
// lower candidate index, second == first and d2 = +inf with one candidate; with `two` false only
// first and d1 are meaningful. The distance to a segment from a to a + axis is |p - (a + t axis)|^2
// with t = clamp(dot(p - a, axis) / dot(axis, axis), 0, 1) (t = 0 for a segment of length 0),
// the dot products and the remainder fused in one order, so both implementations pick the same
// joints bit for bit. A
// candidate set without segments (built by hand, not by make_candidates) measures to the joint
// points. On the calling thread; `out` holds `count` entries.
void nearest_segments_serial(const glm::vec3* positions, size_t count, const CandidateSet& candidates, bool two,
                             NearestPair* out);

// The same with a plain scalar loop: the reference the fast path is tested against.
void nearest_segments_reference(const glm::vec3* positions, size_t count, const CandidateSet& candidates, bool two,
                                NearestPair* out);

// The vertices per thread below which splitting the search is not worth a worker's wake-up.
size_t segment_search_min_chunk(const CandidateSet& candidates);

}  // namespace rig
