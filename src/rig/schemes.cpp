#include "rig/schemes.h"

#include <cmath>
#include <limits>

namespace rig {

const char* to_string(Scheme s) {
  switch (s) {
    case Scheme::kAuthored: return "authored";
    case Scheme::kNearest: return "nearest";
    case Scheme::kTwoBone: return "two-bone";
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

float distance_squared(const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 d = a - b;
  return glm::dot(d, d);
}

}  // namespace

VertexWeights compute_nearest(const std::vector<glm::vec3>& positions, const CandidateSet& c) {
  VertexWeights w;
  const size_t n = positions.size();
  w.offsets.resize(n + 1);
  w.offsets[0] = 0;
  if (c.joints.empty()) {
    for (size_t v = 0; v < n; ++v) w.offsets[v + 1] = 0;
    return w;
  }
  w.influences.resize(n);
  for (size_t v = 0; v < n; ++v) {
    float best = std::numeric_limits<float>::infinity();
    size_t best_i = 0;
    for (size_t i = 0; i < c.positions.size(); ++i) {
      const float d = distance_squared(positions[v], c.positions[i]);
      if (d < best) {
        best = d;
        best_i = i;
      }
    }
    w.influences[v] = {c.joints[best_i], 1.0f};
    w.offsets[v + 1] = static_cast<uint32_t>(v + 1);
  }
  return w;
}

VertexWeights compute_two_bone(const std::vector<glm::vec3>& positions, const CandidateSet& c) {
  VertexWeights w;
  const size_t n = positions.size();
  w.offsets.assign(n + 1, 0);
  if (c.joints.empty()) return w;
  w.influences.reserve(c.joints.size() > 1 ? 2 * n : n);
  for (size_t v = 0; v < n; ++v) {
    float d1 = std::numeric_limits<float>::infinity(), d2 = d1;
    size_t i1 = 0, i2 = 0;
    for (size_t i = 0; i < c.positions.size(); ++i) {
      const float d = distance_squared(positions[v], c.positions[i]);
      if (d < d1) {
        d2 = d1;
        i2 = i1;
        d1 = d;
        i1 = i;
      } else if (d < d2) {
        d2 = d;
        i2 = i;
      }
    }
    if (c.joints.size() == 1 || !std::isfinite(d1) || !std::isfinite(d2)) {
      w.influences.push_back({c.joints[i1], 1.0f});
    } else {
      const float a = std::sqrt(d1), b = std::sqrt(d2);
      const float sum = a + b;
      const float w1 = sum > 0.0f ? b / sum : 0.5f;
      const float w2 = 1.0f - w1;
      w.influences.push_back({c.joints[i1], w1});
      if (w2 > 0.0f) w.influences.push_back({c.joints[i2], w2});
    }
    w.offsets[v + 1] = static_cast<uint32_t>(w.influences.size());
  }
  return w;
}

VertexWeights compute_weights(Scheme scheme, const Mesh& mesh, const CandidateSet& candidates) {
  switch (scheme) {
    case Scheme::kNearest: return compute_nearest(mesh.positions, candidates);
    case Scheme::kTwoBone: return compute_two_bone(mesh.positions, candidates);
    case Scheme::kAuthored: break;
  }
  return mesh.authored;
}

}  // namespace rig
