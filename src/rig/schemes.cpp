#include "rig/schemes.h"

#include "rig/nearest_joints.h"
#include "rig/parallel_for.h"

#include <cmath>
#include <limits>

namespace rig {

const char* to_string(Scheme s) {
  switch (s) {
    case Scheme::kAuthored:
      return "authored";
    case Scheme::kNearest:
      return "nearest";
    case Scheme::kTwoBone:
      return "two-bone";
  }
  return "?";
}

bool parse_scheme(const std::string& name, Scheme* out) {
  for (Scheme s : {Scheme::kAuthored, Scheme::kNearest, Scheme::kTwoBone}) {
    if (name == to_string(s)) {
      *out = s;
      return true;
    }
  }
  return false;
}

std::vector<uint32_t> candidate_joints(const Skeleton& skeleton, Candidates which) {
  std::vector<uint32_t> out;
  const int n = skeleton.joint_count();
  if (which == Candidates::kBones)
    for (int j = 0; j < n; ++j)
      if (skeleton.is_bone(j)) out.push_back(static_cast<uint32_t>(j));
  if (out.empty())
    for (int j = 0; j < n; ++j) out.push_back(static_cast<uint32_t>(j));
  return out;
}

CandidateSet make_candidates(const Skeleton& skeleton, Candidates which) {
  CandidateSet c;
  c.joints = candidate_joints(skeleton, which);
  const std::vector<glm::vec3> all = bind_joint_positions(skeleton);
  c.positions.reserve(c.joints.size());
  for (uint32_t j : c.joints) c.positions.push_back(all[j]);
  return c;
}

namespace {

void empty_into(size_t n, VertexWeights* w) {
  w->offsets.assign(n + 1, 0);
  w->influences.clear();
}

// Search and fill in one pass per thread, while the results are in cache.
void nearest_into(const glm::vec3* positions, std::vector<NearestPair>& pairs, const CandidateSet& c,
                  VertexWeights* w) {
  const size_t n = pairs.size();
  w->offsets.resize(n + 1);
  w->influences.resize(n);
  w->offsets[0] = 0;
  parallel_for(n, search_min_chunk(c.positions.size()), [&](size_t begin, size_t end) {
    nearest_one_serial(positions + begin, end - begin, c.positions, pairs.data() + begin);
    for (size_t v = begin; v < end; ++v) {
      w->influences[v] = {c.joints[pairs[v].first], 1.0f};
      w->offsets[v + 1] = static_cast<uint32_t>(v + 1);
    }
  });
}

// Finds each vertex's two nearest candidates and turns them into inverse-distance shares: search,
// shares and counts in one pass per thread, a prefix sum, then the fill on every core.
void two_bone_into(const glm::vec3* positions, std::vector<NearestPair>& pairs, const CandidateSet& c,
                   VertexWeights* w) {
  const size_t n = pairs.size();
  w->offsets.resize(n + 1);
  w->offsets[0] = 0;
  const bool single = c.joints.size() == 1;
  // d1, d2 become the weights w1, w2 (w2 = 0 when the vertex keeps one influence).
  parallel_for(n, search_min_chunk(c.positions.size()), [&](size_t begin, size_t end) {
    nearest_two_serial(positions + begin, end - begin, c.positions, pairs.data() + begin);
    for (size_t v = begin; v < end; ++v) {
      NearestPair& q = pairs[v];
      if (single || !std::isfinite(q.d1) || !std::isfinite(q.d2)) {
        q.d1 = 1.0f;
        q.d2 = 0.0f;
      } else {
        const float a = std::sqrt(q.d1), b = std::sqrt(q.d2);
        const float sum = a + b;
        q.d1 = sum > 0.0f ? b / sum : 0.5f;
        q.d2 = 1.0f - q.d1;
      }
      w->offsets[v + 1] = q.d2 > 0.0f ? 2u : 1u;
    }
  });
  for (size_t v = 0; v < n; ++v) w->offsets[v + 1] += w->offsets[v];
  w->influences.resize(w->offsets[n]);
  parallel_for(n, 8192, [&](size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) {
      const NearestPair& q = pairs[v];
      Influence* out = w->influences.data() + w->offsets[v];
      out[0] = {c.joints[q.first], q.d1};
      if (q.d2 > 0.0f) out[1] = {c.joints[q.second], q.d2};
    }
  });
}

// The one path of both computed schemes: search and weights into caller-owned storage.
void computed_into(Scheme scheme, const std::vector<glm::vec3>& positions, const CandidateSet& c,
                   SchemeScratch* scratch, VertexWeights* out) {
  if (c.joints.empty()) {
    empty_into(positions.size(), out);
    return;
  }
  scratch->pairs.resize(positions.size());
  if (scheme == Scheme::kNearest) {
    nearest_into(positions.data(), scratch->pairs, c, out);
  } else {
    two_bone_into(positions.data(), scratch->pairs, c, out);
  }
}

}  // namespace

VertexWeights compute_nearest(const std::vector<glm::vec3>& positions, const CandidateSet& c) {
  SchemeScratch scratch;
  VertexWeights w;
  computed_into(Scheme::kNearest, positions, c, &scratch, &w);
  return w;
}

VertexWeights compute_two_bone(const std::vector<glm::vec3>& positions, const CandidateSet& c) {
  SchemeScratch scratch;
  VertexWeights w;
  computed_into(Scheme::kTwoBone, positions, c, &scratch, &w);
  return w;
}

// The references build the weights in the plainest way, independently of the fast path's passes.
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

VertexWeights reference_two_bone(const std::vector<glm::vec3>& positions, const CandidateSet& c) {
  VertexWeights w;
  w.offsets.assign(positions.size() + 1, 0);
  if (c.joints.empty()) return w;
  std::vector<NearestPair> pairs(positions.size());
  nearest_two_reference(positions.data(), positions.size(), c.positions, pairs.data());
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

void compute_weights(Scheme scheme, const Mesh& mesh, const CandidateSet& c, SchemeScratch* scratch,
                     VertexWeights* out) {
  if (scheme == Scheme::kAuthored) {
    *out = mesh.authored;
    return;
  }
  computed_into(scheme, mesh.positions, c, scratch, out);
}

VertexWeights compute_weights(Scheme scheme, const Mesh& mesh, const CandidateSet& candidates) {
  switch (scheme) {
    case Scheme::kNearest:
      return compute_nearest(mesh.positions, candidates);
    case Scheme::kTwoBone:
      return compute_two_bone(mesh.positions, candidates);
    case Scheme::kAuthored:
      break;
  }
  return mesh.authored;
}

}  // namespace rig
