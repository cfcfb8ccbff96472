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
  static const std::regex mesa(R"(^\s*\d+:(\d+)\(\d+\):\s*(.*)$)");
  static const std::regex nvidia(R"(^\s*\d+\((\d+)\)\s*:\s*(.*)$)");
  std::istringstream in(log);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::smatch m;
    if (std::regex_match(line, m, mesa) || std::regex_match(line, m, nvidia)) {
      out += file + ":" + m[1].str() + ": " + m[2].str() + "\n";
    } else {
      out += file + ": " + line + "\n";
    }
  }
  return out;
}

}  // namespace render
