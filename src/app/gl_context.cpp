#include "app/gl_context.h"

#include <chrono>
#include <cstdlib>
#include <thread>

#include <glad/gl.h>
#include <GLFW/glfw3.h>

namespace app {

namespace {

std::string g_glfw_error;

void on_glfw_error(int, const char* description) { g_glfw_error = description ? description : "unknown"; }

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
  window_ = glfwCreateWindow(width, height, title, nullptr, nullptr);
  if (!window_) {
    *error = "no OpenGL 3.3 core context: " + g_glfw_error;
    return false;
  }
  glfwMakeContextCurrent(window_);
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
