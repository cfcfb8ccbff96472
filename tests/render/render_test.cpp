// Render tests: the real rigscope executable draws the demo arm offscreen (ctest runs this file
// under xvfb-run, through rigscope_render_test in tests/CMakeLists.txt) and the PNGs are checked
// by pixel facts and against baselines.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "io/export.h"
#include "io/load.h"
#include "render/bounds.h"
#include "render/picking.h"
#include "render/rotate_gizmo.h"
#include "render/test_image.h"
#include "render/view_modes.h"
#include "rig/deforming.h"
#include "rig/demo_rig.h"
#include "rig/dual_quaternion.h"
#include "rig/packed_weights.h"
#include "rig/pose.h"
#include "rig/schemes.h"
#include "rig/skinning.h"
#include "rig/skinning_methods.h"
#include "rig/skinning_palette.h"
#include "rig/transform.h"
#include "session/camera_view.h"
#include "session/rig_source.h"
#include "ui/layout.h"

namespace {

using test_image::Image;
using test_image::load_png;

constexpr int kWidth = 320, kHeight = 160;

// Runs `rigscope render SOURCE ARGS` at width x height.
Image render_source(const std::string& source, const std::string& args, int width, int height) {
  static int serial = 0;
  const std::string out =
      testing::TempDir() + "/rigscope_render_" + std::to_string(getpid()) + "_" + std::to_string(++serial) + ".png";
  const std::string cmd = std::string("'") + RIGSCOPE_EXE + "' render " + source + " --output '" + out +
                          "' --resolution " + std::to_string(width) + "," + std::to_string(height) + " " + args +
                          " >/dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  Image img = load_png(out);
  EXPECT_FALSE(img.rgba.empty()) << "no PNG from: " << cmd;
  std::filesystem::remove(out);
  return img;
}

Image render_arm(const std::string& args, int width = kWidth, int height = kHeight) {
  return render_source("demo:arm", args, width, height);
}

// Pixel position of model-space point `p` for the front camera framed as rigscope render frames
// `rig` in `pose`.
glm::ivec2 project(const rig::Rig& rig, const rig::Pose& pose, const glm::vec3& p, int width, int height) {
  render::OrbitCamera camera;
  std::vector<glm::vec3> scratch;
  const std::vector<uint8_t> deforming = rig::deforming_joints(rig);
  session::frame_camera(session::framing_bounds(rig, pose, deforming.data(), &scratch), session::CameraView::kFront,
                        static_cast<float>(width) / static_cast<float>(height), &camera);
  const glm::vec4 clip =
      camera.projection(static_cast<float>(width) / static_cast<float>(height)) * camera.view() * glm::vec4(p, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {static_cast<int>((ndc.x * 0.5f + 0.5f) * static_cast<float>(width)),
          static_cast<int>((0.5f - ndc.y * 0.5f) * static_cast<float>(height))};
}

// Pixel position of a model-space point of the demo arm for the front camera at `time_s`
// (or the bind pose), framed as rigscope render frames it.
glm::ivec2 project_arm(const glm::vec3& p, float time_s, bool bind_pose, int width = kWidth, int height = kHeight) {
  rig::Rig arm;
  rig::make_demo_rig("arm", &arm);
  rig::Pose pose;
  pose.reset(arm.skeleton, &arm.clips[0]);
  if (bind_pose) {
    pose.evaluate_bind(arm.skeleton);
  } else {
    pose.evaluate(arm.skeleton, arm.clips[0], time_s, false);  // the clip of reset(): never refused
  }
  return project(arm, pose, p, width, height);
}

bool is_red(const glm::ivec3& c) {
  return c.r > 170 && c.g < 90 && c.b < 90;
}
bool is_dark(const glm::ivec3& c) {
  return c.r < 40 && c.g < 40 && c.b < 45;
}

// Counts the pixels in a (2r+1)^2 window around `center` that satisfy `pred`.
template <class Pred>
int count_around(const Image& img, glm::ivec2 center, int r, Pred pred) {
  int n = 0;
  for (int y = center.y - r; y <= center.y + r; ++y)
    for (int x = center.x - r; x <= center.x + r; ++x)
      if (x >= 0 && y >= 0 && x < img.width && y < img.height && pred(img.at(x, y))) ++n;
  return n;
}

int differing_pixels(const Image& a, const Image& b, int threshold) {
  int n = 0;
  for (int y = 0; y < std::min(a.height, b.height); ++y)
    for (int x = 0; x < std::min(a.width, b.width); ++x) {
      const glm::ivec3 d = glm::abs(a.at(x, y) - b.at(x, y));
      if (d.r + d.g + d.b > threshold) ++n;
    }
  return n;
}

const char* kFront = "--camera front --no-grid ";

TEST(RenderArm, HeatmapIsRedAtItsJointAndAbsentAtTheFarEnd) {
  const Image img = render_arm(std::string(kFront) + "--bind-pose --view heatmap --joint elbow");
  const Image dark = render_arm(std::string(kFront) + "--bind-pose --view heatmap --joint elbow --dark-zero-weight");
  ASSERT_EQ(img.width, kWidth);
  // The elbow joint sits at x = 1 and owns the bone to x = 2; the authored weights are 1 in
  // its middle and fall to 0 past the forearm joint, which is blue (Blender's zero), or dark
  // with --dark-zero-weight.
  auto is_blue = [](const glm::ivec3& c) { return c.b > 120 && c.r < 60 && c.g < 90; };
  EXPECT_GT(count_around(img, project_arm({1.5f, 0, 0}, 0, true), 4, is_red), 60);
  EXPECT_EQ(count_around(img, project_arm({4.2f, 0, 0}, 0, true), 4, is_red), 0);
  EXPECT_GT(count_around(img, project_arm({4.2f, 0, 0}, 0, true), 4, is_blue), 60);
  EXPECT_GT(count_around(dark, project_arm({4.2f, 0, 0}, 0, true), 4, is_dark), 60);
}

// Without --joint the heatmap paints the joint with the most weighted vertices: on huesitos.fbx
// it painted joint 0, which weights nothing, as an all-dark mesh (issue 12).
TEST(RenderHeatmap, WithoutAJointItPaintsTheMostWeightedOne) {
  const std::string model = std::string(RIGSCOPE_ASSIMP_MODELS) + "/FBX/huesitos.fbx";
  if (!std::filesystem::exists(model)) GTEST_SKIP() << model << " is absent";
  const Image img = render_source(model, "--view heatmap", 320, 240);
  int red = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) red += is_red(img.at(x, y)) ? 1 : 0;
  EXPECT_GT(red, 100);
}

TEST(RenderArm, NearestAndTwoBoneDifferNearJointsAndAgreeFarAway) {
  const std::string common = std::string(kFront) + "--bind-pose --view heatmap --joint forearm ";
  const Image nearest = render_arm(common + "--scheme nearest");
  const Image two = render_arm(common + "--scheme two-bone");
  // Nearest gives the forearm joint weight 1 up to halfway to its neighbours, two-bone blends
  // with the neighbour: they differ between joints and agree where neither weighs the forearm.
  const glm::ivec2 between = project_arm({1.7f, 0, 0}, 0, true), far = project_arm({4.2f, 0, 0}, 0, true);
  EXPECT_GT(count_around(nearest, between, 3, is_red), 30);
  EXPECT_EQ(count_around(two, between, 3, is_red), 0);
  int far_diff = 0;
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx) {
      const glm::ivec3 d = glm::abs(nearest.at(far.x + dx, far.y + dy) - two.at(far.x + dx, far.y + dy));
      far_diff += d.r + d.g + d.b;
    }
  EXPECT_EQ(far_diff, 0);
}

// The selected joint's bone (white) and its chain are drawn in front of the mesh (Blender's "In
// Front"); a bone outside the chain stays hidden inside the tube unless x-ray is on.
TEST(RenderArm, TheSelectionIsInFrontAndOtherBonesShowThroughWithXray) {
  auto white = [](const glm::ivec3& c) { return c.r > 225 && c.g > 225 && c.b > 225; };
  const std::string args = std::string(kFront) + "--bind-pose --joint elbow ";
  const Image none = render_arm(args);
  const Image hidden = render_arm(args + "--bones");
  const Image xray = render_arm(args + "--bones --xray");
  const glm::ivec2 selected = project_arm({1.5f, 0, 0}, 0, true);  // elbow -> forearm, inside the tube
  EXPECT_GT(count_around(hidden, selected, 6, white), 10);
  EXPECT_EQ(count_around(none, selected, 6, white), 0);
  // The wrist's bone (joint 3 to 4) is outside the elbow's chain.
  auto differ = [](const Image& a, const Image& b, glm::ivec2 c, int r) {
    int n = 0;
    for (int y = c.y - r; y <= c.y + r; ++y)
      for (int x = c.x - r; x <= c.x + r; ++x)
        if (x >= 0 && y >= 0 && x < a.width && y < a.height && glm::length(glm::vec3(a.at(x, y) - b.at(x, y))) > 30.0f)
          ++n;
    return n;
  };
  const glm::ivec2 other = project_arm({3.5f, 0, 0}, 0, true);
  EXPECT_EQ(differ(hidden, none, other, 6), 0);
  EXPECT_GT(differ(xray, none, other, 6), 10);
}

TEST(RenderArm, AnimatedFrameDiffersFromTheBindPose) {
  const Image bind = render_arm(std::string(kFront) + "--bind-pose");
  const Image posed = render_arm(std::string(kFront) + "--animation-time 0.5");
  EXPECT_GT(differing_pixels(bind, posed, 30), kWidth * kHeight / 20);
}

TEST(RenderArm, SameRenderTwiceIsIdentical) {
  const std::string args = "--animation-time 0.7 --bones --view dominant --scheme two-bone";
  const Image a = render_arm(args);
  const Image b = render_arm(args);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_TRUE(a.rgba == b.rgba);
}

// A copy of the shaders in a fresh folder named `name`, with `file` replaced by `source`.
std::string broken_shader_dir(const std::string& name, const char* file, const char* source) {
  const std::string dir = testing::TempDir() + "/" + name + "_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  for (const auto& f : std::filesystem::directory_iterator(RIGSCOPE_SHADER_SOURCE_DIR))
    std::filesystem::copy_file(f.path(), dir + "/" + f.path().filename().string(),
                               std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir + "/" + file, std::ios::trunc) << source;
  return dir;
}

TEST(RenderErrors, ABrokenShaderNamesFileAndLineAndExitsTwo) {
  const std::string dir = broken_shader_dir(
      "rigscope_bad_shaders", "skinned.frag",
      "#version 330 core\nout vec4 frag_color;\nvoid main() {\n  frag_color = undeclared_thing;\n}\n");
  const std::string err = testing::TempDir() + "/rigscope_bad_shaders.err";
  const std::string cmd = "RIGSCOPE_SHADER_DIR='" + dir + "' '" + RIGSCOPE_EXE + "' render demo:arm --output '" + dir +
                          "/x.png' >/dev/null 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(err);
  const std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(message.find("shaders/skinned.frag:4: "), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.png"));
  std::filesystem::remove_all(dir);
}

// Every skinning method's GLSL file is compiled after skinned.vert; an error in it names that
// file and its own line, not skinned.vert's.
TEST(RenderErrors, ABrokenSkinningMethodFileIsNamedWithItsLine) {
  for (const rig::SkinningMethodInfo& method : rig::skinning_methods()) {
    const std::string dir =
        broken_shader_dir("rigscope_bad_method", method.shader_file,
                          "// broken\nvoid skin(uvec4 j, vec4 w, vec3 p, vec3 n, out vec3 pp, out vec3 pn) {\n"
                          "  pp = nope;\n  pn = n;\n}\n");
    const std::string cmd = "RIGSCOPE_SHADER_DIR='" + dir + "' '" + RIGSCOPE_EXE + "' render demo:arm --output '" +
                            dir + "/x.png' --skinning " + method.name;
    const std::string err_file = dir + "/err.txt";
    const int status = std::system((cmd + " >/dev/null 2>'" + err_file + "'").c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << method.name;
    std::ifstream in(err_file);
    const std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(message.find("shaders/" + std::string(method.shader_file) + ":3: "), std::string::npos) << message;
    EXPECT_FALSE(std::filesystem::exists(dir + "/x.png"));
    std::filesystem::remove_all(dir);
  }
}

// Runs `command` through the shell with stderr to a file; returns the exit status and stderr.
std::pair<int, std::string> run_with_stderr(const std::string& command) {
  const std::string err = testing::TempDir() + "/rigscope_cmd_" + std::to_string(getpid()) + ".err";
  const int status = std::system((command + " >/dev/null 2>'" + err + "'").c_str());
  std::ifstream in(err);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

TEST(EditorErrors, ABrokenShaderIsNamedOnStderrAndTheEditorExitsTwo) {
  const std::string dir = broken_shader_dir("rigscope_editor_bad_shaders", "flat.vert",
                                            "#version 330 core\nvoid main() { gl_Position = nope; }\n");
  const auto [code, err] =
      run_with_stderr("RIGSCOPE_SHADER_DIR='" + dir + "' '" + RIGSCOPE_EXE + "' demo:arm --frames=3");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("shaders/flat.vert:2: "), std::string::npos) << err;
  std::filesystem::remove_all(dir);
}

// The editor starts with every row of the scheme, view and skinning tables (run i takes row i of
// each, wrapping), so each row's panel entries, upload and shader are drawn for a few frames.
TEST(EditorTables, EveryRowOfEachTableOpensInTheEditor) {
  const size_t runs = std::max({rig::kSchemeCount, render::kViewModeCount, rig::kSkinningMethodCount});
  for (size_t i = 0; i < runs; ++i) {
    const rig::SchemeInfo& scheme = rig::schemes()[i % rig::kSchemeCount];
    const render::ViewModeInfo& view = render::view_modes()[i % render::kViewModeCount];
    const rig::SkinningMethodInfo& method = rig::skinning_methods()[i % rig::kSkinningMethodCount];
    const std::string args = std::string(" demo:mannequin --frames=4 --play --joint thigh_l --scheme ") + scheme.name +
                             " --view " + view.name + " --skinning " + method.name;
    const auto [code, err] = run_with_stderr("'" + std::string(RIGSCOPE_EXE) + "'" + args);
    EXPECT_EQ(code, 0) << args << ": " << err;
    EXPECT_TRUE(err.empty()) << args << ": " << err;
  }
}

// Runs the editor on `source` with the input script `script` for `frames` frames and returns its
// report (app/editor_report.h); fails the test when it does not exit 0.
nlohmann::json run_script(const std::string& source, const std::string& script, int frames,
                          const std::string& extra = "") {
  const std::string stem = testing::TempDir() + "/rigscope_script_" + std::to_string(getpid());
  std::ofstream(stem + ".txt", std::ios::trunc) << script;
  std::filesystem::remove(stem + ".json");
  const std::string size = extra.find("--window-size") == std::string::npos ? " --window-size 1400,900 " : " ";
  const auto [code, err] =
      run_with_stderr("'" + std::string(RIGSCOPE_EXE) + "' " + source + size + "--frames=" + std::to_string(frames) +
                      " --script '" + stem + ".txt' --report '" + stem + ".json' " + extra);
  EXPECT_EQ(code, 0) << err;
  std::ifstream in(stem + ".json");
  if (!in) return nlohmann::json();
  return nlohmann::json::parse(in);
}

ui::Rect rect_of(const nlohmann::json& a) {
  return {a[0].get<float>(), a[1].get<float>(), a[2].get<float>(), a[3].get<float>()};
}

// "X Y" for a script step, in whole window pixels.
std::string at(float x, float y) {
  return std::to_string(static_cast<int>(x)) + " " + std::to_string(static_cast<int>(y));
}

// Input that arrives between two frames (a slow frame, a quick tap) is each handled once: three
// taps of Right within one frame step three frames, and a click whose press and release fall in
// the same frame still picks. Before, input was polled once per frame and these were lost.
TEST(EditorInput, EventsWithinOneFrameAreEachHandledOnce) {
  // The mannequin is framed in the middle of the 3D view: its torso is at the view's centre.
  const nlohmann::json layout = run_script("demo:mannequin", "", 2);
  ASSERT_TRUE(layout.is_object());
  const ui::Rect view = rect_of(layout["viewport"]);
  const std::string centre = std::to_string(view.x + view.width / 2) + " " + std::to_string(view.y + view.height / 2);
  const nlohmann::json r = run_script("demo:mannequin",
                                      "1 key right\n1 key right\n1 key right\n"
                                      "2 move " +
                                          centre +
                                          "\n2 click left\n"
                                          "3 key f1\n",
                                      6, "--no-bones");  // no bone in front of the torso to take the click
  ASSERT_TRUE(r.is_object());
  EXPECT_NEAR(r["time_s"].get<double>(), 3.0 / 30.0, 1e-6);
  EXPECT_FALSE(r["playing"].get<bool>());
  EXPECT_TRUE(r["picked"].is_object()) << r.dump();
  EXPECT_TRUE(r["show_help"].get<bool>());
  EXPECT_TRUE(r["panels"].contains("Help"));
}

// A drag in the 3D view orbits the camera; a click on the panels does not pick through them.
TEST(EditorInput, ADragOrbitsAndAClickOnAPanelPicksNothing) {
  const nlohmann::json still = run_script("demo:mannequin", "1 move 100 600\n1 click left\n", 4);
  const nlohmann::json dragged =
      run_script("demo:mannequin", "1 move 600 400\n2 press left\n3 move 640 400\n4 move 700 420\n5 release left\n", 8);
  ASSERT_TRUE(still.is_object() && dragged.is_object());
  EXPECT_TRUE(still["picked"].is_null());
  EXPECT_TRUE(dragged["picked"].is_null());  // a drag is not a click
  EXPECT_GT(std::abs(dragged["camera"]["yaw"].get<double>() - still["camera"]["yaw"].get<double>()), 0.05);
}

TEST(EditorInput, ABadScriptIsNamedWithItsLineAndExitsTwo) {
  const std::string path = testing::TempDir() + "/rigscope_bad_script.txt";
  std::ofstream(path, std::ios::trunc) << "1 key right\n2 jump\n";
  const auto [code, err] =
      run_with_stderr("'" + std::string(RIGSCOPE_EXE) + "' demo:arm --frames=3 --script '" + path + "'");
  EXPECT_EQ(code, 2);
  EXPECT_EQ(err, "rigscope: input script '" + path + "' line 2: unknown step 'jump'\n");
  const auto [missing_code, missing_err] =
      run_with_stderr("'" + std::string(RIGSCOPE_EXE) + "' demo:arm --frames=3 --script /nonexistent/s.txt");
  EXPECT_EQ(missing_code, 2);
  EXPECT_NE(missing_err.find("cannot read the input script"), std::string::npos) << missing_err;
}

// A counted run plays its whole script, whose frames count from the first with the model loaded:
// a step after frame N still runs (a slow load once left a 12-frame run no frames for its
// clicks); a model that never loads ends the run with exit 2, not a wait for a script that
// cannot start.
TEST(EditorInput, ACountedRunWaitsForItsScriptButNotForAModelThatFailed) {
  const nlohmann::json late = run_script("demo:arm", "6 key q\n", 3);
  ASSERT_TRUE(late.is_object());
  EXPECT_EQ(late["skinning"], "dqs");
  EXPECT_GE(late["frames"].get<int>(), 6);
  const std::string path = testing::TempDir() + "/rigscope_late_script.txt";
  std::ofstream(path, std::ios::trunc) << "6 key q\n";
  const auto [code, err] =
      run_with_stderr("'" + std::string(RIGSCOPE_EXE) + "' /nonexistent/model.glb --frames=3 --script '" + path + "'");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("/nonexistent/model.glb"), std::string::npos) << err;
}

// A counted run's N frames count from the first with the model loaded: a load that takes many
// frames (400,000 vertices) still leaves N frames with the model, so ImGui has sized its panels
// before the report and screenshot. Counted from the start, the run ended on the model's first
// frame (a slow CesiumMan load in the sanitized build left EditorJoint and EditorSkeleton a
// panel or tooltip of its first frame).
TEST(EditorInput, ACountedRunsFramesCountFromTheModelsFirst) {
  const nlohmann::json slow = run_script("synthetic:400000x65", "", 3);
  ASSERT_TRUE(slow.is_object());
  EXPECT_GT(slow["frames"].get<int>(), 3) << "the load took no frame: this test needs a slower model";
  EXPECT_EQ(slow["frames_with_model"].get<int>(), 3);
  const nlohmann::json quick = run_script("demo:arm", "", 3);
  ASSERT_TRUE(quick.is_object());
  EXPECT_EQ(quick["frames_with_model"].get<int>(), 3);
}

// The share of the pixels of `r` (inset by 4) that show the 3D view's background colour.
double background_share(const Image& img, const ui::Rect& r) {
  const glm::ivec3 bg(41, 43, 48);  // render::DrawOptions::background in 8 bits
  int hits = 0, total = 0;
  for (int y = static_cast<int>(r.y) + 4; y < static_cast<int>(r.y + r.height) - 4 && y < img.height; y += 3)
    for (int x = static_cast<int>(r.x) + 4; x < static_cast<int>(r.x + r.width) - 4 && x < img.width; x += 3) {
      ++total;
      hits += glm::length(glm::vec3(img.at(x, y) - bg)) < 6.0f ? 1 : 0;
    }
  return total ? static_cast<double>(hits) / total : 0.0;
}

// The window's panels and 3D view from a report and its screenshot: all eight panels inside the
// window, none overlapping another or the view, each at least 200 x 80, the view at least 60% of
// the width; the view's pixels are the 3D background and the panels' are not.
void expect_laid_out(const nlohmann::json& r, const Image& shot, int w, int h) {
  ASSERT_TRUE(r.is_object());
  EXPECT_EQ(r["window"][0].get<int>(), w);
  EXPECT_EQ(r["window"][1].get<int>(), h);
  const ui::Rect view = rect_of(r["viewport"]);
  EXPECT_GE(view.width, 0.6f * static_cast<float>(w));
  std::vector<std::pair<std::string, ui::Rect>> rects = {{"viewport", view}};
  for (const char* name : {"Scene", "Skeleton", "Open", "View", "Timeline", "Weights", "Joint", "Vertex"}) {
    ASSERT_TRUE(r["panels"].contains(name)) << name << " " << r["panels"].dump();
    rects.push_back({name, rect_of(r["panels"][name])});
  }
  for (size_t i = 0; i < rects.size(); ++i) {
    const ui::Rect& a = rects[i].second;
    EXPECT_GE(a.x, 0.0f) << rects[i].first;
    EXPECT_GE(a.y, 0.0f) << rects[i].first;
    EXPECT_LE(a.x + a.width, static_cast<float>(w) + 0.5f) << rects[i].first;
    EXPECT_LE(a.y + a.height, static_cast<float>(h) + 0.5f) << rects[i].first;
    EXPECT_GE(a.width, 200.0f) << rects[i].first;
    EXPECT_GE(a.height, 80.0f) << rects[i].first;
    for (size_t k = 0; k < i; ++k) {
      const ui::Rect& b = rects[k].second;
      const bool apart = a.x + a.width <= b.x + 0.5f || b.x + b.width <= a.x + 0.5f || a.y + a.height <= b.y + 0.5f ||
                         b.y + b.height <= a.y + 0.5f;
      EXPECT_TRUE(apart) << rects[i].first << " overlaps " << rects[k].first;
    }
  }
  ASSERT_EQ(shot.width, w);
  ASSERT_EQ(shot.height, h);
  EXPECT_GT(background_share(shot, view), 0.3) << "the 3D view is not where the report says";
  for (size_t i = 1; i < rects.size(); ++i) EXPECT_LT(background_share(shot, rects[i].second), 0.05) << rects[i].first;
}

// The layout follows the window: at 1600 x 1000, at 1280 x 720, and after a resize within one run.
TEST(EditorLayout, PanelsTileTheWindowAtEverySizeAndAfterAResize) {
  const std::string shot = testing::TempDir() + "/rigscope_layout_" + std::to_string(getpid()) + ".png";
  struct Case {
    int w, h;
    std::string script;
  };
  for (const Case& c : {Case{1600, 1000, ""}, Case{1280, 720, ""}, Case{1280, 720, "2 resize 1280 720\n"}}) {
    const std::string size = c.script.empty() ? std::to_string(c.w) + "," + std::to_string(c.h) : "1600,1000";
    const nlohmann::json r =
        run_script("demo:mannequin", c.script, 8, "--window-size " + size + " --screenshot '" + shot + "'");
    SCOPED_TRACE(size + (c.script.empty() ? "" : " resized"));
    expect_laid_out(r, load_png(shot), c.w, c.h);
  }
}

// Dragging the splitter between the left panels and the 3D view moves the view's left edge with
// the cursor; collapsing the left side gives the view its width.
TEST(EditorLayout, ASplitterDragMovesTheViewsEdge) {
  const nlohmann::json before = run_script("demo:mannequin", "", 4, "--window-size 1280,720");
  ASSERT_TRUE(before.is_object());
  const ui::Rect view = rect_of(before["viewport"]);
  const std::string x = std::to_string(view.x - 3.0f);
  const nlohmann::json after =
      run_script("demo:mannequin",
                 "1 move " + x + " 400\n2 press left\n3 move " + std::to_string(view.x + 57.0f) + " 400\n4 move " +
                     std::to_string(view.x + 77.0f) + " 400\n5 release left\n",
                 8, "--window-size 1280,720");
  ASSERT_TRUE(after.is_object());
  EXPECT_NEAR(rect_of(after["viewport"]).x, view.x + 80.0f, 2.0f);
  EXPECT_TRUE(after["picked"].is_null());  // a splitter drag is not a pick
}

// Reading weights without a click: the cursor over the mesh reports the vertex under it (the
// tooltip shows its weights), and each view that has a legend shows it over the 3D view.
TEST(EditorReadout, HoverFindsTheVertexAndEveryViewWithALegendShowsIt) {
  const nlohmann::json layout = run_script("demo:mannequin", "", 2);
  ASSERT_TRUE(layout.is_object());
  const ui::Rect view = rect_of(layout["viewport"]);
  const std::string centre = std::to_string(view.x + view.width / 2) + " " + std::to_string(view.y + view.height / 2);
  for (const render::ViewModeInfo& row : render::view_modes()) {
    const nlohmann::json r =
        run_script("demo:mannequin", "1 move " + centre + "\n", 4, std::string("--view ") + row.name);
    ASSERT_TRUE(r.is_object()) << row.name;
    EXPECT_TRUE(r["hover"].is_object() && r["hover"].contains("vertex")) << row.name << ": " << r["hover"].dump();
    EXPECT_EQ(r["panels"].contains("Legend"), row.legend != render::LegendKind::kNone) << row.name;
    if (r["panels"].contains("Legend")) {  // over the 3D view, inside it
      const ui::Rect legend = rect_of(r["panels"]["Legend"]);
      EXPECT_GE(legend.x, view.x);
      EXPECT_LE(legend.y + legend.height, view.y + view.height + 0.5f);
    }
  }
  // Off the view, nothing is hovered.
  const nlohmann::json off = run_script("demo:mannequin", "1 move 5 5\n", 4);
  EXPECT_TRUE(off["hover"].is_null());
}

// Paused and untouched, the editor waits for input instead of redrawing the same frame; playing,
// it redraws continuously. Both runs last 2 s of wall time (--seconds).
TEST(EditorIdle, APausedEditorWaitsForInputAndAPlayingOneRedraws) {
  auto frames_in_two_seconds = [](const std::string& extra) {
    const std::string report = testing::TempDir() + "/rigscope_idle_" + std::to_string(getpid()) + ".json";
    const auto [code, err] =
        run_with_stderr("'" + std::string(RIGSCOPE_EXE) + "' demo:arm --seconds 2 --report '" + report + "' " + extra);
    EXPECT_EQ(code, 0) << err;
    std::ifstream in(report);
    return in ? nlohmann::json::parse(in)["frames"].get<int>() : -1;
  };
  const int paused = frames_in_two_seconds("");
  const int playing = frames_in_two_seconds("--play");
  EXPECT_GE(paused, 1);
  EXPECT_LE(paused, 12);  // a few frames to settle, then one per 0.5 s timeout
  EXPECT_GT(playing, 2 * paused);
}

// The Joint panel fits its column: at 1280 x 720 and 1600 x 1000, with a joint of CesiumMan
// selected (translation, rotation and scale keyed), nothing in it is wider than the panel and no
// table inside it scrolls sideways (the report's "overflow_x"); a click on a key marker of the
// rotation plot moves the time to that key, read from the model, and pauses.
TEST(EditorJoint, ThePanelFitsItsColumnAndAClickOnAKeyMarkerGoesToThatKey) {
  const std::string model = std::string(RIGSCOPE_SHARED_MODELS) + "/cesium_man.gltf";
  if (!std::filesystem::exists(model)) GTEST_SKIP() << model << " is absent";
  io::LoadResult loaded = session::load_source(model);
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  const rig::Rig& rig = *loaded.rig;
  ASSERT_FALSE(rig.clips.empty());
  const rig::Clip& clip = rig.clips[0];
  // The first joint whose three channels all have keys, so that every block is a full one.
  int joint = -1;
  for (int j = 0; j < rig.skeleton.joint_count() && joint < 0; ++j) {
    const rig::JointChannels& c = clip.joints[static_cast<size_t>(j)];
    if (c.translation.count > 2 && c.rotation.count > 2 && c.scale.count > 2) joint = j;
  }
  ASSERT_GE(joint, 0);
  const std::string name = rig.skeleton.names[static_cast<size_t>(joint)];
  const std::string args = "--joint '" + name + "' --window-size ";

  for (const char* size : {"1600,1000", "1280,720"}) {
    // Frames count from the start, the script's from the model's first: 12 leave the panel a few
    // frames with the model to settle (ImGui sizes a window's content one frame late).
    const nlohmann::json r = run_script(model, "", 12, args + size);
    ASSERT_TRUE(r.is_object());
    SCOPED_TRACE(size);
    EXPECT_EQ(r["selected_joint"], name);
    ASSERT_TRUE(r["panels"].contains("Joint"));
    for (const auto& panel : r["overflow_x"]) EXPECT_NE(panel, "Joint") << r["overflow_x"].dump();
  }

  // Scroll the panel down until the rotation plot is in view.
  const nlohmann::json first = run_script(model, "", 2, args + "1280,720");
  ASSERT_TRUE(first.is_object());
  const ui::Rect panel = rect_of(first["panels"]["Joint"]);
  const std::string inside =
      std::to_string(panel.x + panel.width / 2) + " " + std::to_string(panel.y + panel.height / 2);
  std::string scroll;
  nlohmann::json plot;
  for (int notches = 0; notches <= 12 && plot.is_null(); notches += 2) {
    scroll = "1 move " + inside + "\n2 scroll -" + std::to_string(notches) + "\n";
    const nlohmann::json r = run_script(model, scroll, 12, args + "1280,720");
    ASSERT_TRUE(r.is_object());
    if (r["joint_plots"].contains("rotation")) plot = r["joint_plots"]["rotation"];
    for (const auto& p : r["overflow_x"]) EXPECT_NE(p, "Joint") << "scrolled " << notches;
  }
  ASSERT_FALSE(plot.is_null()) << "the rotation plot never came into view";

  // A key a third of the way in: neither the first nor one the playing time reaches by itself.
  const rig::Track& track = clip.joints[static_cast<size_t>(joint)].rotation;
  const int key = static_cast<int>(track.count / 3);
  const float key_time_s = clip.times_s(track)[key];
  const float x0 = plot["time_axis"][0].get<float>(), x1 = plot["time_axis"][1].get<float>();
  const float x = x0 + (x1 - x0) * key_time_s / clip.duration_s;
  const std::string marker = std::to_string(x) + " " + std::to_string(plot["marker_y"].get<float>());
  const nlohmann::json clicked =
      run_script(model, scroll + "3 move " + marker + "\n4 click left\n", 14, args + "1280,720 --play");
  ASSERT_TRUE(clicked.is_object());
  EXPECT_NEAR(clicked["time_s"].get<double>(), key_time_s, 1e-5);
  EXPECT_FALSE(clicked["playing"].get<bool>());
  // The same run without the click keeps playing, elsewhere than the key.
  const nlohmann::json played = run_script(model, scroll + "3 move " + marker + "\n", 14, args + "1280,720 --play");
  ASSERT_TRUE(played.is_object());
  EXPECT_TRUE(played["playing"].get<bool>());
  EXPECT_GT(std::abs(played["time_s"].get<double>() - key_time_s), 1e-3);
}

// The difference view (issue 13.2): the authored weights against themselves are blue over the
// whole mesh; the nearest scheme against them is red in bands where it binds the other joint of
// a bend (the authored weights blend there), and blue between.
TEST(RenderDifference, TheAuthoredWeightsMatchThemselvesAndNearestDiffersAtTheBends) {
  const std::string args = std::string(kFront) + "--bind-pose --view difference ";
  const Image same = render_arm(args + "--scheme authored");
  const Image nearest = render_arm(args + "--scheme nearest");
  const glm::ivec3 bg = same.at(2, 2);
  int mesh = 0, blue = 0, red = 0, red_nearest = 0, blue_nearest = 0;
  for (int y = 0; y < same.height; ++y)
    for (int x = 0; x < same.width; ++x) {
      const glm::ivec3 c = same.at(x, y), n = nearest.at(x, y);
      if (glm::length(glm::vec3(c - bg)) < 20.0f) continue;
      ++mesh;
      blue += c.b > 2 * std::max(c.r, c.g) ? 1 : 0;
      red += c.r > 2 * std::max(c.g, c.b) ? 1 : 0;
      red_nearest += n.r > 2 * std::max(n.g, n.b) ? 1 : 0;
      blue_nearest += n.b > 2 * std::max(n.r, n.g) ? 1 : 0;
    }
  ASSERT_GT(mesh, 500);
  EXPECT_GT(blue, mesh * 9 / 10) << blue << " of " << mesh;
  EXPECT_EQ(red, 0);
  EXPECT_GT(red_nearest, mesh / 10) << red_nearest << " of " << mesh;
  EXPECT_GT(blue_nearest, mesh / 10) << blue_nearest << " of " << mesh;
}

// The Weights panel's "vs authored" line gives rigscope compare's figures for the current scheme,
// and nothing for the authored weights themselves.
TEST(EditorInput, TheWeightsPanelComparesTheSchemeWithTheAuthoredWeightsAsCompareDoes) {
  const nlohmann::json r = run_script("demo:mannequin", "", 3, "--scheme segment");
  ASSERT_TRUE(r.is_object());
  ASSERT_TRUE(r["vs_authored"].is_object()) << r.dump();
  const std::string json = testing::TempDir() + "/rigscope_compare_" + std::to_string(getpid()) + ".json";
  ASSERT_EQ(std::system(
                ("'" + std::string(RIGSCOPE_EXE) + "' compare demo:mannequin --scheme segment --json > '" + json + "'")
                    .c_str()),
            0);
  std::ifstream in(json);
  const nlohmann::json c = nlohmann::json::parse(in);
  EXPECT_NEAR(r["vs_authored"]["mean_l1"].get<double>(), c["schemes"][0]["mean_l1"].get<double>(), 1e-9);
  EXPECT_NEAR(r["vs_authored"]["dominant_agreement"].get<double>(), c["schemes"][0]["dominant_agreement"].get<double>(),
              1e-9);
  EXPECT_NEAR(r["vs_authored"]["share_l1_above_half"].get<double>(),
              c["schemes"][0]["share_l1_above_half"].get<double>(), 1e-9);
  EXPECT_NEAR(r["vs_authored"]["deformation_mean_percent"].get<double>(),
              c["schemes"][0]["deformation"]["mean_percent"].get<double>(), 1e-9);
  EXPECT_NEAR(r["vs_authored"]["deformation_max_percent"].get<double>(),
              c["schemes"][0]["deformation"]["max_percent"].get<double>(), 1e-9);
  EXPECT_EQ(r["vs_authored"]["moved_over_1_percent"], c["schemes"][0]["deformation"]["moved_over_1_percent"]);
  EXPECT_TRUE(run_script("demo:mannequin", "", 3, "--scheme authored")["vs_authored"].is_null());
  // The solving schemes' settings from the command line reach the editor and its weights: heat
  // with one influence per vertex gives the figures compare gives for it.
  const nlohmann::json h = run_script("demo:mannequin", "", 3, "--scheme heat --max-influences 1");
  ASSERT_TRUE(h["vs_authored"].is_object()) << h.dump();
  EXPECT_EQ(h["settings"]["max_influences"], 1);
  ASSERT_EQ(std::system(("'" + std::string(RIGSCOPE_EXE) +
                         "' compare demo:mannequin --scheme heat --max-influences 1 --json > '" + json + "'")
                            .c_str()),
            0);
  std::ifstream again(json);
  const nlohmann::json hc = nlohmann::json::parse(again);
  EXPECT_EQ(hc["schemes"][0]["weights"]["max_influences"], 1);
  EXPECT_NEAR(h["vs_authored"]["mean_l1"].get<double>(), hc["schemes"][0]["mean_l1"].get<double>(), 1e-9);
}

// The 4-influences view (issue 13.3): blue over the arm, whose vertices have at most 2
// influences; on Blender's FBX export, whose vertices have up to 6, warmer colours where keeping
// 4 of them moves the mesh.
TEST(RenderDifference, TheFourInfluencesViewShowsMotionOnlyWhereAVertexHasMore) {
  auto warm = [](const Image& img) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const glm::ivec3 c = img.at(x, y);
        n += (c.r > 120 || c.g > 150) && c.b < 100 ? 1 : 0;  // green to red on the ramp
      }
    return n;
  };
  EXPECT_EQ(warm(render_arm(std::string(kFront) + "--no-grid --animation-time 0.5 --view four-influences")), 0);
  const std::string fbx = std::string(RIGSCOPE_ASSIMP_MODELS) + "/FBX/animation_with_skeleton.fbx";
  if (!std::filesystem::exists(fbx)) GTEST_SKIP() << fbx << " is absent";
  EXPECT_GT(warm(render_source("'" + fbx + "'", "--no-grid --animation-time 0.4 --view four-influences", 480, 360)),
            20);
}

// A switches between the authored weights and the last computed scheme.
TEST(EditorInput, ATogglesBetweenTheAuthoredWeightsAndTheLastComputedScheme) {
  const nlohmann::json once = run_script("demo:arm", "2 key a\n", 4, "--scheme two-bone");
  const nlohmann::json twice = run_script("demo:arm", "2 key a\n3 key a\n", 5, "--scheme two-bone");
  ASSERT_TRUE(once.is_object());
  ASSERT_TRUE(twice.is_object());
  EXPECT_EQ(once["scheme"], "authored");
  EXPECT_EQ(twice["scheme"], "two-bone");
}

// A cube's OBJ, its faces' normals outward, the triangles counter-clockwise seen from outside, or
// clockwise with `clockwise`.
std::string cube_obj(bool clockwise) {
  std::string obj;
  for (int x : {-1, 1})
    for (int y : {-1, 1})
      for (int z : {-1, 1}) obj += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
  auto corner = [](const glm::ivec3& p) { return 1 + (p.x > 0 ? 4 : 0) + (p.y > 0 ? 2 : 0) + (p.z > 0 ? 1 : 0); };
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {1, -1}) {
      glm::ivec3 n(0), u(0), v(0);
      n[axis] = side;
      u[(axis + 1) % 3] = 1;
      v[(axis + 2) % 3] = 1;
      if (side < 0) std::swap(u, v);  // u x v = n: the corners below run counter-clockwise
      obj += "vn " + std::to_string(n.x) + " " + std::to_string(n.y) + " " + std::to_string(n.z) + "\n";
      const int vn = 1 + 2 * axis + (side > 0 ? 0 : 1);
      const int c[4] = {corner(n - u - v), corner(n + u - v), corner(n + u + v), corner(n - u + v)};
      for (const glm::ivec3& t : {glm::ivec3(c[0], c[1], c[2]), glm::ivec3(c[0], c[2], c[3])}) {
        const glm::ivec3 w = clockwise ? glm::ivec3(t.x, t.z, t.y) : t;
        obj += "f " + std::to_string(w.x) + "//" + std::to_string(vn) + " " + std::to_string(w.y) + "//" +
               std::to_string(vn) + " " + std::to_string(w.z) + "//" + std::to_string(vn) + "\n";
      }
    }
  return obj;
}

// Closed meshes are drawn with their back faces culled, on whichever winding is the file's: the
// cube wound clockwise draws exactly as the counter-clockwise one (culling the wrong side would
// show the inside's far faces, shaded away from the light), and both show lit faces.
TEST(RenderFacing, AClosedMeshWoundEitherWayDrawsTheSame) {
  const std::string dir = testing::TempDir() + "/rigscope_facing_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/ccw.obj", std::ios::trunc) << cube_obj(false);
  std::ofstream(dir + "/cw.obj", std::ios::trunc) << cube_obj(true);
  for (const char* view : {"", "--camera front", "--camera top"}) {
    const Image ccw = render_source("'" + dir + "/ccw.obj'", std::string("--no-grid ") + view, 160, 120);
    const Image cw = render_source("'" + dir + "/cw.obj'", std::string("--no-grid ") + view, 160, 120);
    ASSERT_EQ(ccw.rgba.size(), cw.rgba.size());
    ASSERT_FALSE(ccw.rgba.empty());
    int differing = 0, bright = 0;
    for (int y = 0; y < ccw.height; ++y)
      for (int x = 0; x < ccw.width; ++x) {
        differing += glm::length(glm::vec3(ccw.at(x, y) - cw.at(x, y))) > 3.0f ? 1 : 0;
        bright += ccw.at(x, y).r > 120 ? 1 : 0;
      }
    EXPECT_EQ(differing, 0) << view;
    EXPECT_GT(bright, 500) << view;  // the cube's lit faces are in the picture
  }
  std::filesystem::remove_all(dir);
}

// `render --pose` bends the arm by hand: the forearm's half of the image changes, the upper arm's
// does not; a bad pose file is one line and exit 2, and the output never replaces the pose file.
TEST(RenderPose, AHandPoseFileBendsTheArm) {
  const std::string dir = testing::TempDir() + "/rigscope_render_pose_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  const std::string pose = dir + "/pose.json";
  std::ofstream(pose, std::ios::trunc) << R"({"joints": {"forearm": {"euler_xyz_deg": [0, 0, 60]}}})";
  const std::string args = std::string(kFront) + "--bind-pose ";
  const Image straight = render_arm(std::string(kFront) + "--animation-time 0");
  const Image bent = render_arm(std::string(kFront) + "--animation-time 0 --pose '" + pose + "'");
  // The framing follows the posed mesh, so compare shapes: the straight arm is a long thin
  // silhouette; bent 60 degrees at the forearm, its end rises and the silhouette gets taller.
  auto aspect = [](const Image& img) {
    const glm::ivec3 bg = img.at(2, 2);
    int x0 = img.width, x1 = -1, y0 = img.height, y1 = -1;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        if (glm::length(glm::vec3(img.at(x, y) - bg)) > 40.0f) {
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    return x1 > x0 ? static_cast<float>(y1 - y0 + 1) / static_cast<float>(x1 - x0 + 1) : 0.0f;
  };
  EXPECT_GT(aspect(bent), 1.5f * aspect(straight)) << aspect(bent) << " vs " << aspect(straight);
  std::ofstream(pose, std::ios::trunc) << R"({"joints": {"nope": {"euler_xyz_deg": [0, 0, 60]}}})";
  const auto [code, err] = run_with_stderr("'" + std::string(RIGSCOPE_EXE) + "' render demo:arm --output '" + dir +
                                           "/x.png' --pose '" + pose + "'");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("no joint named 'nope'"), std::string::npos) << err;
  const auto [same_code, same_err] = run_with_stderr("'" + std::string(RIGSCOPE_EXE) + "' render demo:arm --output '" +
                                                     pose + "' --pose '" + pose + "'");
  EXPECT_EQ(same_code, 2);
  EXPECT_NE(same_err.find("refusing to write over the input"), std::string::npos) << same_err;
  std::filesystem::remove_all(dir);
}

// The editor's hand pose file: --pose poses the first model at start; "save" writes the posed
// joints to the field's file (by default MODEL.pose.json in the current folder) and "load"
// replaces the hand pose by a file's; a pose file that names a joint the model lacks is one
// line on stderr and exit 2 with --frames.
TEST(EditorPose, StartsFromAPoseFileSavesItAndLoadsItBack) {
  const std::string dir = testing::TempDir() + "/rigscope_editor_pose_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/bend.json") << R"({"joints": {"forearm": {"euler_xyz_deg": [0, 0, 60]}}})";
  std::ofstream(dir + "/twist.json") << R"({"joints": {"wrist": {"quaternion": [0.5, 0, 0, 0.8660254]}}})";
  // Runs the editor in `dir` on the arm with the forearm selected; returns its report.
  auto run = [&](const std::string& script, int frames, const std::string& pose) {
    std::ofstream(dir + "/script.txt", std::ios::trunc) << script;
    std::filesystem::remove(dir + "/report.json");
    const auto [code, err] =
        run_with_stderr("cd '" + dir + "' && '" + std::string(RIGSCOPE_EXE) +
                        "' demo:arm --window-size 1400,900 --joint forearm --script script.txt --report report.json "
                        "--frames=" +
                        std::to_string(frames) + " --pose " + pose);
    EXPECT_EQ(code, 0) << err;
    std::ifstream in(dir + "/report.json");
    return in ? nlohmann::json::parse(in) : nlohmann::json();
  };
  const nlohmann::json start = run("", 3, "bend.json");
  ASSERT_TRUE(start.is_object());
  ASSERT_EQ(start["hand_pose"].size(), 1u) << start["hand_pose"].dump();
  EXPECT_NEAR(start["hand_pose"]["forearm"][2].get<double>(), 0.5, 1e-5);  // 60 degrees about z
  EXPECT_EQ(start["pose_path"], "demo_arm.pose.json");
  const ui::Rect save = rect_of(start["pose_controls"]["save"]), load = rect_of(start["pose_controls"]["load"]);
  ASSERT_GT(save.width, 0.0f);
  ASSERT_GT(load.width, 0.0f);

  const nlohmann::json saved =
      run("1 move " + at(save.x + save.width / 2, save.y + save.height / 2) + "\n2 click left\n", 5, "bend.json");
  ASSERT_TRUE(saved.is_object());
  EXPECT_NE(saved["status"].get<std::string>().find("saved the hand pose (1 joint)"), std::string::npos)
      << saved["status"];
  std::ifstream file(dir + "/demo_arm.pose.json");
  ASSERT_TRUE(file) << "no pose file written";
  const nlohmann::json written = nlohmann::json::parse(file);
  ASSERT_EQ(written["joints"].size(), 1u) << written.dump();
  for (int c = 0; c < 4; ++c)
    EXPECT_NEAR(written["joints"]["forearm"]["quaternion"][c].get<double>(),
                start["hand_pose"]["forearm"][c].get<double>(), 1e-6);

  // Started with another pose (the wrist twisted), "load" brings back the saved one in its place.
  const nlohmann::json loaded =
      run("1 move " + at(load.x + load.width / 2, load.y + load.height / 2) + "\n2 click left\n", 5, "twist.json");
  ASSERT_TRUE(loaded.is_object());
  EXPECT_EQ(loaded["hand_pose"].size(), 1u) << loaded["hand_pose"].dump();
  EXPECT_TRUE(loaded["hand_pose"].contains("forearm")) << loaded["hand_pose"].dump();
  EXPECT_NE(loaded["status"].get<std::string>().find("loaded the hand pose"), std::string::npos) << loaded["status"];

  std::ofstream(dir + "/bad.json") << R"({"joints": {"nope": {"euler_xyz_deg": [0, 0, 60]}}})";
  const auto [code, err] = run_with_stderr("cd '" + dir + "' && '" + std::string(RIGSCOPE_EXE) +
                                           "' demo:arm --window-size 1400,900 --frames=2 --pose bad.json");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("no joint named 'nope'"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  std::filesystem::remove_all(dir);
}

// Dragging a ring of the selected joint's rotation gizmo poses it by hand: the report names the
// joint with a rotation about that ring's axis, and the press did not pick or orbit. The test
// places the camera as the editor does on load (framed on the posed rig, the default angles).
TEST(EditorGizmo, DraggingARingTurnsTheSelectedJointAboutItsAxis) {
  const nlohmann::json layout = run_script("demo:arm", "", 2, "--joint forearm");
  ASSERT_TRUE(layout.is_object());
  const ui::Rect view = rect_of(layout["viewport"]);
  const glm::vec2 viewport(view.width, view.height);
  rig::Rig arm;
  ASSERT_TRUE(rig::make_demo_rig("arm", &arm));
  rig::Pose pose;
  pose.reset(arm.skeleton, &arm.clips[0]);
  pose.evaluate(arm.skeleton, arm.clips[0], 0.0f, true);
  std::vector<glm::vec3> scratch;
  const std::vector<uint8_t> deforming = rig::deforming_joints(arm);
  render::OrbitCamera camera;
  camera.frame(session::framing_bounds(arm, pose, deforming.data(), &scratch), viewport.x / viewport.y);
  const glm::mat4 vp = camera.projection(viewport.x / viewport.y) * camera.view();
  const int forearm = rig::find_joint(arm.skeleton, "forearm");
  const render::RotateGizmo g = render::rotate_gizmo(pose.model()[static_cast<size_t>(forearm)],
                                                     render::gizmo_radius(render::mesh_bounds(arm).radius()));
  // A point of the Z ring (the joint's own z axis) that no other ring is near, and a second one a
  // sixth of a turn on.
  glm::vec2 from(0.0f), to(0.0f);
  bool found = false;
  for (int k = 0; k < 48 && !found; ++k) {
    const float a = 6.2831853f * static_cast<float>(k) / 48.0f;
    glm::vec3 u =
        glm::normalize(glm::cross(g.axes[2], std::fabs(g.axes[2].x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
    glm::vec3 v = glm::cross(g.axes[2], u);
    float depth = 0.0f;
    glm::vec2 p, q;
    if (!render::project_to_pixels(vp, viewport, g.center + g.radius * (std::cos(a) * u + std::sin(a) * v), &p, &depth))
      continue;
    const float b = a + 1.0472f;
    render::project_to_pixels(vp, viewport, g.center + g.radius * (std::cos(b) * u + std::sin(b) * v), &q, &depth);
    if (render::pick_gizmo_axis(g, vp, viewport, p, 6.0f) == 2 && glm::length(q - p) > 15.0f) {
      from = p;
      to = q;
      found = true;
    }
  }
  ASSERT_TRUE(found);
  auto at = [&](const glm::vec2& p) { return std::to_string(view.x + p.x) + " " + std::to_string(view.y + p.y); };
  const glm::vec2 mid = 0.5f * (from + to);
  const nlohmann::json r = run_script(
      "demo:arm",
      "1 move " + at(from) + "\n2 press left\n3 move " + at(mid) + "\n4 move " + at(to) + "\n5 release left\n", 8,
      "--joint forearm");
  ASSERT_TRUE(r.is_object());
  ASSERT_TRUE(r["hand_pose"].contains("forearm")) << r["hand_pose"].dump();
  const nlohmann::json q = r["hand_pose"]["forearm"];
  EXPECT_LT(std::fabs(q[0].get<float>()) + std::fabs(q[1].get<float>()), 1e-4f);  // about z only
  EXPECT_GT(std::fabs(q[2].get<float>()), 0.2f);                                  // by a real angle
  EXPECT_EQ(r["hand_pose"].size(), 1u);
  EXPECT_TRUE(r["picked"].is_null());
  EXPECT_NEAR(r["camera"]["yaw"].get<double>(), layout["camera"]["yaw"].get<double>(), 1e-6);  // no orbit
}

// The models of issue 12.9's check: the demos, CesiumMan and the skinned assimp-testmodels.
std::vector<std::string> fit_models() {
  const std::string a = std::string(RIGSCOPE_ASSIMP_MODELS) + "/";
  return {"demo:arm",
          "demo:mannequin",
          "demo:tentacle",
          std::string(RIGSCOPE_SHARED_MODELS) + "/cesium_man.gltf",
          a + "X/Testwuson.X",
          a + "X/BCN_Epileptic.X",
          a + "FBX/animation_with_skeleton.fbx",
          a + "FBX/huesitos.fbx",
          a + "glTF2/simple_skin/simple_skin.gltf",
          a + "MD5/SimpleCube.md5mesh",
          a + "SMD/WusonSMD.smd"};
}

// The joint with the longest name that the file binds vertices to (the widest rows and titles),
// skipping names the shell's quotes cannot hold; "" when there is none.
std::string longest_bone_name(const rig::Rig& rig) {
  std::string name;
  for (int j = 0; j < rig.skeleton.joint_count(); ++j) {
    const std::string& n = rig.skeleton.names[static_cast<size_t>(j)];
    if (rig.skeleton.is_bone(j) && n.find('\'') == std::string::npos && n.size() > name.size()) name = n;
  }
  return name;
}

// A script that clicks a 9 x 9 grid over the middle of the 3D view `view` in frame 3 (after the
// camera has framed the model): the last click that lands on the mesh picks its vertex. (The
// sanitized CI three times ended with no vertex picked: its load came after frame 9 of the
// 12-frame run, which then ended before the script's frame 3 and its clicks; a counted run now
// waits for its script, app/editor.cpp finish_frame.)
std::string click_grid(const ui::Rect& view) {
  // From the centre outwards, where every framed model is, so that the first click is the
  // likeliest hit.
  std::vector<std::pair<int, int>> order;
  for (int i = -4; i <= 4; ++i)
    for (int k = -4; k <= 4; ++k) order.push_back({i, k});
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    return a.first * a.first + a.second * a.second < b.first * b.first + b.second * b.second;
  });
  std::string script;
  for (const auto& [i, k] : order)
    script += "3 move " +
              at(view.x + view.width * (0.5f + 0.08f * static_cast<float>(i)),
                 view.y + view.height * (0.5f + 0.08f * static_cast<float>(k))) +
              "\n3 click left\n";
  return script;
}

// Issue 12.9: every panel fits its column, at 1280 x 720 and 1600 x 1000, on the demos, CesiumMan
// and the skinned assimp-testmodels, with the joint of the longest name selected and a vertex
// picked (the Vertex panel's table filled): the report's overflow_x is empty. Two view modes per
// model and size, rotating through the view table, so that each view is seen on several models.
TEST(EditorFit, EveryPanelFitsItsColumnOnEveryModelAndView) {
  const std::vector<std::pair<int, int>> sizes = {{1280, 720}, {1600, 1000}};
  std::vector<ui::Rect> views;
  for (const auto& [w, h] : sizes) {
    const nlohmann::json r =
        run_script("demo:arm", "", 2, "--window-size " + std::to_string(w) + "," + std::to_string(h));
    ASSERT_TRUE(r.is_object());
    views.push_back(rect_of(r["viewport"]));
  }
  std::vector<bool> seen(render::kViewModeCount, false);
  int run = 0, models = 0;
  for (const std::string& model : fit_models()) {
    if (model.rfind("demo:", 0) != 0 && !std::filesystem::exists(model)) {
      std::printf("skipped (absent): %s\n", model.c_str());
      continue;
    }
    io::LoadResult loaded = session::load_source(model);
    ASSERT_TRUE(loaded.ok()) << model << ": " << loaded.error;
    const std::string joint = longest_bone_name(*loaded.rig);
    ASSERT_FALSE(joint.empty()) << model;
    ++models;
    for (size_t z = 0; z < sizes.size(); ++z) {
      const std::string size = std::to_string(sizes[z].first) + "," + std::to_string(sizes[z].second);
      for (int n = 0; n < 2; ++n, ++run) {
        const render::ViewModeInfo& view = render::view_modes()[static_cast<size_t>(run) % render::kViewModeCount];
        seen[static_cast<size_t>(view.id)] = true;
        SCOPED_TRACE(model + " at " + size + ", view " + view.name);
        const nlohmann::json r =
            run_script("'" + model + "'", click_grid(views[z]), 12,
                       "--no-bones --window-size " + size + " --joint '" + joint + "' --view " + view.name);
        ASSERT_TRUE(r.is_object());
        EXPECT_EQ(r["selected_joint"], joint);
        EXPECT_TRUE(r["picked"].is_object()) << "no vertex picked";
        EXPECT_TRUE(r["overflow_x"].empty()) << r["overflow_x"].dump();
      }
    }
  }
  EXPECT_GE(models, 3);  // the demos at least
  for (size_t v = 0; v < seen.size(); ++v) EXPECT_TRUE(seen[v]) << render::view_modes()[v].name << " never ran";
}

// Issue 12.8/12.9: the Weights panel's controls stay where they are when the mode changes: its
// view combo and statistics table have the same rectangles in every view mode and under every
// scheme, with a joint selected or not (the lines that apply to one mode only are drawn disabled
// in the others, never left out).
TEST(EditorFit, TheWeightsPanelsControlsStayPutAcrossModes) {
  std::vector<std::pair<std::string, nlohmann::json>> runs;
  for (const render::ViewModeInfo& view : render::view_modes())
    for (const char* joint : {"", " --joint upper_arm_l"})
      runs.push_back({std::string(view.name) + joint,
                      run_script("demo:mannequin", "", 6, std::string("--view ") + view.name + joint)});
  for (const rig::SchemeInfo& scheme : rig::schemes())
    runs.push_back({scheme.name, run_script("demo:mannequin", "", 6, std::string("--scheme ") + scheme.name)});
  ASSERT_TRUE(runs[0].second.is_object());
  const nlohmann::json& first = runs[0].second["weights_controls"];
  ASSERT_TRUE(first.is_object());
  EXPECT_GT(first["view_combo"][2].get<float>(), 0.0f);
  EXPECT_GT(first["statistics"][1].get<float>(), first["view_combo"][1].get<float>());
  for (const auto& [what, r] : runs) {
    ASSERT_TRUE(r.is_object()) << what;
    EXPECT_EQ(r["weights_controls"], first) << what;
  }
}

// Issue 12.9: switching to the bind pose (B) leaves the Joint panel's controls where they were:
// the pose file's buttons and the channel plots keep their rectangles (the clip's blocks stay,
// greyed), where before the blocks gave way to one line of text.
TEST(EditorFit, TheJointPanelKeepsItsControlsInTheBindPose) {
  // At 1280x720 the Joint panel, scrolled down over its blocks, shows the rotation plot.
  const std::string args = "--joint thigh_l --window-size 1280,720";
  const std::string scroll = "1 move 1130 400\n2 scroll -5\n";
  const nlohmann::json clip = run_script("demo:mannequin", scroll, 6, args);
  const nlohmann::json bind = run_script("demo:mannequin", scroll + "3 key b\n", 6, args);
  ASSERT_TRUE(clip.is_object());
  ASSERT_TRUE(bind.is_object());
  EXPECT_FALSE(clip["bind_pose"].get<bool>());
  EXPECT_TRUE(bind["bind_pose"].get<bool>());
  EXPECT_EQ(bind["pose_controls"], clip["pose_controls"]);
  ASSERT_FALSE(clip["joint_plots"].empty()) << "no plot in view";
  EXPECT_EQ(bind["joint_plots"], clip["joint_plots"]);
}

TEST(EditorErrors, AContextWithoutOpenGL33IsNamed) {
  // Mesa can be told to offer an older version: the 3.3 core context then cannot be made.
  for (const char* mode : {"demo:arm --frames=3", "render demo:arm --output /dev/null"}) {
    const auto [code, err] =
        run_with_stderr(std::string("MESA_GL_VERSION_OVERRIDE=3.0 '") + RIGSCOPE_EXE + "' " + mode);
    EXPECT_EQ(code, 2) << mode;
    EXPECT_NE(err.find("no OpenGL 3.3 core context"), std::string::npos) << err;
  }
}

// A failed load's reason wraps inside the Scene panel (the left column; its width from the
// editor's report) and is drawn whole: in a narrow window, the red text of a long missing path
// takes as many lines as its characters (ImGui's font is 7 pixels a character) need at that
// width, and nothing red lies right of the panel. Before, it was one line cut at the panel's edge.
TEST(EditorErrors, AFailedLoadsLongReasonWrapsInsideTheScenePanel) {
  std::string path = "/nonexistent";
  while (path.size() < 400) path += "/a_folder_with_a_long_name_" + std::to_string(path.size());
  path += "/rig.fbx";
  const std::string shot = testing::TempDir() + "/rigscope_editor_error_" + std::to_string(getpid()) + ".png";
  const std::string report = testing::TempDir() + "/rigscope_editor_error_" + std::to_string(getpid()) + ".json";
  const auto [code, err] =
      run_with_stderr("'" + std::string(RIGSCOPE_EXE) + "' '" + path +
                      "' --frames=5 --window-size=900,700 --screenshot='" + shot + "' --report='" + report + "'");
  EXPECT_EQ(code, 2) << err;  // the first model failed
  std::ifstream report_in(report);
  ASSERT_TRUE(report_in.good()) << err;
  const nlohmann::json r = nlohmann::json::parse(report_in);
  const ui::Rect scene = rect_of(r["panels"]["Scene"]);
  const int panel_right = static_cast<int>(scene.x + scene.width);
  Image img = load_png(shot);
  std::filesystem::remove(shot);
  ASSERT_EQ(img.width, 900);
  // The error's colour is (255, 102, 89); anti-aliased edges are darker, so look for its hue.
  auto error_red = [](const glm::ivec3& c) { return c.r > 150 && c.r > 2 * c.g && c.g > c.b && c.b > 30; };
  int lines = 0, red_outside = 0;
  bool in_line = false;
  for (int y = 0; y < img.height; ++y) {
    bool row = false;
    for (int x = 0; x < img.width; ++x) {
      if (!error_red(img.at(x, y))) continue;
      if (x < panel_right)
        row = true;
      else
        ++red_outside;
    }
    if (row && !in_line) ++lines;
    in_line = row;
  }
  // The text runs inside the panel's padding and scrollbar, at most 40 pixels narrower.
  const std::string reason = "cannot load '" + path + "': no such file";
  const size_t chars_px = reason.size() * 7;
  const int at_least = static_cast<int>((chars_px + scene.width - 1) / scene.width);
  const int at_most = static_cast<int>((chars_px + scene.width - 41) / (scene.width - 40)) + 2;
  EXPECT_GE(lines, at_least) << "the reason of " << reason.size() << " characters is cut";
  EXPECT_LE(lines, at_most);  // wrapped at the panel's width, not much narrower
  EXPECT_EQ(red_outside, 0);
}

// The editor reads the model and writes only what it is asked to (here a screenshot), beside
// nothing of the model's.
TEST(EditorFiles, TheOpenedFileIsNeverWritten) {
  const std::string dir = testing::TempDir() + "/rigscope_editor_files_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "/model");
  const std::string model = dir + "/model/simple_skin.gltf";
  std::filesystem::copy_file(std::string(RIGSCOPE_ASSIMP_MODELS) + "/glTF2/simple_skin/simple_skin.gltf", model);
  std::ifstream before_in(model, std::ios::binary);
  const std::string before((std::istreambuf_iterator<char>(before_in)), std::istreambuf_iterator<char>());
  const auto stamp = std::filesystem::last_write_time(model);
  const auto [code, err] = run_with_stderr("'" + std::string(RIGSCOPE_EXE) + "' '" + model +
                                           "' --frames=5 --scheme=two-bone --screenshot='" + dir + "/shot.png'");
  EXPECT_EQ(code, 0) << err;
  std::ifstream after_in(model, std::ios::binary);
  const std::string after((std::istreambuf_iterator<char>(after_in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(after, before);
  EXPECT_EQ(std::filesystem::last_write_time(model), stamp);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir + "/model"), {}), 1);
  EXPECT_TRUE(std::filesystem::exists(dir + "/shot.png"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 2);  // model/ and shot.png
  std::filesystem::remove_all(dir);
}

// The editor's screenshot never lands on the model it opened: by path, symlink, hard link or
// "dir/../M", it is refused with one line and exit 2, and the model stays as it was.
TEST(EditorFiles, AScreenshotOverTheOpenedModelIsRefused) {
  const std::string dir = testing::TempDir() + "/rigscope_editor_shot_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "/model");
  const std::string model = dir + "/model/simple_skin.gltf";
  std::filesystem::copy_file(std::string(RIGSCOPE_ASSIMP_MODELS) + "/glTF2/simple_skin/simple_skin.gltf", model);
  std::filesystem::create_symlink(model, dir + "/link.gltf");
  std::filesystem::create_hard_link(model, dir + "/hard.gltf");
  std::ifstream before_in(model, std::ios::binary);
  const std::string before((std::istreambuf_iterator<char>(before_in)), std::istreambuf_iterator<char>());
  for (const std::string& shot :
       {model, dir + "/link.gltf", dir + "/hard.gltf", dir + "/model/../model/simple_skin.gltf"}) {
    const auto [code, err] =
        run_with_stderr("'" + std::string(RIGSCOPE_EXE) + "' '" + model + "' --frames=3 --screenshot='" + shot + "'");
    EXPECT_EQ(code, 2) << shot;
    EXPECT_EQ(err.rfind("rigscope: refusing to write over the input '", 0), 0u) << shot << ": " << err;
    std::ifstream after_in(model, std::ios::binary);
    EXPECT_EQ(std::string((std::istreambuf_iterator<char>(after_in)), std::istreambuf_iterator<char>()), before)
        << shot;
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir + "/model"), {}), 1);
  std::filesystem::remove_all(dir);
}

// The Skeleton panel's scrolling tree from a report: its rectangle, the extent of its rows and how
// far it scrolls.
struct Tree {
  ui::Rect rect;
  float content_width = 0, content_height = 0, scroll_max_x = 0;
};

Tree tree_of(const nlohmann::json& r) {
  Tree t;
  const nlohmann::json& j = r["skeleton_tree"];
  EXPECT_TRUE(j.is_object()) << r.dump();
  if (!j.is_object()) return t;
  t.rect = rect_of(j["rect"]);
  t.content_width = j["content"][0].get<float>();
  t.content_height = j["content"][1].get<float>();
  t.scroll_max_x = j["scroll_max"][0].get<float>();
  return t;
}

// Issues 12.10 and 12.9: in the 200-pixel left column at 1280x720, deep names stay readable
// without sideways scrolling. The tentacle's 300-deep chain fits the column (the indentation per
// level shrinks and stops at half the column; long names are cut with "..."), every row is there,
// and hovering a row of CesiumMan's tree shows a tooltip with the joint's name and path, wider
// than the column and inside the window; without the hover there is none.
TEST(EditorSkeleton, DeepNamesFitTheColumnAndShowTheirPathOnHover) {
  const nlohmann::json tentacle = run_script("demo:tentacle", "", 12, "--window-size 1280,720");
  ASSERT_TRUE(tentacle.is_object());
  const Tree deep = tree_of(tentacle);
  EXPECT_LE(deep.rect.width, 200.0f);
  EXPECT_EQ(deep.scroll_max_x, 0.0f) << "the tree scrolls sideways";
  EXPECT_LE(deep.content_width, deep.rect.width);
  EXPECT_GT(deep.content_width, 0.5f * deep.rect.width);  // indented, not a flat list
  EXPECT_GT(deep.content_height, 299.0f * 13.0f);         // all 300 rows, each a line at least

  const std::string cesium = std::string(RIGSCOPE_SHARED_MODELS) + "/cesium_man.gltf";
  if (!std::filesystem::exists(cesium)) GTEST_SKIP() << cesium << " is absent";
  const nlohmann::json still = run_script("'" + cesium + "'", "", 12, "--window-size 1280,720");
  ASSERT_TRUE(still.is_object());
  EXPECT_TRUE(still["tooltip"].is_null());
  const Tree tree = tree_of(still);
  ASSERT_GT(tree.content_height, 0.0f);
  const int rows = 21;  // CesiumMan's joints, every node open by default
  const float pitch = tree.content_height / static_cast<float>(rows);
  // Row 5 is nodes[19], five levels down: its path names six joints.
  const nlohmann::json hovered =
      run_script("'" + cesium + "'", "1 move " + at(tree.rect.x + 70.0f, tree.rect.y + 5.4f * pitch) + "\n", 20,
                 "--window-size 1280,720");
  ASSERT_TRUE(hovered.is_object());
  ASSERT_TRUE(hovered["tooltip"].is_array()) << hovered.dump();
  const ui::Rect tip = rect_of(hovered["tooltip"]);
  EXPECT_GT(tip.width, rect_of(hovered["panels"]["Skeleton"]).width);  // the path is not cut to the column
  EXPECT_LE(tip.x + tip.width, 1280.5f);
  EXPECT_LE(tip.y + tip.height, 720.5f);
  EXPECT_TRUE(hovered["picked"].is_null());
}

// The "deforming only" filter (the checkbox right above the tree) leaves out the joints that
// weight no vertex: CesiumMan's two scene nodes above its skeleton. The tree gets two rows
// shorter, and its first row, a click on which selected the scene root, now selects the first
// joint that weights a vertex (which the test finds from the file's weights itself).
TEST(EditorSkeleton, DeformingOnlyHidesTheJointsThatWeightNothing) {
  const std::string cesium = std::string(RIGSCOPE_SHARED_MODELS) + "/cesium_man.gltf";
  if (!std::filesystem::exists(cesium)) GTEST_SKIP() << cesium << " is absent";
  io::LoadResult loaded = session::load_source(cesium);
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  const rig::Rig& r = *loaded.rig;
  std::vector<int> deforming;
  for (int j = 0; j < r.skeleton.joint_count(); ++j) {
    bool weights = false;
    for (const rig::Mesh& m : r.meshes)
      for (const rig::Influence& i : m.authored.influences) weights = weights || (int(i.joint) == j && i.weight > 0);
    if (weights) deforming.push_back(j);
  }
  const int all = r.skeleton.joint_count();
  const int shown = static_cast<int>(deforming.size());
  ASSERT_LT(shown, all);
  ASSERT_GT(shown, 0);

  const nlohmann::json before = run_script("'" + cesium + "'", "", 12, "--window-size 1280,720");
  ASSERT_TRUE(before.is_object());
  const Tree tree = tree_of(before);
  ASSERT_GT(tree.content_height, 0.0f);
  const float pitch = tree.content_height / static_cast<float>(all);
  const std::string checkbox = at(tree.rect.x + 30.0f, tree.rect.y - 13.0f);
  const std::string first_row = at(tree.rect.x + 60.0f, tree.rect.y + 0.4f * pitch);
  const nlohmann::json unfiltered =
      run_script("'" + cesium + "'", "1 move " + first_row + "\n2 click left\n", 20, "--window-size 1280,720");
  const nlohmann::json filtered =
      run_script("'" + cesium + "'", "1 move " + checkbox + "\n2 click left\n5 move " + first_row + "\n6 click left\n",
                 20, "--window-size 1280,720");
  ASSERT_TRUE(unfiltered.is_object() && filtered.is_object());
  EXPECT_EQ(unfiltered["selected_joint"], r.skeleton.names[0]);
  EXPECT_EQ(filtered["selected_joint"], r.skeleton.names[static_cast<size_t>(deforming[0])]);
  const Tree after = tree_of(filtered);
  EXPECT_NEAR(after.content_height, tree.content_height - static_cast<float>(all - shown) * pitch, 1.0f);
}

// The Open panel has a button for every demo rig of the table (it lacked demo:tentacle), all
// inside the panel at 1280x720: found in the screenshot by the buttons' colour, each opens its rig.
TEST(EditorFiles, TheOpenPanelOpensEveryDemoRig) {
  const std::string shot = testing::TempDir() + "/rigscope_open_" + std::to_string(getpid()) + ".png";
  // Opened on a rig that is none of the demos, so that each demo's source shows its button worked.
  const nlohmann::json r = run_script("synthetic:200x3", "", 12, "--window-size 1280,720 --screenshot '" + shot + "'");
  ASSERT_TRUE(r.is_object());
  const Image img = load_png(shot);
  std::filesystem::remove(shot);
  ASSERT_EQ(img.width, 1280);
  const ui::Rect open = rect_of(r["panels"]["Open"]);
  // ImGui's button colour over the panel's background, flood-filled into one box per button.
  auto button = [&](int x, int y) { return glm::length(glm::vec3(img.at(x, y) - glm::ivec3(36, 70, 110))) < 4.0f; };
  std::vector<uint8_t> seen(static_cast<size_t>(img.width * img.height), 0);
  std::vector<ui::Rect> boxes;
  for (int y = static_cast<int>(open.y); y < static_cast<int>(open.y + open.height); ++y)
    for (int x = static_cast<int>(open.x); x < static_cast<int>(open.x + open.width); ++x) {
      if (seen[static_cast<size_t>(y * img.width + x)] || !button(x, y)) continue;
      int x0 = x, x1 = x, y0 = y, y1 = y, area = 0;
      std::vector<std::pair<int, int>> stack = {{x, y}};
      seen[static_cast<size_t>(y * img.width + x)] = 1;
      while (!stack.empty()) {
        const auto [px, py] = stack.back();
        stack.pop_back();
        ++area;
        x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
        for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          const int nx = px + dx, ny = py + dy;
          if (nx < 0 || ny < 0 || nx >= img.width || ny >= img.height) continue;
          if (seen[static_cast<size_t>(ny * img.width + nx)] || !button(nx, ny)) continue;
          seen[static_cast<size_t>(ny * img.width + nx)] = 1;
          stack.push_back({nx, ny});
        }
      }
      if (area > 100) boxes.push_back({float(x0), float(y0), float(x1 - x0 + 1), float(y1 - y0 + 1)});
    }
  const std::vector<std::string> demos = rig::demo_rig_names();
  // The path field's "Open" button comes first, the export field's "Export" next, then the
  // demos in the table's order.
  ASSERT_EQ(boxes.size(), demos.size() + 2) << "buttons found in the Open panel";
  for (const ui::Rect& b : boxes) EXPECT_LE(b.x + b.width, open.x + open.width) << "a button is cut";
  const ui::Rect export_button = rect_of(r["export_controls"]["button"]);
  EXPECT_NEAR(boxes[1].x, export_button.x, 2.0f);
  EXPECT_NEAR(boxes[1].y, export_button.y, 2.0f);
  for (size_t i = 0; i < demos.size(); ++i) {
    const ui::Rect& b = boxes[i + 2];
    const nlohmann::json opened =
        run_script("synthetic:200x3", "1 move " + at(b.x + b.width / 2, b.y + b.height / 2) + "\n2 click left\n", 40,
                   "--window-size 1280,720");
    ASSERT_TRUE(opened.is_object());
    EXPECT_EQ(opened["source"], "demo:" + demos[i]);
  }
}

// 300 joints: the GPU must skin the tip (joint 299) where the CPU puts it, with every skinning
// method of the table (its CPU path over the packed weights against its shader).
TEST(RenderTentacle, ThreeHundredJointsSkinOnTheGpuWhereTheCpuSaysTheyGo) {
  rig::Rig r;
  ASSERT_TRUE(rig::make_demo_rig("tentacle", &r));
  ASSERT_EQ(r.skeleton.joint_count(), 300);
  rig::Pose pose;
  pose.reset(r.skeleton, &r.clips[0]);
  pose.evaluate(r.skeleton, r.clips[0], 1.0f, false);
  const rig::Mesh& m = r.meshes[0];
  rig::PackedWeights packed;
  rig::pack_weights(m.authored, &packed);
  for (const rig::SkinningMethodInfo& method : rig::skinning_methods()) {
    std::vector<glm::vec3> skinned(m.vertex_count());
    rig::SkinningPalette palette;
    palette.build(method.id, pose.skinning().data(), r.skeleton.joint_count());
    method.skin(palette, packed, m.positions.data(), nullptr, m.vertex_count(), skinned.data(), nullptr);
    const int size = 320;
    const Image img =
        render_source("demo:tentacle",
                      std::string("--camera front --no-grid --animation-time 1 --skinning ") + method.name, size, size);
    const glm::ivec3 background = img.at(2, 2);
    auto is_mesh = [&](const glm::ivec3& c) { return glm::length(glm::vec3(c - background)) > 40.0f; };
    // Near the tip: the centre of the third ring from the end, bound to joints 298 and 299.
    glm::vec3 tip(0.0f);
    for (size_t v = m.vertex_count() - 30; v < m.vertex_count() - 20; ++v) tip += skinned[v] / 10.0f;
    EXPECT_GE(count_around(img, project(r, pose, tip, size, size), 1, is_mesh), 8) << method.name;
    // Where the tip would be if joints past 255 were not skinned (left at the bind pose): empty.
    EXPECT_EQ(count_around(img, project(r, pose, glm::vec3(14.95f, 0, 0), size, size), 2, is_mesh), 0) << method.name;
  }
}

// Issue 14: a joint with non-uniform scale is counted in a warning under dual quaternions, which
// apply scale linearly before the rigid blend. The demo arm, its elbow scaled (1, 1.6, 0.7) at rest
// and no clip, exported and rendered: dqs warns on stderr and still writes the image, lbs says
// nothing (it blends scale as it is).
TEST(RenderSkinning, DualQuaternionsCountTheJointsWithNonUniformScaleInAWarning) {
  rig::Rig arm;
  ASSERT_TRUE(rig::make_demo_rig("arm", &arm));
  arm.clips.clear();
  const int elbow = 2;
  arm.skeleton.rest_trs[elbow].scale = glm::vec3(1.0f, 1.6f, 0.7f);
  arm.skeleton.rest_local[elbow] = rig::to_matrix(arm.skeleton.rest_trs[elbow]);
  const std::string dir = testing::TempDir() + "/rigscope_scaled_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  std::vector<io::ExportedFile> files;
  ASSERT_EQ(io::export_rig(arm, dir + "/scaled.glb", "glb2", &files), "");
  for (const io::ExportedFile& f : files) std::ofstream(f.path, std::ios::binary) << f.bytes;
  // What the warning must count: the joints whose rest skinning matrix is not a similarity.
  const io::LoadResult loaded = io::load_rig(dir + "/scaled.glb");
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  rig::Pose pose;
  pose.reset(loaded.rig->skeleton, nullptr);
  pose.evaluate_rest(loaded.rig->skeleton);
  int stretched = 0;
  for (const glm::mat4& m : pose.skinning()) {
    rig::DualQuatJoint j;
    stretched += rig::split_skinning_matrix(m, &j) == rig::Stretch::kNonUniform ? 1 : 0;
  }
  ASSERT_GT(stretched, 0);
  const std::string base = "'" + std::string(RIGSCOPE_EXE) + "' render '" + dir + "/scaled.glb' --output '" + dir;
  const auto [dqs_code, dqs_err] = run_with_stderr(base + "/dqs.png' --skinning dqs");
  EXPECT_EQ(dqs_code, 0) << dqs_err;
  EXPECT_NE(dqs_err.find("warning: " + std::to_string(stretched) + (stretched == 1 ? " joint has" : " joints have") +
                         " non-uniform scale"),
            std::string::npos)
      << dqs_err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/dqs.png"));
  const auto [lbs_code, lbs_err] = run_with_stderr(base + "/lbs.png' --skinning lbs");
  EXPECT_EQ(lbs_code, 0);
  EXPECT_TRUE(lbs_err.empty()) << lbs_err;
  std::filesystem::remove_all(dir);
}

// Q switches the skinning method in the editor, and back; the lbs-dqs view's legend figure is
// the largest distance between the two at the pose shown: 45 frames (1.5 s) into the arm's clip,
// where it bends and twists.
TEST(RenderSkinning, QSwitchesTheMethodAndTheLbsDqsViewMeasuresTheGap) {
  std::string steps = "2 key q\n";
  for (int i = 0; i < 45; ++i) steps += "3 key right\n";
  const nlohmann::json once = run_script("demo:arm", steps, 6, "--view lbs-dqs");
  ASSERT_TRUE(once.is_object());
  EXPECT_EQ(once["skinning"], "dqs");
  EXPECT_EQ(once["non_uniform_joints"], 0);
  EXPECT_GT(once["skinning_gap_max_percent"].get<double>(), 0.0);
  const nlohmann::json twice = run_script("demo:arm", "2 key q\n3 key q\n", 6);
  ASSERT_TRUE(twice.is_object());
  EXPECT_EQ(twice["skinning"], "lbs");
  EXPECT_EQ(twice["skinning_gap_max_percent"].get<double>(), 0.0);  // not the lbs-dqs view
}

// One baseline per view mode: mean absolute difference per channel within 1.5 of 255 and at
// most 1% of pixels off by more than 48 in sum. RIGSCOPE_UPDATE_BASELINES=1 writes them anew.
class RenderBaseline : public ::testing::TestWithParam<render::ViewModeInfo> {};

}  // namespace

// Issue 13 point 7 in the real editor: a computation on the worker (two-bone on a rig over the
// session's 200,000-vertex limit) is shown by the frame loop, with the frames going on meanwhile
// (a counted run waits for it); each scheme is computed once, and A's switches to the file's
// weights and back come from the cache (a switch that lands while the first computation still
// runs cancels it, and the switch back starts it again: either way the run ends with two-bone
// shown and two sets cached). Clicking cancel needs a scheme slow enough to be caught running,
// which the solving schemes (heat, voxel) will give.
TEST(EditorWeights, AComputationOnTheWorkerIsShownAndASwitchBackComesFromTheCache) {
  const nlohmann::json r = run_script("synthetic:300000x30", "1 key a\n3 key a\n", 5, "--scheme two-bone");
  ASSERT_TRUE(r.is_object());
  EXPECT_EQ(r["scheme"], "two-bone");
  const nlohmann::json& job = r["weights_job"];
  EXPECT_TRUE(job["running"].is_null()) << job.dump();
  ASSERT_EQ(job["cached"].size(), 2u) << job.dump();
  EXPECT_EQ(job["cached"][0]["scheme"], "authored");
  EXPECT_EQ(job["cached"][1]["scheme"], "two-bone");
  EXPECT_EQ(r["weights_controls"]["cancel"], nlohmann::json({0, 0, 0, 0}));  // no computation: no button
  EXPECT_EQ(r["status"].get<std::string>().rfind("two-bone weights computed in ", 0), 0u) << r["status"];
  EXPECT_TRUE(r["vs_authored"].is_object());  // its figures came with it
}

// Issue 13 point 7, clicked as a user would: heat on a 200,000-vertex rig solves on the worker
// for seconds; the cancel button at the right end of the Weights panel's progress line stops it,
// and the editor keeps the weights it showed (the file's), with only those in the cache.
TEST(EditorWeights, TheCancelButtonStopsASolveAndKeepsTheWeightsShown) {
  const nlohmann::json idle = run_script("demo:arm", "", 3);
  ASSERT_TRUE(idle.is_object());
  const ui::Rect line = rect_of(idle["weights_controls"]["progress_line"]);
  ASSERT_GT(line.width, 40.0f);
  const std::string click = at(line.x + line.width - 12.0f, line.y + 0.5f * line.height);
  const nlohmann::json r =
      run_script("synthetic:200000x65", "4 move " + click + "\n6 click left\n", 10, "--scheme heat");
  ASSERT_TRUE(r.is_object());
  const nlohmann::json& job = r["weights_job"];
  EXPECT_EQ(job["cancelled"], 1) << job.dump();
  EXPECT_TRUE(job["running"].is_null()) << job.dump();
  EXPECT_EQ(r["scheme"], "authored");
  ASSERT_EQ(job["cached"].size(), 1u) << job.dump();
  EXPECT_EQ(job["cached"][0]["scheme"], "authored");
  EXPECT_NE(r["status"].get<std::string>().find("cancelled"), std::string::npos) << r["status"];
}

// Issue 14 point 2 in the editor: the Open panel's Export button, clicked at its place, writes the
// model (default name MODEL_export.glb in the current folder) with the weights shown, here the
// two-segment scheme's; the file loads back with those weights (4 per vertex at most).
TEST(EditorExport, TheExportButtonWritesTheModelWithTheWeightsShown) {
  const std::string dir = testing::TempDir() + "/rigscope_editor_export_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto run = [&](const std::string& script, int frames) {
    std::ofstream(dir + "/script.txt", std::ios::trunc) << script;
    std::filesystem::remove(dir + "/report.json");
    const auto [code, err] = run_with_stderr("cd '" + dir + "' && '" + std::string(RIGSCOPE_EXE) +
                                             "' demo:mannequin --window-size 1400,900 --scheme two-segment --script "
                                             "script.txt --report report.json --frames=" +
                                             std::to_string(frames));
    EXPECT_EQ(code, 0) << err;
    std::ifstream in(dir + "/report.json");
    return in ? nlohmann::json::parse(in) : nlohmann::json();
  };
  const nlohmann::json start = run("", 3);
  ASSERT_TRUE(start.is_object());
  EXPECT_EQ(start["export_path"], "demo_mannequin_export.glb");
  const ui::Rect button = rect_of(start["export_controls"]["button"]);
  ASSERT_GT(button.width, 0.0f);
  EXPECT_FALSE(std::filesystem::exists(dir + "/demo_mannequin_export.glb"));
  const nlohmann::json done =
      run("1 move " + at(button.x + button.width / 2, button.y + button.height / 2) + "\n2 click left\n", 5);
  ASSERT_TRUE(done.is_object());
  EXPECT_NE(done["status"].get<std::string>().find("exported 'demo_mannequin_export.glb' with the two-segment weights"),
            std::string::npos)
      << done["status"];
  const io::LoadResult back = io::load_rig(dir + "/demo_mannequin_export.glb");
  ASSERT_TRUE(back.ok()) << back.error;
  const io::LoadResult original = session::load_source("demo:mannequin");
  ASSERT_TRUE(original.ok());
  const rig::CandidateSet c = rig::make_candidates(original.rig->skeleton, rig::Candidates::kBones);
  const rig::Mesh& m = original.rig->meshes[0];
  const rig::VertexWeights expected = rig::compute_weights(rig::Scheme::kTwoSegment, m, c);
  const rig::Mesh& b = back.rig->meshes[0];
  ASSERT_EQ(b.indices.size(), m.indices.size());
  size_t checked = 0;
  for (size_t k = 0; k < m.indices.size(); k += 17, ++checked) {
    const uint32_t va = m.indices[k], vb = b.indices[k];
    ASSERT_EQ(expected.count(va), b.authored.count(vb)) << "corner " << k;
    for (const rig::Influence* i = expected.begin(va); i != expected.end(va); ++i) {
      const std::string& name = original.rig->skeleton.names[i->joint];
      float found = -1.0f;
      for (const rig::Influence* j = b.authored.begin(vb); j != b.authored.end(vb); ++j)
        if (back.rig->skeleton.names[j->joint] == name) found = j->weight;
      EXPECT_NEAR(found, i->weight, 1e-5f) << "corner " << k << " joint " << name;
    }
  }
  EXPECT_GT(checked, 10u);
  std::filesystem::remove_all(dir);
}

namespace render {
// gtest's name for a row in failure messages.
void PrintTo(const ViewModeInfo& row, std::ostream* os) {
  *os << row.name;
}
}  // namespace render

namespace {

TEST_P(RenderBaseline, MatchesTheCheckedInImage) {
  const std::string view = GetParam().name;
  const Image img =
      render_arm("--animation-time 0.5 --bones --joint forearm --scheme two-bone --view " + view, 160, 120);
  const std::string path = std::string(RIGSCOPE_BASELINE_DIR) + "/arm_" + view + ".png";
  if (std::getenv("RIGSCOPE_UPDATE_BASELINES")) {
    ASSERT_TRUE(stbi_write_png(path.c_str(), img.width, img.height, 4, img.rgba.data(), img.width * 4));
    GTEST_SKIP() << "wrote " << path;
  }
  const Image base = load_png(path);
  ASSERT_FALSE(base.rgba.empty()) << "missing baseline " << path << " (RIGSCOPE_UPDATE_BASELINES=1 writes it)";
  ASSERT_EQ(base.width, img.width);
  ASSERT_EQ(base.height, img.height);
  double total = 0.0;
  for (size_t i = 0; i < img.rgba.size(); ++i) total += std::abs(int(img.rgba[i]) - int(base.rgba[i]));
  EXPECT_LT(total / static_cast<double>(img.rgba.size()), 1.5);
  EXPECT_LE(differing_pixels(img, base, 48), img.width * img.height / 100);
}

// Every row of the view-mode table; a new view fails here until its baseline is written.
INSTANTIATE_TEST_SUITE_P(Views, RenderBaseline, ::testing::ValuesIn(render::view_modes()), [](const auto& p) {
  std::string s = p.param.name;
  for (char& c : s) c = c == '-' ? '_' : c;
  return s;
});

}  // namespace
