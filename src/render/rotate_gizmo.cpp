#include "render/rotate_gizmo.h"

#include <cmath>

#include "render/picking.h"

namespace render {

namespace {

constexpr int kSegments = 48;
constexpr float kTwoPi = 6.28318530718f;

// Two unit vectors spanning the plane perpendicular to `axis`.
void plane_basis(const glm::vec3& axis, glm::vec3* u, glm::vec3* v) {
  const glm::vec3 helper = std::fabs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  *u = glm::normalize(glm::cross(axis, helper));
  *v = glm::cross(axis, *u);
}

glm::vec3 ring_point(const RotateGizmo& g, int axis, int k) {
  glm::vec3 u, v;
  plane_basis(g.axes[axis], &u, &v);
  const float a = kTwoPi * static_cast<float>(k) / kSegments;
  return g.center + g.radius * (std::cos(a) * u + std::sin(a) * v);
}

// The model-space ray under `pixel`: its origin on the near plane and its direction.
bool pixel_ray(const glm::mat4& vp, const glm::vec2& viewport, const glm::vec2& pixel, glm::vec3* origin,
               glm::vec3* dir) {
  const glm::mat4 inv = glm::inverse(vp);
  const float x = pixel.x / viewport.x * 2.0f - 1.0f, y = 1.0f - pixel.y / viewport.y * 2.0f;
  const glm::vec4 a = inv * glm::vec4(x, y, -1.0f, 1.0f), b = inv * glm::vec4(x, y, 1.0f, 1.0f);
  if (!(std::fabs(a.w) > 1e-12f) || !(std::fabs(b.w) > 1e-12f)) return false;
  *origin = glm::vec3(a) / a.w;
  *dir = glm::vec3(b) / b.w - *origin;
  return std::isfinite(dir->x) && glm::length(*dir) > 0.0f;
}

}  // namespace

RotateGizmo rotate_gizmo(const glm::mat4& m, float radius) {
  RotateGizmo g;
  g.center = glm::vec3(m[3]);
  g.radius = radius;
  for (int k = 0; k < 3; ++k) {
    const glm::vec3 c(m[k]);
    const float len = glm::length(c);
    if (len > 1e-12f && std::isfinite(len)) g.axes[k] = c / len;
  }
  return g;
}

float gizmo_radius(float model_radius) {
  return 0.14f * (model_radius > 0.0f ? model_radius : 1.0f);
}

void build_rotate_gizmo(const RotateGizmo& g, int hot, std::vector<FlatVertex>* out) {
  out->clear();
  static const glm::u8vec4 kColors[3] = {{220, 70, 70, 255}, {90, 200, 90, 255}, {80, 120, 235, 255}};
  for (int axis = 0; axis < 3; ++axis) {
    glm::u8vec4 c = kColors[axis];
    if (axis == hot) c = glm::u8vec4(255, 255, 160, 255);
    for (int k = 0; k < kSegments; ++k) {
      out->push_back({ring_point(g, axis, k), c});
      out->push_back({ring_point(g, axis, k + 1), c});
    }
  }
}

int pick_gizmo_axis(const RotateGizmo& g, const glm::mat4& vp, const glm::vec2& viewport, const glm::vec2& pixel,
                    float max_px) {
  int best = -1;
  float best_d = max_px;
  for (int axis = 0; axis < 3; ++axis) {
    glm::vec2 prev;
    float depth;
    bool have_prev = project_to_pixels(vp, viewport, ring_point(g, axis, 0), &prev, &depth);
    for (int k = 1; k <= kSegments; ++k) {
      glm::vec2 cur;
      const bool have = project_to_pixels(vp, viewport, ring_point(g, axis, k), &cur, &depth);
      if (have && have_prev) {
        const glm::vec2 ab = cur - prev;
        const float len2 = glm::dot(ab, ab);
        const float t = len2 > 0.0f ? glm::clamp(glm::dot(pixel - prev, ab) / len2, 0.0f, 1.0f) : 0.0f;
        const float d = glm::length(pixel - (prev + ab * t));
        if (d < best_d) {
          best_d = d;
          best = axis;
        }
      }
      prev = cur;
      have_prev = have;
    }
  }
  return best;
}

float gizmo_drag_angle(const RotateGizmo& g, int axis, const glm::mat4& vp, const glm::vec2& viewport,
                       const glm::vec2& from, const glm::vec2& to) {
  if (axis < 0 || axis > 2) return 0.0f;
  const glm::vec3 n = g.axes[axis];
  glm::vec3 hit[2];
  const glm::vec2 pixels[2] = {from, to};
  for (int i = 0; i < 2; ++i) {
    glm::vec3 o, d;
    if (!pixel_ray(vp, viewport, pixels[i], &o, &d)) return 0.0f;
    const float denom = glm::dot(d, n);
    if (std::fabs(denom) < 1e-6f * glm::length(d)) return 0.0f;
    hit[i] = o + d * (glm::dot(g.center - o, n) / denom) - g.center;
  }
  const float angle = std::atan2(glm::dot(n, glm::cross(hit[0], hit[1])), glm::dot(hit[0], hit[1]));
  return std::isfinite(angle) ? angle : 0.0f;
}

}  // namespace render
