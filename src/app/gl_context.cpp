#include "app/gl_context.h"

#include <dlfcn.h>
#include <link.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

// glad before GLFW, which would otherwise include the system's GL header.
#include <glad/gl.h>

#include <GLFW/glfw3.h>

#include "app/address_sanitizer.h"

namespace app {

namespace {

std::string g_glfw_error;

void on_glfw_error(int, const char* description) {
  g_glfw_error = description ? description : "unknown";
}

// LeakSanitizer names a leak's frames at exit, after glfwTerminate has unloaded the GL driver
// (Mesa's *_dri.so); frames in an unloaded library cannot be named, so no suppression can match
// the blocks Mesa leaves behind. In leak-checked builds the driver is kept loaded to the end.
// Elsewhere this does nothing.
void keep_gl_driver_loaded() {
#if RIGSCOPE_ADDRESS_SANITIZER
  std::vector<std::string> drivers;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* found) {
        if (info->dlpi_name && std::strstr(info->dlpi_name, "_dri.so"))
          static_cast<std::vector<std::string>*>(found)->emplace_back(info->dlpi_name);
        return 0;
      },
      &drivers);
  // Outside the iteration, which holds the loader's lock. The handle is never closed.
  for (const std::string& driver : drivers) dlopen(driver.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
#endif
}

}  // namespace

GlContext::~GlContext() {
  if (window_) glfwDestroyWindow(window_);
  if (glfw_) glfwTerminate();
}

bool GlContext::create(int width, int height, const char* title, bool visible, std::string* error) {
  glfwSetErrorCallback(on_glfw_error);
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
    *error = "no display (DISPLAY is not set): run it under xvfb-run -a";
    return false;
  }
  // A display that is just starting (a fresh Xvfb) can refuse the first connection: try again
  // for up to about two seconds before giving up.
  bool started = false;
  for (int attempt = 0; attempt < 20 && !started; ++attempt) {
    started = glfwInit() == GLFW_TRUE;
    if (!started) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (!started) {
    *error = "cannot start GLFW: " + g_glfw_error;
    return false;
  }
  glfw_ = true;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  // Nothing draws with a stencil: without one, a depth clear is a plain fill instead of a masked
  // write that keeps the stencil bits (0.5-1.7 ms a frame at 1600x1000 on llvmpipe, measured).
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  window_ = glfwCreateWindow(width, height, title, nullptr, nullptr);
  if (!window_) {
    *error = "no OpenGL 3.3 core context: " + g_glfw_error;
    return false;
  }
  glfwMakeContextCurrent(window_);
  keep_gl_driver_loaded();
  if (!gladLoadGL(glfwGetProcAddress)) {
    *error = "cannot load the OpenGL 3.3 functions";
    return false;
  }
  return true;
}

std::string GlContext::description() const {
  if (!window_) return {};
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string("OpenGL ") + (version ? version : "?") + ", " + (renderer ? renderer : "?");
}

}  // namespace app
