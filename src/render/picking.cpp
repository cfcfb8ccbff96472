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

// The distance from `p` to the segment a-b and, in `t`, where along it the nearest point lies.
float segment_distance(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b, float* t) {
  const glm::vec2 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  *t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + ab * *t));
}

}  // namespace

int pick_joint(const rig::Skeleton& s, const glm::mat4* model, const glm::mat4& vp, const glm::vec2& viewport,
               const glm::vec2& pixel, float max_px, const uint8_t* shown, float* depth_out) {
  int best = -1;
  float best_d = max_px, best_depth = 2.0f;
  const int n = s.joint_count();
  for (int pass = 0; pass < 2; ++pass) {  // markers first, then bones
    for (int j = 0; j < n; ++j) {
      glm::vec2 a, b;
      float da, db;
      if (!project_to_pixels(vp, viewport, glm::vec3(model[j][3]), &a, &da)) continue;
      float d, depth = da;
      int joint = j;
      if (pass == 0) {
        d = glm::length(pixel - a);
      } else {
        const int p = s.parents[j];
        if (p < 0 || !project_to_pixels(vp, viewport, glm::vec3(model[p][3]), &b, &db)) continue;
        float t = 0.0f;
        d = segment_distance(pixel, b, a, &t);
        depth = db + (da - db) * t;
        joint = p;
      }
      if (shown && !shown[joint]) continue;
      if (d < best_d) {
        best_d = d;
        best = joint;
        best_depth = depth;
      }
    }
    if (best >= 0) break;
  }
  if (depth_out) *depth_out = best_depth;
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

int pick_triangle(const glm::vec3* positions, const uint32_t* indices, size_t index_count, const glm::mat4& vp,
                  const glm::vec2& viewport, const glm::vec2& pixel, float* depth_out, uint32_t* corner_out) {
  int best = -1;
  float best_depth = std::numeric_limits<float>::infinity();
  for (size_t t = 0; t + 2 < index_count; t += 3) {
    glm::vec2 q[3];
    float d[3];
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) ok = project_to_pixels(vp, viewport, positions[indices[t + k]], &q[k], &d[k]);
    if (!ok) continue;
    // Barycentric coordinates of the pixel; either winding counts (meshes are drawn two-sided).
    const float area = (q[1].x - q[0].x) * (q[2].y - q[0].y) - (q[2].x - q[0].x) * (q[1].y - q[0].y);
    if (!(std::fabs(area) > 1e-6f)) continue;
    const float b1 = ((pixel.x - q[0].x) * (q[2].y - q[0].y) - (q[2].x - q[0].x) * (pixel.y - q[0].y)) / area;
    const float b2 = ((q[1].x - q[0].x) * (pixel.y - q[0].y) - (pixel.x - q[0].x) * (q[1].y - q[0].y)) / area;
    const float b0 = 1.0f - b1 - b2;
    if (b0 < 0.0f || b1 < 0.0f || b2 < 0.0f) continue;
    const float depth = b0 * d[0] + b1 * d[1] + b2 * d[2];
    if (!(depth < best_depth) || depth < -1.0f) continue;
    best_depth = depth;
    best = static_cast<int>(t / 3);
    int nearest = 0;
    for (int k = 1; k < 3; ++k)
      if (glm::length(q[k] - pixel) < glm::length(q[nearest] - pixel)) nearest = k;
    if (corner_out) *corner_out = indices[t + static_cast<size_t>(nearest)];
  }
  if (depth_out) *depth_out = best_depth;
  return best;
}

}  // namespace render
