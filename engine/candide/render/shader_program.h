#pragma once
// ShaderProgram: one vertex and one fragment shader from shaders/, compiled and linked. A
// shader that fails says which file, which line, and what the driver said.
#include <string>

namespace candide {

class ShaderProgram {
 public:
  // Loads NAME.vert and NAME.frag (see shader_source.h); needs a current context.
  explicit ShaderProgram(const std::string& name);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  // Location of a uniform; throws RenderError if the program has no such active uniform, so a
  // renamed uniform is caught at start-up rather than silently ignored.
  int uniform(const char* name) const;
  unsigned id() const { return program_; }

 private:
  unsigned program_ = 0;
  std::string name_;
};

// Compiles one stage (GL_VERTEX_SHADER / GL_FRAGMENT_SHADER) and returns the shader object;
// `origin` names the source in the error. Exposed so tests can check the error's wording.
unsigned compile_shader_stage(unsigned stage, const std::string& text, const std::string& origin);

}  // namespace candide
