#pragma once
// Finding shader files at run time and turning a driver's compile log into messages that name
// the file and line. No GL calls here.

#include <string>
#include <vector>

namespace render {

// Returns the folder holding rigscope's GLSL files: $RIGSCOPE_SHADER_DIR when set, else
// "shaders" next to the running executable, else the source tree's shaders/ (compiled in).
// Returns the first that holds skinned.vert, or an empty string when none does.
std::string find_shader_dir();

// Reads a whole text file into `out`; returns false with a reason in `error` when it cannot.
bool read_text_file(const std::string& path, std::string* out, std::string* error);

// Rewrites a GLSL info log so that each line starts with "FILE:LINE: ". Understands Mesa's
// "0:12(5): error: ..." and NVIDIA's "0(12) : error ..."; other lines get "FILE: ".
std::string format_shader_log(const std::string& file, const std::string& log);

// One of several files compiled as one shader: its name as shown in messages and the line at
// which it starts when the files are numbered as one text (1 for the first).
struct ShaderFile {
  std::string name;
  int first_line = 1;
};

// The same for a shader compiled from several source strings, in order of first_line. A log
// line with a source number n > 0 (NVIDIA's "1(12)", which counts lines per string) names
// files[n] and its line; source 0 with line L, the form of drivers that number lines across
// the strings (Mesa), names the last file starting at or before L and L's line in it. Lines
// without a number name files[0]. `files` must not be empty.
std::string format_shader_log(const std::vector<ShaderFile>& files, const std::string& log);

}  // namespace render
