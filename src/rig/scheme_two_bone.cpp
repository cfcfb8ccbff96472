#include "rig/scheme_two_bone.h"

#include <cmath>

#include "rig/parallel_for.h"

namespace rig {

namespace {

void joint_pairs(const glm::vec3* positions, size_t count, const CandidateSet& c, NearestPair* out) {
  nearest_two_serial(positions, count, c.positions, out);
}

}  // namespace

void two_bone_scheme(const SchemeInput& in, SchemeScratch* scratch, VertexWeights* w) {
  inverse_distance_pairs(in, joint_pairs, search_min_chunk(in.candidates->positions.size()), scratch, w);
}

// Search, shares and counts in one pass per thread, a prefix sum, then the fill on every core.
void inverse_distance_pairs(const SchemeInput& in, PairSearch search, size_t min_chunk, SchemeScratch* scratch,
                            VertexWeights* w) {
  const size_t n = in.count;
  const CandidateSet& c = *in.candidates;
  if (no_candidates(in, w)) return;
  std::vector<NearestPair>& pairs = scratch->pairs;
  pairs.resize(n);
  w->offsets.resize(n + 1);
  w->offsets[0] = 0;
  const bool single = c.joints.size() == 1;
  // d1, d2 become the weights w1, w2 (w2 = 0 when the vertex keeps one influence).
  // Raw pointers: the loops keep them in registers (see scheme_nearest.cpp).
  const glm::vec3* positions = in.positions;
  NearestPair* pair = pairs.data();
  uint32_t* offsets = w->offsets.data();
  parallel_for(n, min_chunk, [&](size_t begin, size_t end) {
    search(positions + begin, end - begin, c, pair + begin);
    for (size_t v = begin; v < end; ++v) {
      NearestPair& q = pair[v];
      if (single || !std::isfinite(q.d1) || !std::isfinite(q.d2)) {
        q.d1 = 1.0f;
        q.d2 = 0.0f;
      } else {
        const float a = std::sqrt(q.d1), b = std::sqrt(q.d2);
        const float sum = a + b;
        q.d1 = sum > 0.0f ? b / sum : 0.5f;
        q.d2 = 1.0f - q.d1;
      }
      offsets[v + 1] = q.d2 > 0.0f ? 2u : 1u;
    }
  });
  for (size_t v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
  w->influences.resize(offsets[n]);
  Influence* influences = w->influences.data();
  const uint32_t* joints = c.joints.data();
  parallel_for(n, 8192, [&](size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) {
      const NearestPair& q = pair[v];
      Influence* out = influences + offsets[v];
      out[0] = {joints[q.first], q.d1};
      if (q.d2 > 0.0f) out[1] = {joints[q.second], q.d2};
    }
  });
}

// The reference builds the weights in the plainest way, independently of the fast path's passes.
VertexWeights reference_two_bone(const std::vector<glm::vec3>& positions, const CandidateSet& c) {
  std::vector<NearestPair> pairs(positions.size());
  if (!c.joints.empty()) nearest_two_reference(positions.data(), positions.size(), c.positions, pairs.data());
  return reference_inverse_distance(pairs, c);
}

VertexWeights reference_inverse_distance(const std::vector<NearestPair>& pairs, const CandidateSet& c) {
  VertexWeights w;
  w.offsets.assign(pairs.size() + 1, 0);
  if (c.joints.empty()) return w;
  for (size_t v = 0; v < pairs.size(); ++v) {
    const NearestPair& q = pairs[v];
    if (c.joints.size() == 1 || !std::isfinite(q.d1) || !std::isfinite(q.d2)) {
      w.influences.push_back({c.joints[q.first], 1.0f});
    } else {
      const float a = std::sqrt(q.d1), b = std::sqrt(q.d2);
      const float w1 = a + b > 0.0f ? b / (a + b) : 0.5f;
      w.influences.push_back({c.joints[q.first], w1});
      if (1.0f - w1 > 0.0f) w.influences.push_back({c.joints[q.second], 1.0f - w1});
    }
    w.offsets[v + 1] = static_cast<uint32_t>(w.influences.size());
  }
  return w;
}

}  // namespace rig
