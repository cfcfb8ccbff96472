#include "rig/bone_attachment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "rig/parallel_for.h"
#include "rig/point_bounds.h"

namespace rig {

namespace {

// A candidate's nearest point to `p` over its segments and the squared distance to it.
struct Nearest {
  float d2;
  glm::vec3 point;
};

Nearest nearest_on_candidate(const glm::vec3& p, const CandidateSet& c, size_t i) {
  Nearest best{std::numeric_limits<float>::infinity(), c.positions[i]};
  const bool has_segments = c.segment_first.size() == c.joints.size() + 1;
  const size_t begin = has_segments ? c.segment_first[i] : 0, end = has_segments ? c.segment_first[i + 1] : 0;
  if (begin == end) {
    const glm::vec3 d = p - c.positions[i];
    return {glm::dot(d, d), c.positions[i]};
  }
  for (size_t s = begin; s < end; ++s) {
    const glm::vec3 a = c.segment_start[s], axis = c.segment_axis[s];
    const float len2 = glm::dot(axis, axis);
    const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, axis) / len2, 0.0f, 1.0f) : 0.0f;
    const glm::vec3 q = a + t * axis;
    const glm::vec3 d = p - q;
    const float d2 = glm::dot(d, d);
    if (d2 < best.d2) best = {d2, q};
  }
  return best;
}

}  // namespace

void attach_to_bones(const glm::vec3* points, const glm::vec3* normals, size_t count, const CandidateSet& c,
                     const RayOcclusion& occlusion, float margin, int max_rays, bool see_through, BoneAttachment* out) {
  const size_t k = c.joints.size();
  if (k == 0) {
    std::fill(out, out + count, BoneAttachment{});
    return;
  }
  parallel_for(count, 256, [&](size_t begin, size_t end) {
    std::vector<Nearest> near(k);
    std::vector<uint32_t> order(k);
    for (size_t v = begin; v < end; ++v) {
      BoneAttachment a;
      const glm::vec3 p = points[v];
      if (!is_finite(p)) {
        out[v] = a;
        continue;
      }
      for (size_t i = 0; i < k; ++i) {
        near[i] = nearest_on_candidate(p, c, i);
        order[i] = static_cast<uint32_t>(i);
        if (normals && near[i].d2 > 0.0f) {
          const float d = std::sqrt(near[i].d2);
          const float cosine = glm::dot(p - near[i].point, normals[v]) / d;
          const float stretch = std::isfinite(cosine) ? 2.0f / (1.001f + std::clamp(cosine, -1.0f, 1.0f)) : 1.0f;
          near[i].d2 *= stretch * stretch;
        }
      }
      const size_t tries = std::min(k, static_cast<size_t>(std::max(max_rays, 1)));
      std::partial_sort(
          order.begin(), order.begin() + static_cast<std::ptrdiff_t>(tries), order.end(),
          [&](uint32_t x, uint32_t y) { return near[x].d2 != near[y].d2 ? near[x].d2 < near[y].d2 : x < y; });
      float found = -1.0f;
      for (size_t r = 0; r < tries; ++r) {
        const uint32_t i = order[r];
        if (found >= 0.0f && near[i].d2 > found * 1.002f) break;
        if (!see_through && occlusion.blocked(p, near[i].point, margin)) continue;
        if (found < 0.0f) {
          found = near[i].d2;
          a.first = static_cast<int32_t>(i);
          a.distance = std::sqrt(near[i].d2);
        } else if (a.second < 0) {
          a.second = static_cast<int32_t>(i);
          break;
        }
      }
      out[v] = a;
    }
  });
}

}  // namespace rig
