#pragma once
// GlContext: somewhere GL 3.3 core calls can go — an OSMesa buffer (headless) or a GLFW window.
// Every GL call in the project goes through glad's function pointers; a context loads them
// when it becomes current, so libGL is never linked and libOSMesa is only dlopen'ed when
// headless mode starts (engine/README.md, "Rendering and GL").
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

namespace candide {

// A GL set-up failure (library missing, context refused, shader that does not compile). Its
// message is one sentence naming what failed and why.
class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& message) : std::runtime_error(message) {}
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread and points glad at its functions
  // (reloaded only when another context was loaded last, so switching is cheap).
  void make_current();

  // Size of the context's own default framebuffer (the OSMesa buffer, the window).
  virtual cv::Size size() const = 0;
  // "llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6"; current only.
  std::string describe() const;

 protected:
  using GlProc = void (*)();
  using ProcLoader = GlProc (*)(const char*);
  // Backend part of make_current: bind the context, return its GetProcAddress.
  virtual ProcLoader bind() = 0;
  // Called by destructors so a later context does not reuse stale glad pointers.
  void forget_loaded();
};

}  // namespace candide
