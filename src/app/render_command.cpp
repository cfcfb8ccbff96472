#include <cstdio>
#include <iostream>

#include "app/commands.h"
#include "app/gl_context.h"
#include "app/output_file.h"
#include "app/pose_file.h"
#include "app/progress_line.h"
#include "render/offscreen.h"
#include "render/orbit_camera.h"
#include "render/scene_renderer.h"
#include "render/shader_source.h"
#include "render/view_modes.h"
#include "rig/plural.h"
#include "session/camera_view.h"
#include "session/rig_session.h"
#include "session/rig_source.h"

namespace app {

using session::frame_camera;
using session::framing_bounds;
using session::load_source;
using session::RigSession;

namespace {

// Loads the model and poses it as the arguments ask, into `session`; `joint` gets --joint's
// index (-1 for none). Returns "" or the one-line reason it cannot.
std::string prepare_session(const RenderArgs& args, RigSession* session, int* joint) {
  io::LoadResult loaded = load_source(args.source);
  if (!loaded.ok()) return "cannot load '" + args.source + "': " + loaded.error;
  const rig::Rig& r = *loaded.rig;
  *joint = -1;
  if (!args.joint.empty()) {
    *joint = rig::find_joint(r.skeleton, args.joint);
    if (*joint < 0) return "no joint named '" + args.joint + "' in '" + args.source + "'";
  }
  const int clip_count = static_cast<int>(r.clips.size());
  if (args.animation_index_set && (args.animation_index < 0 || args.animation_index >= clip_count))
    return "animation index " + std::to_string(args.animation_index) + " is out of range: '" + args.source + "' has " +
           rig::counted(static_cast<size_t>(clip_count), "clip", "clips");
  // Recorded before the load, computed once by reset (with a progress line for a slow scheme).
  session->set_scheme(args.scheme);
  session->set_candidates(args.candidates);
  session->set_settings(args.settings);
  session->set_view_mode(args.view);
  session->set_dark_zero_weight(args.dark_zero);
  session->set_skinning_method(args.skinning);
  {
    rig::SchemeProgress progress;
    ProgressLine line(args.scheme, &progress);
    session->reset(std::move(*loaded.rig), RigSession::Compute::kNow, &progress);
  }
  session->set_heatmap_joint(*joint);
  if (!args.pose.empty())
    if (const std::string error = apply_pose_file(args.pose, session); !error.empty()) return error;
  session->set_clip(clip_count == 0 ? -1 : args.animation_index);
  if (!session->evaluate(args.animation_time_s, false, args.bind_pose))
    return "cannot pose '" + args.source + "': the pose refused its clip (a rigscope bug)";
  return {};
}

// Draws the session's pose offscreen as the arguments ask and encodes it as a PNG into `png`.
// Needs a display (a hidden window gives the GL context). Returns "" or the one-line reason.
std::string draw_png(const RenderArgs& args, const RigSession& session, int joint, std::string* png) {
  GlContext context;
  std::string error;
  if (!context.create(64, 64, "rigscope render", false, &error)) return "cannot render: " + error;
  const std::string shader_dir = render::find_shader_dir();
  if (shader_dir.empty()) return "cannot find the shaders folder (set RIGSCOPE_SHADER_DIR)";
  render::SceneRenderer renderer;
  if (!renderer.init(shader_dir, &error)) return "shader error: " + error;
  render::Offscreen target;
  if (!target.create(args.width, args.height, &error)) return "cannot render: " + error;

  const rig::Rig& rig = session.rig();
  renderer.load(rig);
  for (size_t m = 0; m < rig.meshes.size(); ++m) {
    renderer.set_weights(m, session.packed()[m]);
    renderer.set_colors(m, session.colors()[m]);
  }
  const float aspect = static_cast<float>(args.width) / static_cast<float>(args.height);
  render::OrbitCamera camera;
  std::vector<glm::vec3> scratch;
  frame_camera(framing_bounds(rig, session.pose(), session.deforming().data(), &scratch), args.camera, aspect, &camera);
  render::DrawOptions options;
  options.look_through(camera, aspect);
  options.show_grid = args.grid;
  options.show_bones = args.bones;
  options.xray = args.xray;
  options.wireframe = args.wireframe;
  options.textured = render::view_mode_info(session.view_mode()).textured;
  options.selected_joint = joint;  // --joint: the heatmap's joint is also the highlighted bone
  options.deforming = session.deforming().data();
  options.deforming_only = args.deforming_only;
  target.bind();
  renderer.draw(rig.skeleton, session.palette(), session.pose().model(), options);
  std::vector<uint8_t> pixels;
  target.read_rgba(&pixels);
  if (!render::encode_png(args.width, args.height, pixels, png)) return "cannot encode '" + args.output + "'";
  return {};
}

}  // namespace

int run_render(const RenderArgs& args) {
  if (const std::string refused =
          refuse_input_overwrite(args.output, args.pose.empty() ? std::vector<std::string>{args.source}
                                                                : std::vector<std::string>{args.source, args.pose});
      !refused.empty())
    return fail(refused);
  RigSession session;
  int joint = -1;
  if (const std::string error = prepare_session(args, &session, &joint); !error.empty()) return fail(error);
  std::string png;
  if (const std::string error = draw_png(args, session, joint, &png); !error.empty()) return fail(error);
  std::vector<std::string> inputs = session.rig().source_files;
  if (!args.pose.empty()) inputs.push_back(args.pose);
  if (const std::string written = write_output(args.output, png, inputs); !written.empty()) return fail(written);
  if (args.output != "-") std::cout << args.output << "\n";
  if (const int stretched = session.palette().non_uniform_joints(); stretched > 0)
    std::cerr << "rigscope: warning: " << rig::counted(static_cast<size_t>(stretched), "joint has", "joints have")
              << " non-uniform scale or shear at this pose: dual quaternion skinning applies it linearly, as linear "
                 "blend does\n";
  return kExitOk;
}

}  // namespace app
