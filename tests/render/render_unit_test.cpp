// The render layer's pure parts, without a GL context: colours, overlay geometry, picking,
// camera framing, shader log formatting and PNG encoding.

#include <algorithm>

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include "render/bounds.h"
#include "render/flat_geometry.h"
#include "render/offscreen.h"
#include "render/orbit_camera.h"
#include "render/picking.h"
#include "render/shader_source.h"
#include "render/vertex_colors.h"
#include "rig/demo_rig.h"
#include "rig/pose.h"

namespace {

TEST(VertexColors, HeatmapRampAndZeroWeight) {
  EXPECT_EQ(render::heat_color(0.0f), glm::vec3(0, 0, 1));
  EXPECT_EQ(render::heat_color(1.0f), glm::vec3(1, 0, 0));
  EXPECT_EQ(render::heat_color(0.5f), glm::vec3(0, 1, 0));
  EXPECT_EQ(render::heat_color(std::nanf("")), glm::vec3(0, 0, 1));
  rig::WeightsBuilder b;
  b.add(0, 1, 1.0f);
  b.add(1, 0, 1.0f);
  const rig::VertexWeights w = b.build(2);
  render::ColorOptions o;
  o.mode = render::ViewMode::kHeatmap;
  o.selected_joint = 1;
  std::vector<glm::u8vec4> c;
  render::vertex_colors(w, o, &c);
  EXPECT_EQ(c[0], glm::u8vec4(255, 0, 0, 255));
  EXPECT_EQ(c[1], glm::u8vec4(0, 0, 255, 255));  // no weight on joint 1: blue, as in Blender
  o.dark_zero_weight = true;
  render::vertex_colors(w, o, &c);
  EXPECT_LT(c[1].r + c[1].g + c[1].b, 100);  // dark, the option
}

TEST(VertexColors, EveryModeHasANameAndColoursEveryVertex) {
  rig::WeightsBuilder b;
  for (uint32_t j = 0; j < 5; ++j) b.add(0, j, 0.2f);
  b.add(1, 0, 0.5f);
  const rig::VertexWeights w = b.build(3);
  for (int m = 0; m <= static_cast<int>(render::ViewMode::kWeightSum); ++m) {
    render::ViewMode parsed;
    ASSERT_TRUE(render::parse_view_mode(render::to_string(static_cast<render::ViewMode>(m)), &parsed));
    render::ColorOptions o;
    o.mode = parsed;
    std::vector<glm::u8vec4> c;
    render::vertex_colors(w, o, &c);
    EXPECT_EQ(c.size(), 3u);
  }
  render::ColorOptions o;
  o.mode = render::ViewMode::kInfluences;
  std::vector<glm::u8vec4> c;
  render::vertex_colors(w, o, &c);
  EXPECT_EQ(c[0], glm::u8vec4(255, 26, 230, 255));  // more than 4: magenta
  o.mode = render::ViewMode::kWeightSum;
  render::vertex_colors(w, o, &c);
  EXPECT_EQ(c[0], glm::u8vec4(255, 255, 255, 255));  // sums to 1
  EXPECT_EQ(c[1], glm::u8vec4(255, 26, 26, 255));    // sums to 0.5
}

TEST(FlatGeometry, BonesAndMarkersForEveryJoint) {
  rig::Rig arm;
  rig::make_demo_rig("arm", &arm);
  rig::Pose pose;
  pose.reset(arm.skeleton, nullptr);
  std::vector<render::FlatVertex> tris;
  render::BoneStyle style;
  style.joint_size = 0.05f;
  size_t in_front = 0;
  render::build_bones(arm.skeleton, pose.model().data(), style, &tris, &in_front);
  EXPECT_EQ(tris.size(), static_cast<size_t>((4 + 5) * 8 * 3));  // 4 bones and 5 markers, 8 triangles each
  EXPECT_EQ(in_front, tris.size());                              // no selection: nothing in front
  // Joint 1 selected: its bone and marker get a dark outline; its chain (0 above, 2 below) and
  // itself come last, to be drawn over the mesh; bone 3->4 and markers 3, 4 stay depth-tested.
  style.selected = 1;
  render::build_bones(arm.skeleton, pose.model().data(), style, &tris, &in_front);
  EXPECT_EQ(tris.size(), static_cast<size_t>((4 + 5 + 2) * 8 * 3));
  EXPECT_EQ(in_front, static_cast<size_t>(3 * 8 * 3));
  EXPECT_EQ(render::joint_role(arm.skeleton, 1, 1), render::JointRole::kSelected);
  EXPECT_EQ(render::joint_role(arm.skeleton, 0, 1), render::JointRole::kAncestor);
  EXPECT_EQ(render::joint_role(arm.skeleton, 2, 1), render::JointRole::kChild);
  EXPECT_EQ(render::joint_role(arm.skeleton, 3, 1), render::JointRole::kOther);
  EXPECT_EQ(render::joint_role(arm.skeleton, 0, 3), render::JointRole::kAncestor);  // the whole way up
  std::vector<render::FlatVertex> lines;
  render::build_grid(glm::vec3(0), 10.0f, 1.0f, &lines);
  EXPECT_EQ(lines.size(), 21u * 4u);
  render::build_grid(glm::vec3(0), 10.0f, 0.0f, &lines);
  EXPECT_TRUE(lines.empty());
}

// The selection's colours are greys and whites, never a hue of the heatmap ramp, so a selected
// bone stays visible over any heatmap; non-deforming joints are thin and dim, or left out.
TEST(FlatGeometry, SelectionColoursLeaveTheHeatmapRampAndNonDeformingJointsStepBack) {
  for (render::JointRole role : {render::JointRole::kOther, render::JointRole::kSelected, render::JointRole::kAncestor,
                                 render::JointRole::kChild}) {
    const glm::u8vec4 c = render::role_color(role);
    const int spread = std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b});
    EXPECT_LT(spread, 48) << "role " << static_cast<int>(role) << " is too saturated";
  }
  EXPECT_GT(render::role_color(render::JointRole::kSelected).r, 240);
  rig::Rig arm;
  rig::make_demo_rig("arm", &arm);
  rig::Pose pose;
  pose.reset(arm.skeleton, nullptr);
  const uint8_t deforming[5] = {0, 1, 1, 1, 1};  // joint 0 weights nothing
  render::BoneStyle style;
  style.joint_size = 0.05f;
  style.deforming = deforming;
  std::vector<render::FlatVertex> tris;
  size_t in_front = 0;
  render::build_bones(arm.skeleton, pose.model().data(), style, &tris, &in_front);
  EXPECT_EQ(tris.size(), static_cast<size_t>((4 + 5) * 8 * 3));
  EXPECT_EQ(tris.front().color.a, 255);
  bool dim = false;
  for (const render::FlatVertex& v : tris) dim = dim || v.color.r < 80;  // the rest shade down to 82
  EXPECT_TRUE(dim);
  style.deforming_only = true;
  render::build_bones(arm.skeleton, pose.model().data(), style, &tris, &in_front);
  EXPECT_EQ(tris.size(), static_cast<size_t>((3 + 4) * 8 * 3));  // joint 0's bone and marker gone
}

// A model far larger than its grid step (a PLY in metres-as-micrometres): the line count is
// capped, not an int overflow (UBSan found it in the file sweep).
TEST(FlatGeometry, AHugeModelGetsTheCappedGrid) {
  std::vector<render::FlatVertex> lines;
  render::build_grid(glm::vec3(0), 1e30f, 1e-3f, &lines);
  EXPECT_EQ(lines.size(), 401u * 4u);
}

TEST(Picking, JointsAndVerticesUnderTheCursor) {
  rig::Rig arm;
  rig::make_demo_rig("arm", &arm);
  rig::Pose pose;
  pose.reset(arm.skeleton, nullptr);
  render::OrbitCamera cam;
  cam.view_front();
  cam.frame(render::mesh_bounds(arm));
  const glm::vec2 viewport(400, 200);
  const glm::mat4 vp = cam.projection(2.0f) * cam.view();
  glm::vec2 px;
  float depth;
  ASSERT_TRUE(render::project_to_pixels(vp, viewport, glm::vec3(2, 0, 0), &px, &depth));
  EXPECT_EQ(render::pick_joint(arm.skeleton, pose.model().data(), vp, viewport, px + glm::vec2(2, 1), 8.0f), 2);
  ASSERT_TRUE(render::project_to_pixels(vp, viewport, glm::vec3(2.5f, 0, 0), &px, &depth));
  EXPECT_EQ(render::pick_joint(arm.skeleton, pose.model().data(), vp, viewport, px, 8.0f), 2);  // its bone
  EXPECT_EQ(render::pick_joint(arm.skeleton, pose.model().data(), vp, viewport, glm::vec2(5, 5), 8.0f), -1);
  const rig::Mesh& m = arm.meshes[0];
  ASSERT_TRUE(render::project_to_pixels(vp, viewport, m.positions[100], &px, &depth));
  const int v = render::pick_vertex(m.positions.data(), m.vertex_count(), vp, viewport, px, 3.0f);
  ASSERT_GE(v, 0);
  EXPECT_LT(glm::length(m.positions[static_cast<size_t>(v)] - m.positions[100]), 0.3f);
  EXPECT_EQ(render::pick_vertex(m.positions.data(), m.vertex_count(), vp, viewport, glm::vec2(1, 1), 3.0f), -1);
}

// The surface under the cursor: the nearer of two overlapping triangles, its corner nearest the
// pixel, and nothing outside both; either winding counts.
TEST(Picking, TheTriangleUnderThePixelNearestTheCameraAndItsNearestCorner) {
  const glm::vec3 p[6] = {{-1, -1, 0.5f}, {1, -1, 0.5f}, {0, 1, 0.5f}, {-1, -1, -0.5f}, {0, 1, -0.5f}, {1, -1, -0.5f}};
  const uint32_t idx[6] = {0, 1, 2, 3, 4, 5};  // the second triangle nearer (ndc z -0.5) and wound the other way
  const glm::vec2 viewport(100, 100);
  float depth = 0.0f;
  uint32_t corner = 99;
  EXPECT_EQ(render::pick_triangle(p, idx, 6, glm::mat4(1.0f), viewport, glm::vec2(50, 50), &depth, &corner), 1);
  EXPECT_FLOAT_EQ(depth, -0.5f);
  EXPECT_EQ(render::pick_triangle(p, idx, 6, glm::mat4(1.0f), viewport, glm::vec2(52, 10), &depth, &corner), 1);
  EXPECT_EQ(corner, 4u);  // the top corner
  EXPECT_EQ(render::pick_triangle(p, idx, 3, glm::mat4(1.0f), viewport, glm::vec2(50, 50), &depth, &corner), 0);
  EXPECT_EQ(render::pick_triangle(p, idx, 6, glm::mat4(1.0f), viewport, glm::vec2(2, 2), &depth, &corner), -1);
}

TEST(OrbitCamera, FramingKeepsTheBoundsInView) {
  render::Bounds b;
  b.add({-1, -2, -3});
  b.add({5, 2, 1});
  b.add({std::nanf(""), 0, 0});  // ignored
  render::OrbitCamera cam;
  cam.frame(b);
  EXPECT_EQ(cam.target(), b.center());
  const glm::mat4 vp = cam.projection(1.0f) * cam.view();
  for (const glm::vec3& corner : {b.min, b.max}) {
    const glm::vec4 c = vp * glm::vec4(corner, 1.0f);
    EXPECT_LE(std::fabs(c.x / c.w), 1.0f);
    EXPECT_LE(std::fabs(c.y / c.w), 1.0f);
  }
  render::Bounds empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_EQ(empty.radius(), 1.0f);
  cam.zoom(1000.0f);
  EXPECT_GT(cam.distance(), 0.0f);
}

TEST(ShaderSource, LogLinesNameFileAndLine) {
  EXPECT_EQ(render::format_shader_log("shaders/a.vert", "0:12(5): error: `x' undeclared\n"),
            "shaders/a.vert:12: error: `x' undeclared\n");
  EXPECT_EQ(render::format_shader_log("shaders/a.frag", "0(7) : error C0000: syntax error"),
            "shaders/a.frag:7: error C0000: syntax error\n");
  EXPECT_EQ(render::format_shader_log("f", "something else"), "f: something else\n");
  std::string text, error;
  EXPECT_FALSE(render::read_text_file("/nonexistent/x.vert", &text, &error));
  EXPECT_NE(error.find("cannot open"), std::string::npos);
  EXPECT_FALSE(render::find_shader_dir().empty());
}

// A shader of several files (skinned.vert and a skinning method's file): a driver that numbers
// lines across the files (Mesa) and one that numbers them per file (NVIDIA) both name the file.
TEST(ShaderSource, LogLinesOfSeveralFilesNameTheFileTheyAreIn) {
  const std::vector<render::ShaderFile> files = {{"shaders/a.vert", 1}, {"shaders/b.glsl", 31}};
  EXPECT_EQ(render::format_shader_log(files, "0:12(5): error: x\n"), "shaders/a.vert:12: error: x\n");
  EXPECT_EQ(render::format_shader_log(files, "0:33(5): error: y\n"), "shaders/b.glsl:3: error: y\n");
  EXPECT_EQ(render::format_shader_log(files, "1(4) : error C0000: z"), "shaders/b.glsl:4: error C0000: z\n");
  EXPECT_EQ(render::format_shader_log(files, "7(4) : error C0000: z"), "shaders/a.vert:4: error C0000: z\n");
  EXPECT_EQ(render::format_shader_log(files, "linker says no"), "shaders/a.vert: linker says no\n");
}

TEST(EncodePng, PixelsRoundTripAndMismatchedSizesAreRefused) {
  const std::vector<uint8_t> rgba = {255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0};  // 3 x 1
  std::string png;
  ASSERT_TRUE(render::encode_png(3, 1, rgba, &png));
  int w = 0, h = 0, channels = 0;
  uint8_t* back = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(png.data()), static_cast<int>(png.size()), &w,
                                        &h, &channels, 4);
  ASSERT_NE(back, nullptr);
  EXPECT_EQ(w, 3);
  EXPECT_EQ(h, 1);
  EXPECT_EQ(std::vector<uint8_t>(back, back + 12), rgba);
  stbi_image_free(back);
  EXPECT_FALSE(render::encode_png(2, 2, rgba, &png));
  EXPECT_TRUE(png.empty());
}

}  // namespace
