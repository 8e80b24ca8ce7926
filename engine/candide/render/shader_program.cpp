#include "candide/render/shader_program.h"

#include <glad/gl.h>

#include <regex>

#include "candide/render/gl_context.h"
#include "candide/render/shader_source.h"

namespace candide {

namespace {
std::string info_log(GLuint object, bool is_program) {
  GLint length = 0;
  is_program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
  is_program ? glGetProgramInfoLog(object, length, nullptr, log.data())
             : glGetShaderInfoLog(object, length, nullptr, log.data());
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  while (!log.empty() && (log.back() == '\n' || log.back() == ' ')) log.pop_back();
  return log;
}

// The first line number in a driver log: Mesa writes "0:12(5): error: …", others "0(12) : …".
int first_log_line(const std::string& log) {
  static const std::regex pattern(R"((?:^|\n)\s*\d+[:(](\d+)[):(])");
  std::smatch m;
  return std::regex_search(log, m, pattern) ? std::stoi(m[1].str()) : 0;
}
}  // namespace

unsigned compile_shader_stage(unsigned stage, const std::string& text, const std::string& origin) {
  GLuint shader = glCreateShader(stage);
  const char* src = text.c_str();
  glShaderSource(shader, 1, &src, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = info_log(shader, false);
    glDeleteShader(shader);
    const int line = first_log_line(log);
    throw RenderError("Shader " + origin + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                      " does not compile; the driver says: " + log);
  }
  return shader;
}

ShaderProgram::ShaderProgram(const std::string& name) : name_(name) {
  const ShaderSource vs = load_shader_source(name + ".vert");
  const ShaderSource fs = load_shader_source(name + ".frag");
  GLuint v = compile_shader_stage(GL_VERTEX_SHADER, vs.text, vs.origin);
  GLuint f = 0;
  try {
    f = compile_shader_stage(GL_FRAGMENT_SHADER, fs.text, fs.origin);
  } catch (...) {
    glDeleteShader(v);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, v);
  glAttachShader(program_, f);
  glLinkProgram(program_);
  glDeleteShader(v);  // flagged for deletion; freed with the program
  glDeleteShader(f);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = info_log(program_, true);
    glDeleteProgram(program_);
    program_ = 0;
    throw RenderError("Shaders " + vs.origin + " and " + fs.origin + " do not link; the driver says: " + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

void ShaderProgram::use() const { glUseProgram(program_); }

int ShaderProgram::uniform(const char* name) const {
  const GLint loc = glGetUniformLocation(program_, name);
  if (loc < 0) throw RenderError("Shader program " + name_ + " has no active uniform " + name + ".");
  return loc;
}

}  // namespace candide
