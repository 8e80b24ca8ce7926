#include "candide/render/shader_source.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "candide/render/gl_context.h"

namespace candide {

namespace {
bool read_file(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}
}  // namespace

ShaderSource load_shader_source(const std::string& name) {
  ShaderSource src;
  if (const char* dir = std::getenv("CANDIDE_SHADERS_DIR"); dir && *dir) {
    // A folder the user named must hold the file: falling back silently would hide a typo.
    src.origin = std::string(dir) + "/" + name;
    if (read_file(src.origin, src.text)) return src;
    throw RenderError("Shader " + src.origin + " cannot be read ($CANDIDE_SHADERS_DIR names that folder).");
  }
  src.origin = std::string(CANDIDE_SHADERS_DIR) + "/" + name;
  if (read_file(src.origin, src.text)) return src;
  if (const char* text = embedded_shader(name)) return {text, "embedded:" + name};
  throw RenderError("Shader " + name + " is neither in " + CANDIDE_SHADERS_DIR + " nor embedded in the binary.");
}

}  // namespace candide
