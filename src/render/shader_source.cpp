#include "render/shader_source.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace render {

namespace {

std::string executable_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

bool has_shaders(const std::string& dir) {
  std::error_code ec;
  return !dir.empty() && std::filesystem::is_regular_file(std::filesystem::path(dir) / "skinned.vert", ec);
}

}  // namespace

std::string find_shader_dir() {
  if (const char* env = std::getenv("RIGSCOPE_SHADER_DIR"); env && has_shaders(env)) return env;
  const std::string next_to_exe = executable_dir() + "/shaders";
  if (has_shaders(next_to_exe)) return next_to_exe;
#ifdef RIGSCOPE_SOURCE_SHADER_DIR
  if (has_shaders(RIGSCOPE_SOURCE_SHADER_DIR)) return RIGSCOPE_SOURCE_SHADER_DIR;
#endif
  return {};
}

bool read_text_file(const std::string& path, std::string* out, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = "cannot open '" + path + "'";
    return false;
  }
  std::ostringstream s;
  s << in.rdbuf();
  *out = s.str();
  return true;
}

std::string format_shader_log(const std::string& file, const std::string& log) {
  return format_shader_log(std::vector<ShaderFile>{{file, 1}}, log);
}

std::string format_shader_log(const std::vector<ShaderFile>& files, const std::string& log) {
  static const std::regex mesa(R"(^\s*(\d+):(\d+)\(\d+\):\s*(.*)$)");
  static const std::regex nvidia(R"(^\s*(\d+)\((\d+)\)\s*:\s*(.*)$)");
  std::istringstream in(log);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::smatch m;
    if (std::regex_match(line, m, mesa) || std::regex_match(line, m, nvidia)) {
      const size_t n = std::stoul(m[1].str().substr(0, 9));
      long number = std::stol(m[2].str().substr(0, 9));
      size_t f = n < files.size() ? n : 0;
      if (n == 0) {
        while (f + 1 < files.size() && files[f + 1].first_line <= number) ++f;
        number -= files[f].first_line - 1;
      }
      out += files[f].name + ":" + std::to_string(number) + ": " + m[3].str() + "\n";
    } else {
      out += files[0].name + ": " + line + "\n";
    }
  }
  return out;
}

}  // namespace render
