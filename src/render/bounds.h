#pragma once
// Axis-aligned bounds of a rig's geometry, for framing the camera. Pure maths, no GL.

#include <glm/glm.hpp>

#include "rig/rig.h"

namespace render {

// Axis-aligned bounds in model units; empty while min > max.
struct Bounds {
  glm::vec3 min{1e30f}, max{-1e30f};
  void add(const glm::vec3& p);
  bool empty() const { return min.x > max.x; }
  glm::vec3 center() const { return (min + max) * 0.5f; }
  float radius() const;  // half the diagonal; 1 for empty bounds
};

// The bind-pose bounds of every mesh of `rig`, or of its joints when it has no vertex.
Bounds mesh_bounds(const rig::Rig& rig);

}  // namespace render
