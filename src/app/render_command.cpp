#include <cstdio>
#include <iostream>

#include "app/commands.h"
#include "app/gl_context.h"
#include "app/output_file.h"
#include "render/offscreen.h"
#include "render/orbit_camera.h"
#include "render/scene_renderer.h"
#include "render/shader_source.h"
#include "session/camera_view.h"
#include "session/rig_session.h"
#include "session/rig_source.h"

namespace app {

using session::frame_camera;
using session::framing_bounds;
using session::load_source;
using session::RigSession;

int run_render(const RenderArgs& args) {
  if (const std::string refused = refuse_input_overwrite(args.output, {args.source}); !refused.empty())
    return fail(refused);
  io::LoadResult loaded = load_source(args.source);
  if (!loaded.ok()) return report_load_failure(args.source, loaded.error);
  const rig::Rig& r = *loaded.rig;
  int joint = -1;
  if (!args.joint.empty()) {
    joint = rig::find_joint(r.skeleton, args.joint);
    if (joint < 0) return fail("no joint named '" + args.joint + "' in '" + args.source + "'");
  }
  if (args.animation_index_set &&
      (args.animation_index < 0 || args.animation_index >= static_cast<int>(r.clips.size())))
    return fail("animation index " + std::to_string(args.animation_index) + " is out of range: '" + args.source +
                "' has " + std::to_string(r.clips.size()) + " clips");

  const int clip_count = static_cast<int>(r.clips.size());
  RigSession session;
  session.set_scheme(args.scheme);
  session.set_candidates(args.candidates);
  session.set_view_mode(args.view);
  session.set_dark_zero_weight(args.dark_zero);
  session.reset(std::move(*loaded.rig));
  session.set_heatmap_joint(joint);
  session.set_clip(clip_count == 0 ? -1 : args.animation_index);
  if (!session.evaluate(args.animation_time_s, false, args.bind_pose))
    return fail("cannot pose '" + args.source + "': the pose refused its clip (a rigscope bug)");

  GlContext context;
  std::string error;
  if (!context.create(64, 64, "rigscope render", false, &error)) return fail("cannot render: " + error);
  const std::string shader_dir = render::find_shader_dir();
  if (shader_dir.empty()) return fail("cannot find the shaders folder (set RIGSCOPE_SHADER_DIR)");
  render::SceneRenderer renderer;
  if (!renderer.init(shader_dir, &error)) return fail("shader error: " + error);
  render::Offscreen target;
  if (!target.create(args.width, args.height, &error)) return fail("cannot render: " + error);

  const rig::Rig& rig = session.rig();
  const std::vector<std::string> inputs = rig.source_files;
  renderer.load(rig);
  for (size_t m = 0; m < rig.meshes.size(); ++m) {
    renderer.set_weights(m, session.packed()[m]);
    renderer.set_colors(m, session.colors()[m]);
  }
  render::OrbitCamera camera;
  std::vector<glm::vec3> scratch;
  frame_camera(framing_bounds(rig, session.pose(), &scratch), args.camera,
               static_cast<float>(args.width) / static_cast<float>(args.height), &camera);
  render::DrawOptions options;
  options.look_through(camera, static_cast<float>(args.width) / static_cast<float>(args.height));
  options.show_grid = args.grid;
  options.show_bones = args.bones;
  options.xray = args.xray;
  options.wireframe = args.wireframe;
  options.selected_joint = joint;  // --joint: the heatmap's joint is also the highlighted bone
  target.bind();
  renderer.draw(rig.skeleton, session.pose().skinning(), session.pose().model(), options);
  std::vector<uint8_t> pixels;
  target.read_rgba(&pixels);
  std::string png;
  if (!render::encode_png(args.width, args.height, pixels, &png)) return fail("cannot encode '" + args.output + "'");
  if (const std::string written = write_output(args.output, png, inputs); !written.empty()) return fail(written);
  if (args.output != "-") std::cout << args.output << "\n";
  return kExitOk;
}

}  // namespace app
