#include "render/gl_program.h"

#include <glad/gl.h>

#include "render/shader_source.h"

namespace render {

namespace {

std::string info_log(GLuint object, bool program) {
  GLint length = 0;
  program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
  program ? glGetProgramInfoLog(object, length, nullptr, log.data())
          : glGetShaderInfoLog(object, length, nullptr, log.data());
  return log.c_str();
}

GLuint compile(GLenum stage, const std::string& dir, const std::string& file, std::string* error) {
  std::string source;
  if (!read_text_file(dir + "/" + file, &source, error)) return 0;
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    *error = format_shader_log("shaders/" + file, info_log(shader, false));
    if (error->empty()) *error = "shaders/" + file + ": does not compile";
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

}  // namespace

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

bool Program::load(const std::string& dir, const std::string& vertex_file, const std::string& fragment_file,
                   std::string* error) {
  const GLuint vs = compile(GL_VERTEX_SHADER, dir, vertex_file, error);
  if (!vs) return false;
  const GLuint fs = compile(GL_FRAGMENT_SHADER, dir, fragment_file, error);
  if (!fs) {
    glDeleteShader(vs);
    return false;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    *error = format_shader_log("shaders/" + vertex_file + "+" + fragment_file, info_log(program, true));
    glDeleteProgram(program);
    return false;
  }
  if (id_) glDeleteProgram(id_);
  id_ = program;
  return true;
}

int Program::uniform(const char* name) const {
  return id_ ? glGetUniformLocation(id_, name) : -1;
}

}  // namespace render
