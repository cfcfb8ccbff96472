#include "rig/scheme_nearest.h"

#include "rig/parallel_for.h"

namespace rig {

// Search and fill in one pass per thread, while the results are in cache.
void nearest_scheme(const SchemeInput& in, SchemeScratch* scratch, VertexWeights* w) {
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
  parallel_for(n, search_min_chunk(c.positions.size()), [&](size_t begin, size_t end) {
    nearest_one_serial(positions + begin, end - begin, c.positions, pair + begin);
    for (size_t v = begin; v < end; ++v) {
      influences[v] = {joints[pair[v].first], 1.0f};
      offsets[v + 1] = static_cast<uint32_t>(v + 1);
    }
  });
}

// The reference builds the weights in the plainest way, independently of the fast path's passes.
VertexWeights reference_nearest(const std::vector<glm::vec3>& positions, const CandidateSet& c) {
  VertexWeights w;
  w.offsets.assign(positions.size() + 1, 0);
  if (c.joints.empty()) return w;
  std::vector<NearestPair> pairs(positions.size());
  nearest_two_reference(positions.data(), positions.size(), c.positions, pairs.data());
  for (size_t v = 0; v < pairs.size(); ++v) {
    w.influences.push_back({c.joints[pairs[v].first], 1.0f});
    w.offsets[v + 1] = static_cast<uint32_t>(w.influences.size());
  }
  return w;
}

}  // namespace rig
