#pragma once
// GlfwContext: a GLFW window with a GL 3.3 core context, for the GUI and for checking that a
// window renders the same pixels as OSMesa. glad is loaded through glfwGetProcAddress, so the
// window's GL comes from GLFW's own libGL, never from OSMesa.
#include <string>

#include "candide/render/gl_context.h"

struct GLFWwindow;

namespace candide {

class GlfwContext : public GlContext {
 public:
  // Opens a window of `size` (hidden unless `visible`), made current before returning.
  // Throws RenderError naming GLFW's reason (e.g. no X display).
  GlfwContext(cv::Size size, const std::string& title, bool visible);
  ~GlfwContext() override;

  cv::Size size() const override;  // the framebuffer size, in pixels
  GLFWwindow* window() const { return window_; }
  void swap_buffers();

 private:
  ProcLoader bind() override;
  GLFWwindow* window_ = nullptr;
};

}  // namespace candide
