#include "rig/scheme_segment.h"

#include "rig/nearest_segments.h"
#include "rig/scheme_nearest.h"
#include "rig/scheme_two_bone.h"

namespace rig {

namespace {

void nearest(const glm::vec3* positions, size_t count, const CandidateSet& c, NearestPair* out) {
  nearest_segments_serial(positions, count, c, false, out);
}

void two(const glm::vec3* positions, size_t count, const CandidateSet& c, NearestPair* out) {
  nearest_segments_serial(positions, count, c, true, out);
}

std::vector<NearestPair> reference_pairs(const std::vector<glm::vec3>& positions, const CandidateSet& c, bool both) {
  std::vector<NearestPair> pairs(positions.size());
  if (!c.joints.empty()) nearest_segments_reference(positions.data(), positions.size(), c, both, pairs.data());
  return pairs;
}

}  // namespace

void nearest_segment_scheme(const SchemeInput& in, SchemeScratch* scratch, VertexWeights* out) {
  nearest_by(in, nearest, segment_search_min_chunk(*in.candidates), scratch, out);
}

void two_segment_scheme(const SchemeInput& in, SchemeScratch* scratch, VertexWeights* out) {
  inverse_distance_pairs(in, two, segment_search_min_chunk(*in.candidates), scratch, out);
}

VertexWeights reference_nearest_segment(const std::vector<glm::vec3>& positions, const CandidateSet& c) {
  return reference_nearest_of(reference_pairs(positions, c, false), c);
}

VertexWeights reference_two_segment(const std::vector<glm::vec3>& positions, const CandidateSet& c) {
  return reference_inverse_distance(reference_pairs(positions, c, true), c);
}

}  // namespace rig
