#include "render/gl_program.h"

#include <algorithm>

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

GLuint compile(GLenum stage, const std::string& dir, const std::vector<std::string>& files, std::string* error) {
  // The driver numbers lines across the strings of one shader (Mesa does), so the log's lines
  // are mapped back to each file by where it starts; a file that lacks a final newline gets one.
  std::vector<std::string> sources(files.size());
  std::vector<ShaderFile> shown(files.size());
  int line = 1;
  for (size_t i = 0; i < files.size(); ++i) {
    if (!read_text_file(dir + "/" + files[i], &sources[i], error)) return 0;
    if (sources[i].empty() || sources[i].back() != '\n') sources[i] += '\n';
    shown[i] = {"shaders/" + files[i], line};
    line += static_cast<int>(std::count(sources[i].begin(), sources[i].end(), '\n'));
  }
  std::vector<const char*> texts(files.size());
  for (size_t i = 0; i < files.size(); ++i) texts[i] = sources[i].c_str();
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, static_cast<GLsizei>(texts.size()), texts.data(), nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    *error = format_shader_log(shown, info_log(shader, false));
    if (error->empty()) *error = shown[0].name + ": does not compile";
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
  return load(dir, std::vector<std::string>{vertex_file}, fragment_file, error);
}

bool Program::load(const std::string& dir, const std::vector<std::string>& vertex_files,
                   const std::string& fragment_file, std::string* error) {
  if (vertex_files.empty()) {
    *error = "no vertex shader file given";
    return false;
  }
  const GLuint vs = compile(GL_VERTEX_SHADER, dir, vertex_files, error);
  if (!vs) return false;
  const GLuint fs = compile(GL_FRAGMENT_SHADER, dir, std::vector<std::string>{fragment_file}, error);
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
    std::string files;
    for (const std::string& f : vertex_files) files += f + "+";
    *error = format_shader_log("shaders/" + files + fragment_file, info_log(program, true));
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
