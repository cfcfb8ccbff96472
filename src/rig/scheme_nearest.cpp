#include "rig/scheme_nearest.h"

#include "rig/parallel_for.h"

namespace rig {

namespace {

void joint_nearest(const glm::vec3* positions, size_t count, const CandidateSet& c, NearestPair* out) {
  nearest_one_serial(positions, count, c.positions, out);
}

}  // namespace

void nearest_scheme(const SchemeInput& in, SchemeScratch* scratch, VertexWeights* w) {
  nearest_by(in, joint_nearest, search_min_chunk(in.candidates->positions.size()), scratch, w);
}

// Search and fill in one pass per thread, while the results are in cache.
void nearest_by(const SchemeInput& in, NearestSearch search, size_t min_chunk, SchemeScratch* scratch,
                VertexWeights* w) {
  const size_t n = in.count;
  const CandidateSet& c = *in.candidates;
  if (no_candidates(in, w)) return;
  std::vector<NearestPair>& pairs = scratch->pairs;
  pairs.resize(n);
  w->offsets.resize(n + 1);
  w->influences.resize(n);
  w->offsets[0] = 0;
  // Raw pointers into the buffers: the fill loop then keeps them in registers instead of reloading
  // each vector's data through the references a store to it might alias.
  const glm::vec3* positions = in.positions;
  NearestPair* pair = pairs.data();
  const uint32_t* joints = c.joints.data();
  Influence* influences = w->influences.data();
  uint32_t* offsets = w->offsets.data();
  parallel_for(n, min_chunk, [&](size_t begin, size_t end) {
    search(positions + begin, end - begin, c, pair + begin);
    for (size_t v = begin; v < end; ++v) {
      influences[v] = {joints[pair[v].first], 1.0f};
      offsets[v + 1] = static_cast<uint32_t>(v + 1);
    }
  });
}

// The reference builds the weights in the plainest way, independently of the fast path's passes.
VertexWeights reference_nearest(const std::vector<glm::vec3>& positions, const CandidateSet& c) {
  std::vector<NearestPair> pairs(positions.size());
  if (!c.joints.empty()) nearest_two_reference(positions.data(), positions.size(), c.positions, pairs.data());
  return reference_nearest_of(pairs, c);
}

VertexWeights reference_nearest_of(const std::vector<NearestPair>& pairs, const CandidateSet& c) {
  VertexWeights w;
  w.offsets.assign(pairs.size() + 1, 0);
  if (c.joints.empty()) return w;
  for (size_t v = 0; v < pairs.size(); ++v) {
    w.influences.push_back({c.joints[pairs[v].first], 1.0f});
    w.offsets[v + 1] = static_cast<uint32_t>(w.influences.size());
  }
  return w;
}

}  // namespace rig
