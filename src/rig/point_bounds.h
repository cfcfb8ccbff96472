#pragma once
// The axis-aligned box around a set of points, skipping points that are not finite: the model
// sizes the load checks, the facing test and the weight comparison scale their tolerances by.

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace rig {

// Whether every coordinate of `p` is finite (no NaN, no infinity).
inline bool is_finite(const glm::vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// The point of the segment from `a` to `a + axis` nearest `p` (`a` itself for a segment of
// length 0); any units.
inline glm::vec3 closest_on_segment(const glm::vec3& p, const glm::vec3& a, const glm::vec3& axis) {
  const float len2 = glm::dot(axis, axis);
  const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, axis) / len2, 0.0f, 1.0f) : 0.0f;
  return a + t * axis;
}

struct PointBounds {
  glm::vec3 lo{INFINITY}, hi{-INFINITY};

  // Grows the box to hold `p`; a point with a coordinate that is not finite is left out.
  void add(const glm::vec3& p) {
    if (!is_finite(p)) return;
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool empty() const { return !(lo.x <= hi.x); }
  // The box's longest side and its diagonal, in the points' units; 0 when it is empty.
  float longest_side() const { return empty() ? 0.0f : std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}); }
  float diagonal() const { return empty() ? 0.0f : glm::length(hi - lo); }
  glm::vec3 center() const { return empty() ? glm::vec3(0.0f) : 0.5f * (lo + hi); }
};

}  // namespace rig
