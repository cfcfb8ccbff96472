#pragma once
// An orbit camera about a target point: yaw and pitch in radians, distance in model units.
// Pure maths (no GL), shared by the editor's mouse handling and the headless renderer.

#include <glm/glm.hpp>

#include "render/bounds.h"

namespace render {

class OrbitCamera {
 public:
  // Looks at `bounds` from the current direction, far enough that the bounding sphere fits both
  // fields of view of a viewport of `aspect` (width / height); empty bounds frame the unit sphere
  // at the origin.
  void frame(const Bounds& bounds, float aspect = 1.0f);
  // Standard views: front looks along -Z (from +Z), side along -X, top straight down.
  void view_front() { yaw_ = 0.0f, pitch_ = 0.0f; }
  void view_side() { yaw_ = 1.5707964f, pitch_ = 0.0f; }
  void view_top() { yaw_ = 0.0f, pitch_ = 1.5607964f; }
  // Mouse gestures: orbit by pixel deltas, pan in the view plane, zoom by wheel steps.
  void orbit(float dx_pixels, float dy_pixels);
  void pan(float dx_pixels, float dy_pixels, float viewport_height_pixels);
  void zoom(float wheel_steps);

  glm::mat4 view() const;
  // Perspective for an aspect ratio (width / height); near and far follow the distance.
  glm::mat4 projection(float aspect) const;
  glm::vec3 eye() const;

  glm::vec3 target() const { return target_; }
  float distance() const { return distance_; }
  float yaw() const { return yaw_; }
  float pitch() const { return pitch_; }
  void set(const glm::vec3& target, float distance, float yaw, float pitch);

 private:
  glm::vec3 target_{0.0f};
  float distance_ = 5.0f;
  float yaw_ = 0.6f;
  float pitch_ = 0.35f;
  float fov_y_ = 0.7853982f;  // 45 degrees
};

}  // namespace render
