#include "candide/render/glfw_context.h"

#include <GLFW/glfw3.h>

#include <mutex>

namespace candide {

namespace {
// GLFW reports errors through a callback; keep the last one so the exception can name it.
std::string g_last_glfw_error;
void remember_error(int, const char* description) { g_last_glfw_error = description ? description : "unknown"; }

// glfwInit once per process for all windows; glfwTerminate when the last window closes, so a
// test can stop its X server afterwards without GLFW holding a dead connection.
std::mutex g_mutex;
int g_windows = 0;

void acquire_glfw() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_windows == 0) {
    glfwSetErrorCallback(&remember_error);
    if (!glfwInit()) throw RenderError("GLFW could not start: " + g_last_glfw_error + ".");
  }
  ++g_windows;
}

void release_glfw() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (--g_windows == 0) glfwTerminate();
}
}  // namespace

GlfwContext::GlfwContext(cv::Size size, const std::string& title, bool visible) {
  acquire_glfw();
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(size.width, size.height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    release_glfw();
    throw RenderError("GLFW could not open a GL 3.3 core window: " + g_last_glfw_error + ".");
  }
  make_current();
}

GlfwContext::~GlfwContext() {
  forget_loaded();
  if (glfwGetCurrentContext() == window_) glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(window_);
  release_glfw();
}

cv::Size GlfwContext::size() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {w, h};
}

void GlfwContext::swap_buffers() { glfwSwapBuffers(window_); }

GlContext::ProcLoader GlfwContext::bind() {
  glfwMakeContextCurrent(window_);
  return &glfwGetProcAddress;
}

}  // namespace candide
