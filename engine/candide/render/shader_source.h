#pragma once
// Where GLSL sources come from: the folder named by $CANDIDE_SHADERS_DIR, else the source
// tree's shaders/ (CANDIDE_SHADERS_DIR at build time), else the copies embedded in the binary
// when it was built — so edited shaders take effect without a rebuild, and a moved or
// installed binary still works.
#include <string>

namespace candide {

struct ShaderSource {
  std::string text;
  std::string origin;  // the file read, or "embedded:NAME"
};

// `name` is a file name in shaders/, e.g. "wire.frag". Throws RenderError when it is nowhere.
ShaderSource load_shader_source(const std::string& name);

// The embedded copy of shaders/NAME, or nullptr (generated at build time by embed_shaders.cmake).
const char* embedded_shader(const std::string& name);

}  // namespace candide
