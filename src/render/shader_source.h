#pragma once
// Finding shader files at run time and turning a driver's compile log into messages that name
// the file and line. No GL calls here.

#include <string>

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

}  // namespace render
