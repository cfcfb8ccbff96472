#pragma once
// The interactive editor: a GLFW window with the renderer and the ImGui panels.

#include <string>

namespace app {

struct EditorArgs {
  std::string source;  // file or demo:NAME to open first
  int frames = 0;      // exit after this many frames (0: until the window closes); for smoke tests
  int width = 1400, height = 900;
  std::string screenshot;  // with frames: write the last frame's window as a PNG here
  // Initial state, as the panels would set it.
  std::string joint;       // selected joint by name ("" none)
  std::string scheme = "authored";
  std::string view = "shaded";
  bool play = false;
};

// Runs the editor until the window closes (or `frames` frames have been drawn). Returns 0, or 2
// with one line on stderr when no window or GL 3.3 context can be had or the shaders are broken.
// A model that fails to load is reported in the Scene panel; with --frames the exit code is 2
// when the first model failed, so smoke tests see it.
int run_editor(const EditorArgs& args);

}  // namespace app
