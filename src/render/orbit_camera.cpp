#include "render/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace render {

void OrbitCamera::frame(const Bounds& b, float aspect) {
  target_ = b.empty() ? glm::vec3(0.0f) : b.center();
  const float half_y = 0.5f * fov_y_;
  const float half_x = std::atan(std::tan(half_y) * (aspect > 0.0f ? aspect : 1.0f));
  distance_ = b.radius() / std::sin(std::min(half_x, half_y)) * 1.05f;
}

void OrbitCamera::orbit(float dx, float dy) {
  yaw_ -= dx * 0.008f;
  pitch_ = std::clamp(pitch_ + dy * 0.008f, -1.56f, 1.56f);
}

void OrbitCamera::pan(float dx, float dy, float viewport_height) {
  const glm::mat4 v = view();
  const glm::vec3 right(v[0][0], v[1][0], v[2][0]);
  const glm::vec3 up(v[0][1], v[1][1], v[2][1]);
  const float units_per_pixel = 2.0f * distance_ * std::tan(0.5f * fov_y_) / std::max(viewport_height, 1.0f);
  target_ += (-dx * right + dy * up) * units_per_pixel;
}

void OrbitCamera::zoom(float steps) {
  distance_ = std::clamp(distance_ * std::pow(0.88f, steps), 1e-4f, 1e7f);
}

glm::vec3 OrbitCamera::eye() const {
  const glm::vec3 dir(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_), std::cos(pitch_) * std::cos(yaw_));
  return target_ + dir * distance_;
}

glm::mat4 OrbitCamera::view() const {
  return glm::lookAt(eye(), target_, glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 OrbitCamera::projection(float aspect) const {
  const float near_z = std::max(distance_ * 0.01f, 1e-5f);
  return glm::perspective(fov_y_, aspect > 0.0f ? aspect : 1.0f, near_z, distance_ * 100.0f);
}

void OrbitCamera::set(const glm::vec3& target, float distance, float yaw, float pitch) {
  target_ = target;
  distance_ = distance;
  yaw_ = yaw;
  pitch_ = pitch;
}

}  // namespace render
