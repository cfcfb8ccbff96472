#include "app/editor.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

// glad before GLFW, which would otherwise include the system's GL header.
#include <glad/gl.h>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "app/editor_report.h"
#include "app/export_file.h"
#include "app/gl_context.h"
#include "app/input_queue.h"
#include "app/input_script.h"
#include "app/output_file.h"
#include "app/pose_file.h"
#include "app/shortcuts.h"
#include "render/offscreen.h"
#include "render/picking.h"
#include "render/rotate_gizmo.h"
#include "render/scene_renderer.h"
#include "render/shader_source.h"
#include "render/view_modes.h"
#include "session/camera_view.h"
#include "session/editor_state.h"
#include "session/vertex_pick.h"
#include "ui/layout.h"
#include "ui/panels.h"

namespace app {

using session::apply_load_result;
using session::EditorState;
using session::framing_bounds;
using session::pick_vertex;
using session::request_load;
using session::select_joint;
using session::switch_scheme;

namespace {

// Mouse gesture state of the viewport.
struct Mouse {
  bool dragging = false;
  bool moved = false;
  int button = -1;
  double x = 0, y = 0, down_x = 0, down_y = 0;
};

struct Editor {
  EditorState state;
  render::SceneRenderer renderer;
  Mouse mouse;
  InputQueue input;  // filled by the GLFW callbacks, drained once per frame
  uint64_t uploaded_weights = 0, uploaded_colors = 0;
  std::string dropped;  // a path dropped on the window, loaded next frame
  std::vector<glm::vec3> pick_scratch;
  // CPU skinning (EditorArgs::skinning_path): the posed positions and normals of each mesh,
  // sized at load and uploaded every frame.
  bool cpu_skinning = false;
  std::vector<std::vector<glm::vec3>> posed_positions, posed_normals;
  std::array<ui::HelpLine, kShortcutCount> help{};  // the Help panel's lines, from the shortcut table
  // What lies under the cursor, and what it was picked for: it is picked again only when one of
  // these changes (the CPU skins every mesh for it).
  session::ViewHit hover;
  glm::vec2 hover_pixel{-1.0f};
  glm::mat4 hover_vp{0.0f};
  float hover_time = -1.0f;
  uint64_t hover_weights = ~0ull;
  int64_t hover_key = -1;  // the selection and display toggles the pick depends on
  // The rotation gizmo: its lines (rebuilt per frame into reused storage), the ring under the
  // cursor, and a drag in progress (the axis, the gizmo and hand rotation it started from).
  std::vector<render::FlatVertex> gizmo_lines;
  int gizmo_hot = -1, gizmo_axis = -1;
  render::RotateGizmo gizmo_start;
  glm::quat gizmo_rotation{1, 0, 0, 0};
  glm::vec2 gizmo_from{0.0f};
};

Editor* editor_of(GLFWwindow* window) {
  return static_cast<Editor*>(glfwGetWindowUserPointer(window));
}

void on_drop(GLFWwindow* window, int count, const char** paths) {
  if (count > 0 && paths[0]) editor_of(window)->dropped = paths[0];
}

// The input callbacks only queue; the frame handles each event once (handle_input). ImGui's
// backend, installed after them, sees every event first and chains to these.
void on_scroll(GLFWwindow* window, double, double dy) {
  InputEvent e;
  e.kind = InputEvent::Kind::kScroll;
  e.y = dy;
  editor_of(window)->input.push(e);
}

void on_key(GLFWwindow* window, int key, int, int action, int mods) {
  InputEvent e;
  e.kind = InputEvent::Kind::kKey;
  e.code = key;
  e.action = action;
  e.mods = mods;
  editor_of(window)->input.push(e);
}

void on_button(GLFWwindow* window, int button, int action, int mods) {
  InputEvent e;
  e.kind = InputEvent::Kind::kButton;
  e.code = button;
  e.action = action;
  e.mods = mods;
  glfwGetCursorPos(window, &e.x, &e.y);
  editor_of(window)->input.push(e);
}

void on_cursor(GLFWwindow* window, double x, double y) {
  InputEvent e;
  e.kind = InputEvent::Kind::kCursor;
  e.x = x;
  e.y = y;
  editor_of(window)->input.push(e);
}

void pick(Editor& e, const glm::vec2& pixel, const glm::vec2& viewport) {
  EditorState& s = e.state;
  if (!s.session.loaded()) return;
  const glm::mat4 vp = s.camera.projection(viewport.x / viewport.y) * s.camera.view();
  // What is visible under the cursor: a bone in front of the mesh, else the posed vertex (skinned
  // on the CPU as drawn, on click only).
  const session::ViewHit hit = session::pick_in_view(s, vp, viewport, pixel, &e.pick_scratch);
  if (hit.joint >= 0) {
    select_joint(&s, hit.joint);
  } else if (hit.mesh >= 0) {
    pick_vertex(&s, hit.mesh, hit.vertex);
  }
}

// The selected joint's rotation gizmo, or false when none is shown (no selection, hidden, the
// bind pose).
bool current_gizmo(const Editor& e, render::RotateGizmo* out) {
  const EditorState& s = e.state;
  const int j = s.selected_joint();
  if (!s.session.loaded() || j < 0 || !s.show_gizmo || s.bind_pose) return false;
  *out = render::rotate_gizmo(s.session.pose().model()[static_cast<size_t>(j)],
                              render::gizmo_radius(e.renderer.bounds().radius()));
  return true;
}

// A press on a ring starts turning the selected joint about that ring's axis; returns whether it did.
bool start_gizmo_drag(Editor& e, const glm::vec2& pixel, const glm::vec2& viewport) {
  render::RotateGizmo g;
  if (!current_gizmo(e, &g)) return false;
  const glm::mat4 vp = e.state.camera.projection(viewport.x / viewport.y) * e.state.camera.view();
  const int axis = render::pick_gizmo_axis(g, vp, viewport, pixel, 6.0f);
  if (axis < 0) return false;
  e.gizmo_axis = axis;
  e.gizmo_start = g;
  e.gizmo_from = pixel;
  e.gizmo_rotation = e.state.session.hand_rotation(e.state.selected_joint());
  return true;
}

// The drag's angle from its start, about the joint's own axis as it was then.
void drag_gizmo(Editor& e, const glm::vec2& pixel, const glm::vec2& viewport) {
  const glm::mat4 vp = e.state.camera.projection(viewport.x / viewport.y) * e.state.camera.view();
  const float angle = render::gizmo_drag_angle(e.gizmo_start, e.gizmo_axis, vp, viewport, e.gizmo_from, pixel);
  glm::vec3 local(0.0f);
  local[e.gizmo_axis] = 1.0f;
  e.state.session.set_hand_rotation(e.state.selected_joint(), e.gizmo_rotation * glm::angleAxis(angle, local));
}

// One queued event: a gesture in the 3D view (`area`, in window pixels; positions are taken
// relative to it) or a shortcut. A press starts a gesture only inside the view and off the panels.
void handle_event(Editor& e, const InputEvent& ev, const ui::Rect& area, bool shift) {
  EditorState& s = e.state;
  const ImGuiIO& io = ImGui::GetIO();
  const glm::vec2 viewport(area.width, area.height);
  Mouse& m = e.mouse;
  const double x = ev.x - area.x, y = ev.y - area.y;
  switch (ev.kind) {
    case InputEvent::Kind::kButton:
      if (ev.code != GLFW_MOUSE_BUTTON_LEFT && ev.code != GLFW_MOUSE_BUTTON_MIDDLE) break;
      if (ev.action == GLFW_PRESS && !m.dragging && e.gizmo_axis < 0 && !io.WantCaptureMouse &&
          area.contains(static_cast<float>(ev.x), static_cast<float>(ev.y))) {
        if (ev.code == GLFW_MOUSE_BUTTON_LEFT && start_gizmo_drag(e, glm::vec2(x, y), viewport)) break;
        m = Mouse{true, false, ev.code, x, y, x, y};
      } else if (ev.action == GLFW_RELEASE && e.gizmo_axis >= 0 && ev.code == GLFW_MOUSE_BUTTON_LEFT) {
        e.gizmo_axis = -1;
      } else if (ev.action == GLFW_RELEASE && m.dragging && m.button == ev.code) {
        if (!m.moved && ev.code == GLFW_MOUSE_BUTTON_LEFT) pick(e, glm::vec2(x, y), viewport);
        m.dragging = false;
      }
      break;
    case InputEvent::Kind::kCursor:
      if (e.gizmo_axis >= 0) {
        drag_gizmo(e, glm::vec2(x, y), viewport);
        break;
      }
      if (!m.dragging) break;
      if (std::fabs(x - m.down_x) + std::fabs(y - m.down_y) > 3.0) m.moved = true;
      if (m.moved) {
        const float dx = static_cast<float>(x - m.x), dy = static_cast<float>(y - m.y);
        if (m.button == GLFW_MOUSE_BUTTON_MIDDLE || shift) {
          s.camera.pan(dx, dy, viewport.y);
        } else {
          s.camera.orbit(dx, dy);
        }
      }
      m.x = x;
      m.y = y;
      break;
    case InputEvent::Kind::kScroll:
      if (!io.WantCaptureMouse) s.camera.zoom(static_cast<float>(ev.y));
      break;
    case InputEvent::Kind::kKey:
      if (ev.action != GLFW_RELEASE && !io.WantCaptureKeyboard)
        run_shortcut(ev.code, ev.mods, ev.action == GLFW_REPEAT, &s);
      break;
  }
}

// Every event queued since the last frame, in order, then the joint name under the cursor.
void handle_input(Editor& e, GLFWwindow* window, const ui::Rect& area) {
  EditorState& s = e.state;
  const bool shift =
      glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  InputEvent ev;
  while (e.input.pop(&ev)) handle_event(e, ev, area, shift);
  double wx, wy;
  glfwGetCursorPos(window, &wx, &wy);
  const bool inside = area.contains(static_cast<float>(wx), static_cast<float>(wy));
  if (!ImGui::GetIO().WantCaptureMouse && inside && !e.mouse.dragging && s.session.loaded()) {
    const glm::vec2 viewport(area.width, area.height);
    const glm::mat4 vp = s.camera.projection(viewport.x / viewport.y) * s.camera.view();
    const glm::vec2 pixel(wx - area.x, wy - area.y);
    const int64_t key = (static_cast<int64_t>(s.selected_joint()) + 1) * 32 + (s.bind_pose ? 1 : 0) + (s.xray ? 2 : 0) +
                        (s.show_bones ? 4 : 0) + (s.deforming_only ? 8 : 0) +
                        (static_cast<int64_t>(s.session.skinning_method()) << 4);
    // While playing, the pose changes every frame: the readout follows the cursor, not each frame
    // of the clip (a full CPU skin and triangle test a frame would cost the playback its speed).
    const bool time_moved = !s.playback.playing() && s.playback.time_s() != e.hover_time;
    if (pixel != e.hover_pixel || vp != e.hover_vp || time_moved || s.session.weights_version() != e.hover_weights ||
        key != e.hover_key) {
      e.hover = session::pick_in_view(s, vp, viewport, pixel, &e.pick_scratch);
      e.hover_pixel = pixel;
      e.hover_vp = vp;
      e.hover_time = s.playback.time_s();
      e.hover_weights = s.session.weights_version();
      e.hover_key = key;
    }
    render::RotateGizmo g;
    e.gizmo_hot = e.gizmo_axis >= 0      ? e.gizmo_axis
                  : current_gizmo(e, &g) ? render::pick_gizmo_axis(g, vp, viewport, pixel, 6.0f)
                                         : -1;
    if (e.gizmo_hot < 0) ui::draw_hover_tooltip(s, e.hover);
  } else {
    e.gizmo_hot = e.gizmo_axis;
    e.hover = session::ViewHit{};
    e.hover_pixel = glm::vec2(-1.0f);
  }
}

// Where ImGui keeps its layout: $XDG_CONFIG_HOME/rigscope (or ~/.config/rigscope).
std::string settings_path() {
  std::string base;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) {
    base = xdg;
  } else if (const char* home = std::getenv("HOME"); home && *home) {
    base = std::string(home) + "/.config";
  } else {
    return {};
  }
  std::error_code ec;
  std::filesystem::create_directories(base + "/rigscope", ec);
  return ec ? std::string() : base + "/rigscope/imgui.ini";
}

// Writes ImGui's layout to `path` (nothing when empty) through app::write_output, never over one
// of the open model's files; a failure is said on stderr once and otherwise ignored: the layout
// is a convenience.
void save_settings(const std::string& path, const std::vector<std::string>& inputs) {
  if (path.empty()) return;
  size_t size = 0;
  const char* text = ImGui::SaveIniSettingsToMemory(&size);
  const std::string error = write_output(path, std::string(text, size), inputs);
  static bool said = false;
  if (!error.empty() && !said) {
    std::fprintf(stderr, "rigscope: the window layout is not saved: %s\n", error.c_str());
    said = true;
  }
}

// The command line's initial selection, scheme, view, skinning method and hand pose, applied once
// the first model is in. Returns "" or what is wrong with the pose file (the rest is applied).
std::string apply_initial_state(const EditorArgs& args, EditorState* s) {
  if (args.settings != s->session.requested().settings) session::switch_settings(s, args.settings);
  if (args.scheme != s->session.scheme()) switch_scheme(s, args.scheme);
  s->session.set_view_mode(args.view);
  s->session.set_skinning_method(args.skinning);
  if (!args.joint.empty()) select_joint(s, rig::find_joint(s->session.rig().skeleton, args.joint));
  s->playback.set_playing(args.play);
  s->show_bones = args.bones;
  return args.pose.empty() ? std::string() : apply_pose_file(args.pose, &s->session);
}

// The Pose controls' save or load, asked for in this frame's panels: the outcome is the Scene
// panel's status or error line.
std::string joint_count_text(int n) {
  return std::to_string(n) + (n == 1 ? " joint" : " joints");
}

void do_pose_file_action(EditorState* s) {
  using Action = EditorState::PoseFileAction;
  const Action action = s->pose_file_action;
  s->pose_file_action = Action::kNone;
  if (action == Action::kNone || !s->session.loaded()) return;
  if (action == Action::kSave) {
    const std::string error = write_output(s->pose_path, pose_file_json(s->session), s->session.rig().source_files);
    if (error.empty()) {
      s->status =
          "saved the hand pose (" + joint_count_text(s->session.hand_posed_count()) + ") to '" + s->pose_path + "'";
      s->error.clear();
    } else {
      s->error = "cannot save the hand pose: " + error;
    }
    return;
  }
  if (const std::string error = apply_pose_file(s->pose_path, &s->session); !error.empty()) {
    s->error = "cannot load the hand pose: " + error + "; the pose is as it was";
  } else {
    s->status =
        "loaded the hand pose from '" + s->pose_path + "' (" + joint_count_text(s->session.hand_posed_count()) + ")";
    s->error.clear();
  }
}

// The Open panel's Export, asked for in this frame's panels: the model with the weights shown
// (the scheme's in place of the file's) written to the export field's path; the outcome is the
// Scene panel's status (with what the format cut) or error line. Copies the rig once per click.
void do_export_action(EditorState* s) {
  if (!s->export_requested) return;
  s->export_requested = false;
  if (!s->session.loaded()) return;
  const rig::Rig& shown = s->session.rig();
  const bool computed = rig::scheme_info(s->session.scheme()).work != rig::SchemeWork::kFile;
  rig::Rig copy;
  if (computed) {
    copy = shown;
    for (size_t m = 0; m < copy.meshes.size(); ++m) copy.meshes[m].authored = s->session.weights()[m];
  }
  std::vector<std::string> notes;
  const std::string error = export_rig_file(computed ? copy : shown, s->export_path, "", shown.source_files, &notes);
  if (!error.empty()) {
    s->error = "cannot export: " + error;
    return;
  }
  s->status = "exported '" + s->export_path + "' with the " + rig::to_string(s->session.scheme()) + " weights";
  for (const std::string& note : notes) s->status += "; " + note;
  s->error.clear();
}

// Median and worst of the recorded frames after the first 10 (warm-up).
void print_timing(std::vector<double> own, std::vector<double> submit, std::vector<double> total) {
  const size_t skip = std::min<size_t>(10, own.size());
  if (own.size() <= skip) {
    std::printf("timing: no frames recorded\n");
    return;
  }
  auto stats = [skip](std::vector<double> v, double* median, double* worst) {
    v.erase(v.begin(), v.begin() + static_cast<long>(skip));
    std::sort(v.begin(), v.end());
    *median = v[v.size() / 2];
    *worst = v.back();
  };
  double om, ow, sm, sw, tm, tw;
  stats(own, &om, &ow);
  stats(submit, &sm, &sw);
  stats(total, &tm, &tw);
  std::printf(
      "timing: %zu frames; rigscope CPU median %.3f ms (worst %.3f); GL submission median %.3f ms (worst %.3f); "
      "whole frame to glFinish median %.3f ms (worst %.3f)\n",
      own.size() - skip, om, ow, sm, sw, tm, tw);
}

// One run of the editor: the window, the editor model and the loop's own bookkeeping. The loop
// is ozz's Application: initialise once, then per frame update, gui and display, then finish.
struct Run {
  explicit Run(const EditorArgs& a) : args(a) {}
  const EditorArgs& args;
  GlContext context;
  GLFWwindow* window = nullptr;
  std::unique_ptr<Editor> editor;  // made once the GL context is current
  std::string ini;                 // the layout file, "" for smoke runs (--frames)
  bool first_load_failed = false;
  bool initial_applied = false;
  double last = 0.0;
  int frame = 0;
  int shown_frames = 0;            // frames since the first load ended: the model in, or its failure shown
  std::vector<ScriptStep> script;  // --script, replayed from the first frame with a model
  size_t script_next = 0;
  int script_frame = 0;
  // The scripted mouse as ImGui must see it: the backend reads the physical pointer and buttons,
  // which a script does not hold down.
  bool script_mouse = false;
  ImVec2 script_cursor{-FLT_MAX, -FLT_MAX};
  std::array<bool, 3> script_buttons{};
  // Per frame: rigscope's own CPU work (input, playback, pose, uploads, ImGui panels), the GL
  // submission (draw calls, which llvmpipe partly executes on this thread), and the whole frame
  // to glFinish. Sized once: no allocation in the loop.
  std::vector<double> own_ms, submit_ms, total_ms;
  double frame_start = 0.0, ui_done = 0.0;
  // The readout's frame times: the last 32 intervals between frames that did not wait for input.
  std::array<float, 32> interval_ms{};
  size_t interval_next = 0, interval_count = 0;
  double previous_start = -1.0;
  bool waited = false;
  int quiet_frames = 0;  // frames since the last input, load or window change
  int window_w = 0, window_h = 0;
  double start_s = 0.0;  // when the first model was in (--seconds counts from there)
  // This frame's framebuffer and 3D view, in framebuffer and window pixels.
  int fb_w = 0, fb_h = 0;
  ui::Rect area;
  float sx = 1.0f, sy = 1.0f;
};

// Opens the window, the renderer and ImGui. Returns 0, or 2 after one line on stderr.
int initialise(Run& r) {
  std::string error;
  if (!r.context.create(r.args.width, r.args.height, "rigscope", true, &error)) {
    std::fprintf(stderr, "rigscope: cannot open the editor: %s\n", error.c_str());
    return 2;
  }
  r.window = r.context.window();
  glfwSwapInterval(1);
  r.editor = std::make_unique<Editor>();
  Editor& e = *r.editor;
  glfwSetWindowUserPointer(r.window, &e);
  glfwSetDropCallback(r.window, on_drop);
  const std::string shader_dir = render::find_shader_dir();
  if (shader_dir.empty() || !e.renderer.init(shader_dir, &error)) {
    std::fprintf(stderr, "rigscope: %s\n",
                 shader_dir.empty() ? "cannot find the shaders folder (set RIGSCOPE_SHADER_DIR)" : error.c_str());
    return 2;
  }
  e.cpu_skinning = r.args.skinning_path == EditorArgs::SkinningPath::kCpu;
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  // The layout is read from the settings file once and written back through
  // app::write_output, never by ImGui itself (which truncates the file in place).
  r.ini = r.args.frames > 0 || r.args.seconds > 0.0f ? std::string() : settings_path();
  ImGui::GetIO().IniFilename = nullptr;
  ui::register_layout_settings();
  if (!r.ini.empty() && std::filesystem::exists(r.ini)) ImGui::LoadIniSettingsFromDisk(r.ini.c_str());
  ImGui::StyleColorsDark();
  // The input callbacks before the backend's, which chain to them.
  glfwSetScrollCallback(r.window, on_scroll);
  glfwSetKeyCallback(r.window, on_key);
  glfwSetMouseButtonCallback(r.window, on_button);
  glfwSetCursorPosCallback(r.window, on_cursor);
  for (size_t i = 0; i < kShortcutCount; ++i) e.help[i] = {shortcuts()[i].keys, shortcuts()[i].what};
  ImGui_ImplGlfw_InitForOpenGL(r.window, true);
  ImGui_ImplOpenGL3_Init("#version 330");
  e.state.loader.start(r.args.source);
  r.last = glfwGetTime();
  if (r.args.timing && r.args.frames > 0) {
    r.own_ms.reserve(static_cast<size_t>(r.args.frames));
    r.submit_ms.reserve(static_cast<size_t>(r.args.frames));
    r.total_ms.reserve(static_cast<size_t>(r.args.frames));
  }
  return 0;
}

// A dropped file, and a load that finished: the new rig goes to the renderer, and the command
// line's initial state is applied once, with the first model.
void take_loads(Run& r) {
  Editor& e = *r.editor;
  EditorState& s = e.state;
  if (!e.dropped.empty()) {
    request_load(&s, e.dropped);
    e.dropped.clear();
  }
  std::optional<io::LoadResult> done = s.loader.poll();
  if (!done) return;
  r.quiet_frames = 0;
  const bool ok = done->ok();
  const bool first_failed = !ok && !s.session.loaded() && !r.first_load_failed;
  if (!ok && !s.session.loaded()) r.first_load_failed = true;
  apply_load_result(&s, std::move(*done), s.loader.source());
  // A counted or timed run (scripts, smoke tests, CI) exits 2 for it: say why on stderr once, as
  // every command does; an interactive editor shows it in the Scene panel and goes on.
  if (first_failed && (r.args.frames > 0 || r.args.seconds > 0.0f))
    std::fprintf(stderr, "rigscope: %s\n", s.error.c_str());
  if (!ok) return;
  e.renderer.load(s.session.rig());
  e.uploaded_weights = e.uploaded_colors = 0;
  const rig::Rig& rig = s.session.rig();
  e.posed_positions.assign(rig.meshes.size(), {});
  e.posed_normals.assign(rig.meshes.size(), {});
  for (size_t m = 0; m < rig.meshes.size() && e.cpu_skinning; ++m) {
    e.posed_positions[m].resize(rig.meshes[m].vertex_count());
    e.posed_normals[m].resize(rig.meshes[m].vertex_count());
  }
  if (!r.initial_applied) {
    r.initial_applied = true;
    r.start_s = glfwGetTime();
    if (const std::string error = apply_initial_state(r.args, &s); !error.empty()) {
      s.error = error;
      if (r.args.frames > 0 || r.args.seconds > 0.0f) {
        std::fprintf(stderr, "rigscope: %s\n", error.c_str());
        r.first_load_failed = true;
      }
    }
  }
}

// Playback, the pose, a requested reframe, and the weights and colours the GPU has not seen.
void update_pose(Editor& e, float dt, const glm::vec2& viewport) {
  EditorState& s = e.state;
  if (!s.session.loaded()) return;
  const rig::Clip* clip = s.session.current_clip();
  s.playback.update(dt, clip ? clip->duration_s : 0.0f);
  // A refusal is a rigscope bug; say so once (the message stays until the next load) rather
  // than play a pose from another clip's keys.
  if (!s.session.evaluate(s.playback.time_s(), s.playback.loop(), s.bind_pose) && s.error.empty())
    s.error = "internal error: the pose refused the current clip; showing the rest pose";
  if (s.frame_requested) {
    // Keep the current direction: F reframes from wherever the user looks.
    s.camera.frame(framing_bounds(s.session.rig(), s.session.pose(), s.session.deforming().data(), &e.pick_scratch),
                   viewport.x / viewport.y);
    s.frame_requested = false;
  }
  if (s.frame_selected_requested) {
    // The selected joint, its children and the vertices it weights; everything without one.
    const render::Bounds b = session::selection_bounds(s.session, s.selected_joint(), &e.pick_scratch);
    s.camera.frame(
        b.empty() ? framing_bounds(s.session.rig(), s.session.pose(), s.session.deforming().data(), &e.pick_scratch)
                  : b,
        viewport.x / viewport.y);
    s.frame_selected_requested = false;
  }
  if (e.uploaded_weights != s.session.weights_version()) {
    for (size_t m = 0; m < s.session.packed().size(); ++m) e.renderer.set_weights(m, s.session.packed()[m]);
    e.uploaded_weights = s.session.weights_version();
  }
  if (e.uploaded_colors != s.session.colors_version()) {
    for (size_t m = 0; m < s.session.colors().size(); ++m) e.renderer.set_colors(m, s.session.colors()[m]);
    e.uploaded_colors = s.session.colors_version();
  }
  if (e.cpu_skinning) {
    for (size_t m = 0; m < e.posed_positions.size(); ++m) {
      s.session.skin_mesh(m, e.posed_positions[m].data(), e.posed_normals[m].data());
      e.renderer.set_posed(m, e.posed_positions[m].data(), e.posed_normals[m].data());
    }
  }
}

// This frame's steps of the input script, fed to the window as GLFW would: through ImGui's
// backend callbacks (which chain to the editor's queue) and by moving the real cursor.
void play_script(Run& r) {
  if (!r.initial_applied || r.script_next >= r.script.size()) return;
  ++r.script_frame;
  for (; r.script_next < r.script.size() && r.script[r.script_next].frame <= r.script_frame; ++r.script_next) {
    const ScriptStep& step = r.script[r.script_next];
    const InputEvent& ev = step.event;
    if (step.op == ScriptStep::Op::kResize) {
      glfwSetWindowSize(r.window, step.width, step.height);
      continue;
    }
    switch (ev.kind) {
      case InputEvent::Kind::kCursor:
        glfwSetCursorPos(r.window, ev.x, ev.y);
        r.editor->input.push(ev);
        r.script_mouse = true;
        r.script_cursor = ImVec2(static_cast<float>(ev.x), static_cast<float>(ev.y));
        break;
      case InputEvent::Kind::kButton:
        ImGui_ImplGlfw_MouseButtonCallback(r.window, ev.code, ev.action, ev.mods);
        if (ev.code >= 0 && ev.code < 3) r.script_buttons[static_cast<size_t>(ev.code)] = ev.action == GLFW_PRESS;
        r.script_mouse = true;
        break;
      case InputEvent::Kind::kKey:
        ImGui_ImplGlfw_KeyCallback(r.window, ev.code, 0, ev.action, ev.mods);
        break;
      case InputEvent::Kind::kScroll:
        ImGui_ImplGlfw_ScrollCallback(r.window, 0.0, ev.y);
        break;
    }
  }
}

// Events, loads, the window's size and the 3D view's rectangle, input, and the pose.
void update(Run& r) {
  EditorState& s = r.editor->state;
  // Nothing moves: wait for input (the timeout keeps a spinner or a message fresh) instead of
  // redrawing the same frame. Smoke and scripted runs (--frames) never wait.
  const bool idle = r.args.frames == 0 && r.initial_applied && !s.playback.playing() && !s.loader.busy() &&
                    !s.session.computing() && r.editor->input.size() == 0 && r.quiet_frames >= 3 &&
                    !ImGui::GetIO().WantTextInput && r.script_next >= r.script.size();
  r.waited = idle;
  if (idle) {
    glfwWaitEventsTimeout(0.5);
  } else {
    glfwPollEvents();
  }
  r.frame_start = glfwGetTime();
  if (r.previous_start >= 0.0 && !r.waited) {
    r.interval_ms[r.interval_next] = static_cast<float>((r.frame_start - r.previous_start) * 1000.0);
    r.interval_next = (r.interval_next + 1) % r.interval_ms.size();
    r.interval_count = std::min(r.interval_count + 1, r.interval_ms.size());
  }
  r.previous_start = r.frame_start;
  r.quiet_frames = r.editor->input.size() > 0 ? 0 : r.quiet_frames + 1;
  take_loads(r);
  session::poll_weights(&s);
  play_script(r);
  const double now = glfwGetTime();
  const float dt = r.args.fixed_step_s > 0.0f ? r.args.fixed_step_s : static_cast<float>(now - r.last);
  r.last = now;
  int win_w = 0, win_h = 0;
  glfwGetFramebufferSize(r.window, &r.fb_w, &r.fb_h);
  glfwGetWindowSize(r.window, &win_w, &win_h);
  if (win_w != r.window_w || win_h != r.window_h) r.quiet_frames = 0;
  r.window_w = win_w;
  r.window_h = win_h;
  ui::begin_layout(static_cast<float>(std::max(win_w, 1)), static_cast<float>(std::max(win_h, 1)));
  r.area = ui::viewport_rect();
  // Window to framebuffer pixels (they differ on high-density displays).
  r.sx = static_cast<float>(r.fb_w) / static_cast<float>(std::max(win_w, 1));
  r.sy = static_cast<float>(r.fb_h) / static_cast<float>(std::max(win_h, 1));
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  if (r.script_mouse) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = r.script_cursor;
    // Held, or pressed in this frame (a click pressed and released between two frames).
    for (size_t b = 0; b < r.script_buttons.size(); ++b) io.MouseDown[b] = io.MouseDown[b] || r.script_buttons[b];
  }
  ImGui::NewFrame();
  handle_input(*r.editor, r.window, r.area);
  update_pose(*r.editor, dt, glm::vec2(r.area.width, r.area.height));
}

// The panels, one call each, then ImGui's draw lists.
void gui(Run& r) {
  EditorState& s = r.editor->state;
  ui::draw_scene_panel(s);
  ui::draw_file_panel(s);
  ui::draw_view_panel(s);
  ui::draw_weights_panel(s);
  ui::draw_skeleton_panel(s);
  ui::draw_timeline_panel(s);
  ui::draw_joint_inspector_panel(s);
  ui::draw_vertex_inspector_panel(s);
  ui::draw_legend_panel(s);
  float mean_ms = 0.0f;
  for (size_t i = 0; i < r.interval_count; ++i) mean_ms += r.interval_ms[i];
  if (r.interval_count > 0 && !r.waited) mean_ms /= static_cast<float>(r.interval_count);
  ui::draw_frame_readout(r.waited ? 0.0f : mean_ms, r.editor->cpu_skinning ? "CPU skinning" : "GPU skinning");
  ui::draw_splitters();
  ui::draw_help_panel(s, r.editor->help.data(), r.editor->help.size());
  do_pose_file_action(&s);
  do_export_action(&s);
  ImGui::Render();
  r.ui_done = glfwGetTime();
}

// The 3D view inside its rectangle, then the panels over everything.
void display(Run& r) {
  Editor& e = *r.editor;
  const EditorState& s = e.state;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, r.fb_w, r.fb_h);
  const ImVec4 panels = ui::panel_background();
  glClearColor(panels.x, panels.y, panels.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const int vx = static_cast<int>(r.area.x * r.sx), vw = static_cast<int>(r.area.width * r.sx);
  const int vh = static_cast<int>(r.area.height * r.sy), vy = r.fb_h - static_cast<int>(r.area.y * r.sy) - vh;
  glViewport(vx, vy, vw, vh);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vx, vy, vw, vh);
  render::DrawOptions options;
  options.look_through(s.camera, r.area.width / r.area.height);
  options.show_grid = s.show_grid;
  options.show_bones = s.show_bones;
  options.xray = s.xray;
  options.wireframe = s.wireframe;
  options.textured = render::view_mode_info(s.session.view_mode()).textured;
  options.selected_joint = s.selected_joint();
  options.deforming = s.session.deforming().data();
  options.deforming_only = s.deforming_only;
  options.cpu_skinned = e.cpu_skinning;
  render::RotateGizmo gizmo;
  e.gizmo_lines.clear();
  if (current_gizmo(e, &gizmo)) render::build_rotate_gizmo(gizmo, e.gizmo_hot, &e.gizmo_lines);
  options.overlay_lines = &e.gizmo_lines;
  if (s.session.loaded()) {
    e.renderer.draw(s.session.rig().skeleton, s.session.palette(), s.session.pose().model(), options);
  } else {
    glClearColor(options.background.r, options.background.g, options.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
  // A software renderer (llvmpipe) rasterises on its threads only from a flush: let it start on
  // the 3D view while this thread still processes the panels' vertices. Without the flush the
  // bones' upload happened to be one; with the bones hidden the frame of the 50,000-vertex rig
  // took 52 ms instead of 35.
  glFlush();
  glViewport(0, 0, r.fb_w, r.fb_h);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

// With --timing: this frame's three figures, into the buffers sized at start.
void record_timing(Run& r) {
  if (!r.args.timing || !r.initial_applied) return;
  const double submitted = glfwGetTime();
  glFinish();
  if (r.own_ms.size() >= r.own_ms.capacity()) return;
  r.own_ms.push_back((r.ui_done - r.frame_start) * 1000.0);
  r.submit_ms.push_back((submitted - r.ui_done) * 1000.0);
  r.total_ms.push_back((glfwGetTime() - r.frame_start) * 1000.0);
}

// The screenshot of the last smoke frame, the swap, the layout when ImGui asks, and the test
// hook. Sets `*last` on the last frame. Returns 0, or 2 after one line when the screenshot fails.
int finish_frame(Run& r, bool* last) {
  const EditorState& s = r.editor->state;
  ++r.frame;
  if (r.initial_applied || r.first_load_failed) ++r.shown_frames;
  const bool timed_out = r.args.seconds > 0.0f && r.initial_applied && glfwGetTime() - r.start_s >= r.args.seconds;
  // A counted run ends with what it asked for: its N frames count from the first with the model
  // loaded (or its load failed), as its input script's do, and it goes on while a load or a weight
  // computation still runs or the script has steps left. Counted from the start, a slow load (a
  // sanitized build on a busy machine) used up the frames, and the report or screenshot was of
  // the model's first frame, before ImGui had sized a window to its content (the EditorFit,
  // EditorJoint and EditorSkeleton flakes). Without a model the script never starts.
  const bool script_left = r.initial_applied && r.script_next < r.script.size();
  *last = ((r.args.frames > 0 && r.shown_frames >= r.args.frames) || timed_out) && !s.loader.busy() &&
          !s.session.computing() && !script_left;
  if (*last && !r.args.screenshot.empty()) {
    std::vector<uint8_t> pixels;
    glReadBuffer(GL_BACK);
    render::read_pixels_top_down(r.fb_w, r.fb_h, &pixels);
    std::string png;
    const std::string error = render::encode_png(r.fb_w, r.fb_h, pixels, &png)
                                  ? write_output(r.args.screenshot, png, s.session.rig().source_files)
                                  : "cannot encode '" + r.args.screenshot + "'";
    if (!error.empty()) {
      std::fprintf(stderr, "rigscope: %s\n", error.c_str());
      return 2;
    }
  }
  glfwSwapBuffers(r.window);
  if (ImGui::GetIO().WantSaveIniSettings) {
    save_settings(r.ini, s.session.rig().source_files);
    ImGui::GetIO().WantSaveIniSettings = false;
  }
  if (r.args.on_frame && r.initial_applied) r.args.on_frame(r.frame);
  return 0;
}

// Reads and parses --script into `r.script`. Returns 0, or 2 after one line on stderr.
int read_script(Run& r) {
  if (r.args.script.empty()) return 0;
  std::string text, error;
  if (!render::read_text_file(r.args.script, &text, &error)) {
    std::fprintf(stderr, "rigscope: cannot read the input script: %s\n", error.c_str());
    return 2;
  }
  if (const std::string bad = parse_input_script(text, &r.script); !bad.empty()) {
    std::fprintf(stderr, "rigscope: input script '%s' %s\n", r.args.script.c_str(), bad.c_str());
    return 2;
  }
  return 0;
}

// --report: the editor's state after the last frame. Returns 0, or 2 after one line on stderr.
int write_report(const Run& r) {
  if (r.args.report.empty()) return 0;
  int w = 0, h = 0;
  glfwGetWindowSize(r.window, &w, &h);
  const EditorState& s = r.editor->state;
  const std::string text = editor_report_json(s, r.editor->hover, r.frame, r.shown_frames, r.area, w, h);
  if (const std::string error = write_output(r.args.report, text, s.session.rig().source_files); !error.empty()) {
    std::fprintf(stderr, "rigscope: %s\n", error.c_str());
    return 2;
  }
  return 0;
}

}  // namespace

int run_editor(const EditorArgs& args) {
  Run r(args);
  if (const int failed = read_script(r)) return failed;
  if (const int failed = initialise(r)) return failed;
  bool last = false;
  while (!last && !glfwWindowShouldClose(r.window)) {
    update(r);
    gui(r);
    display(r);
    record_timing(r);
    if (const int failed = finish_frame(r, &last)) return failed;
  }
  if (args.timing) print_timing(r.own_ms, r.submit_ms, r.total_ms);
  const int report_failed = write_report(r);
  save_settings(r.ini, r.editor->state.session.rig().source_files);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  if (report_failed) return report_failed;
  return ((args.frames > 0 || args.seconds > 0.0f) && r.first_load_failed) ? 2 : 0;
}

}  // namespace app
