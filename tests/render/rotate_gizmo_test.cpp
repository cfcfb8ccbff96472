// The rotation gizmo's geometry, hit test and drag angle, without GL.

#include "render/rotate_gizmo.h"

#include <cmath>

#include <gtest/gtest.h>

namespace {

// Seen through the identity view-projection on a 200 x 200 viewport: model x, y map to pixels
// (100 + 100 x, 100 - 100 y), and the Z ring (perpendicular to the view) is a circle.
TEST(RotateGizmo, TheRingUnderTheCursorAndTheAngleOfADragAboutIt) {
  const render::RotateGizmo g = render::rotate_gizmo(glm::mat4(1.0f), 0.5f);
  const glm::vec2 viewport(200, 200);
  const glm::mat4 vp(1.0f);
  const float d = 100.0f * 0.5f / std::sqrt(2.0f);
  EXPECT_EQ(render::pick_gizmo_axis(g, vp, viewport, glm::vec2(100 + d, 100 - d), 4.0f), 2);
  EXPECT_EQ(render::pick_gizmo_axis(g, vp, viewport, glm::vec2(100, 130), 4.0f), 0);  // the X ring, edge-on
  EXPECT_EQ(render::pick_gizmo_axis(g, vp, viewport, glm::vec2(10, 10), 4.0f), -1);
  // From +x to +y on screen (up is +y): a quarter turn, right-handed about +z.
  EXPECT_NEAR(render::gizmo_drag_angle(g, 2, vp, viewport, glm::vec2(150, 100), glm::vec2(100, 50)), 1.5707963f, 1e-4f);
  EXPECT_NEAR(render::gizmo_drag_angle(g, 2, vp, viewport, glm::vec2(100, 50), glm::vec2(150, 100)), -1.5707963f,
              1e-4f);
  // The X ring seen edge-on: the cursor's rays run inside its plane, no angle.
  EXPECT_EQ(render::gizmo_drag_angle(g, 0, vp, viewport, glm::vec2(100, 60), glm::vec2(100, 140)), 0.0f);
  std::vector<render::FlatVertex> lines;
  render::build_rotate_gizmo(g, 1, &lines);
  EXPECT_EQ(lines.size(), 3u * 48u * 2u);
  for (const render::FlatVertex& v : lines) EXPECT_NEAR(glm::length(v.position), 0.5f, 1e-5f);
}

// The rings follow the joint: centred on it, perpendicular to its frame's axes, scale ignored.
TEST(RotateGizmo, TheRingsFollowTheJointsFrame) {
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(0, 2, 0, 0);   // x axis along +y, scaled
  m[1] = glm::vec4(-3, 0, 0, 0);  // y axis along -x
  m[2] = glm::vec4(0, 0, 1, 0);
  m[3] = glm::vec4(5, 6, 7, 1);
  const render::RotateGizmo g = render::rotate_gizmo(m, 1.0f);
  EXPECT_EQ(g.center, glm::vec3(5, 6, 7));
  EXPECT_NEAR(glm::length(g.axes[0] - glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(g.axes[1] - glm::vec3(-1, 0, 0)), 0.0f, 1e-6f);
  std::vector<render::FlatVertex> lines;
  render::build_rotate_gizmo(g, -1, &lines);
  for (size_t i = 0; i < 96; ++i) EXPECT_NEAR(lines[i].position.y, 6.0f, 1e-5f);  // the X ring lies across y
}

}  // namespace
