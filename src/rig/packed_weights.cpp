#include "rig/packed_weights.h"

#include <cmath>

#include "rig/denormals.h"

namespace rig {

void pack_weights(const VertexWeights& w, PackedWeights* out) {
  ScopedFlushDenormals flush;
  const size_t n = w.vertex_count();
  out->joints.resize(n);
  out->weights.resize(n);
  out->truncated_vertices = 0;
  out->max_dropped = 0.0f;
  for (size_t v = 0; v < n; ++v) {
    // Insertion into a sorted top-4; influences are usually already sorted, so this is cheap.
    float top_w[kGpuInfluences] = {0.0f, 0.0f, 0.0f, 0.0f};
    uint32_t top_j[kGpuInfluences] = {0, 0, 0, 0};
    float total = 0.0f;
    int positive = 0;
    for (const Influence* i = w.begin(v); i != w.end(v); ++i) {
      const float x = i->weight;
      if (!(x > 0.0f) || !std::isfinite(x)) continue;
      total += x;
      ++positive;
      int slot = kGpuInfluences;
      while (slot > 0 && top_w[slot - 1] < x) --slot;
      if (slot >= kGpuInfluences) continue;
      for (int k = kGpuInfluences - 1; k > slot; --k) {
        top_w[k] = top_w[k - 1];
        top_j[k] = top_j[k - 1];
      }
      top_w[slot] = x;
      top_j[slot] = i->joint;
    }
    const float kept = top_w[0] + top_w[1] + top_w[2] + top_w[3];
    if (positive > kGpuInfluences) {
      ++out->truncated_vertices;
      const float dropped = total > 0.0f ? (total - kept) / total : 0.0f;
      if (dropped > out->max_dropped) out->max_dropped = dropped;
    }
    const float scale = kept > 0.0f ? 1.0f / kept : 0.0f;
    out->joints[v] = glm::uvec4(top_j[0], top_j[1], top_j[2], top_j[3]);
    out->weights[v] = glm::vec4(top_w[0], top_w[1], top_w[2], top_w[3]) * scale;
  }
}

}  // namespace rig
