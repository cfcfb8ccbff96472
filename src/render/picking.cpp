#include "render/picking.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace render {

bool project_to_pixels(const glm::mat4& vp, const glm::vec2& viewport, const glm::vec3& p, glm::vec2* pixel,
                       float* depth) {
  const glm::vec4 c = vp * glm::vec4(p, 1.0f);
  if (!(c.w > 1e-8f)) return false;
  const glm::vec3 ndc = glm::vec3(c) / c.w;
  *pixel = glm::vec2((ndc.x * 0.5f + 0.5f) * viewport.x, (0.5f - ndc.y * 0.5f) * viewport.y);
  *depth = ndc.z;
  return std::isfinite(pixel->x) && std::isfinite(pixel->y);
}

namespace {

float segment_distance(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b) {
  const glm::vec2 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + ab * t));
}

}  // namespace

int pick_joint(const rig::Skeleton& s, const glm::mat4* model, const glm::mat4& vp, const glm::vec2& viewport,
               const glm::vec2& pixel, float max_px) {
  int best = -1;
  float best_d = max_px;
  const int n = s.joint_count();
  for (int pass = 0; pass < 2; ++pass) {  // markers first, then bones
    for (int j = 0; j < n; ++j) {
      glm::vec2 a, b;
      float da, db;
      if (!project_to_pixels(vp, viewport, glm::vec3(model[j][3]), &a, &da)) continue;
      float d;
      int joint = j;
      if (pass == 0) {
        d = glm::length(pixel - a);
      } else {
        const int p = s.parents[j];
        if (p < 0 || !project_to_pixels(vp, viewport, glm::vec3(model[p][3]), &b, &db)) continue;
        d = segment_distance(pixel, b, a);
        joint = p;
      }
      if (d < best_d) {
        best_d = d;
        best = joint;
      }
    }
    if (best >= 0) return best;
  }
  return best;
}

int pick_vertex(const glm::vec3* positions, size_t count, const glm::mat4& vp, const glm::vec2& viewport,
                const glm::vec2& pixel, float max_px, float* depth_out) {
  int best = -1;
  float best_depth = std::numeric_limits<float>::infinity();
  for (size_t v = 0; v < count; ++v) {
    glm::vec2 q;
    float depth;
    if (!project_to_pixels(vp, viewport, positions[v], &q, &depth)) continue;
    if (glm::length(q - pixel) > max_px || depth >= best_depth) continue;
    best_depth = depth;
    best = static_cast<int>(v);
  }
  if (depth_out) *depth_out = best_depth;
  return best;
}

}  // namespace render
