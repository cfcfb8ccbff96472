#pragma once
// The interactive editor: a GLFW window with the renderer and the ImGui panels.

#include <functional>
#include <string>

#include "render/view_modes.h"
#include "rig/schemes.h"
#include "rig/skinning_methods.h"

namespace app {

struct EditorArgs {
  std::string source;  // file or demo:NAME to open first
  int frames = 0;      // exit after this many frames from the first with the model loaded (or its
                       // load failed); 0: until the window closes. For smoke tests and scripts
  float seconds = 0;   // exit this many seconds after the first model is in (0: never); the editor
                       // runs as for a user (it waits for input when idle), for tests of that
  int width = 1400, height = 900;
  std::string screenshot;  // with frames: write the last frame's window as a PNG here
  std::string script;      // an input script to replay (app/input_script.h); "" none
  std::string report;      // with frames: write the editor's state at exit as JSON here (app/editor_report.h)
  // Initial state, as the panels would set it.
  std::string joint;  // selected joint by name ("" none)
  std::string pose;   // a hand pose file (app/pose_file.h) applied to the first model ("" none)
  rig::Scheme scheme = rig::Scheme::kAuthored;
  rig::SchemeSettings settings;  // the solving schemes' settings at start
  render::ViewMode view = render::ViewMode::kShaded;
  rig::SkinningMethod skinning = rig::SkinningMethod::kLinearBlend;
  bool play = false;
  // Where the mesh is skinned: in the vertex shader (the default: on Mesa's llvmpipe, the one
  // renderer measured here, the CPU path was no faster, docs/PERFORMANCE.md (g)), or on the CPU
  // with the SIMD kernels and the posed positions uploaded every frame.
  enum class SkinningPath : uint8_t { kGpu, kCpu };
  SkinningPath skinning_path = SkinningPath::kGpu;
  bool bones = true;       // bone gizmos (and their hover names) shown at start
  float fixed_step_s = 0;  // > 0: playback advances this much per frame instead of by wall time
  // With frames: print one line of frame timings at exit (median and worst of the CPU part, up to
  // the GL submission, and of the whole frame, to glFinish), excluding the first 10 frames.
  bool timing = false;
  // Called after every frame with its number (from 1) once the first model is loaded; for tests.
  std::function<void(int frame)> on_frame;
};

// Runs the editor until the window closes (or `frames` frames have been drawn). Returns 0, or 2
// with one line on stderr when the script cannot be read or parsed, no window or GL 3.3 context
// can be had, the shaders are broken, or the screenshot or report cannot be written.
// A model that fails to load, and a pose file that does not fit it, are reported in the Scene
// panel; with --frames the exit code is then 2 (after one line on stderr for the pose file), so
// smoke tests see it.
int run_editor(const EditorArgs& args);

}  // namespace app
