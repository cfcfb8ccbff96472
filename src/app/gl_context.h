#pragma once
// A GLFW window with an OpenGL 3.3 core context made current and glad loaded.

#include <string>

struct GLFWwindow;

namespace app {

class GlContext {
 public:
  GlContext() = default;
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Opens a width x height window (hidden when `visible` is false, for offscreen rendering),
  // makes its 3.3 core context current and loads GL. Returns false with a sentence when there is
  // no display, GLFW cannot start, or the driver offers no 3.3 core context.
  bool create(int width, int height, const char* title, bool visible, std::string* error);
  GLFWwindow* window() const { return window_; }
  // "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)" or similar.
  std::string description() const;

 private:
  GLFWwindow* window_ = nullptr;
  bool glfw_ = false;
};

}  // namespace app
