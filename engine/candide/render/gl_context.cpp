#include "candide/render/gl_context.h"

#include <glad/gl.h>

namespace candide {

namespace {
// The context whose functions glad's pointers hold now. glad keeps one global table, so when
// the GUI and a headless renderer live in one process the table must follow make_current.
const GlContext* g_loaded = nullptr;
}  // namespace

void GlContext::make_current() {
  ProcLoader loader = bind();
  if (g_loaded == this) return;
  if (gladLoadGL(loader) == 0)
    throw RenderError("The GL context was created but its GL 3.3 functions could not be loaded.");
  g_loaded = this;
}

void GlContext::forget_loaded() {
  if (g_loaded == this) g_loaded = nullptr;
}

std::string GlContext::describe() const {
  auto str = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION);
}

}  // namespace candide
