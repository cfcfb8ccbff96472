#pragma once
// A linked GLSL program built from files of the shaders folder. Needs a current GL 3.3
// context for every call except the constructor.

#include <string>
#include <vector>

namespace render {

class Program {
 public:
  Program() = default;
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  // Compiles DIR/vertex_file and DIR/fragment_file and links them, replacing any earlier
  // program only on success. On failure returns false and sets `error` to lines of the form
  // "FILE:LINE: message" (or "cannot open 'PATH'").
  bool load(const std::string& dir, const std::string& vertex_file, const std::string& fragment_file,
            std::string* error);
  // The same with a vertex stage of several files compiled as one unit in the given order (the
  // first holds #version; a later one may define what an earlier one declares); errors name the
  // file they are in.
  bool load(const std::string& dir, const std::vector<std::string>& vertex_files, const std::string& fragment_file,
            std::string* error);
  // The GL name, 0 before a successful load.
  unsigned id() const { return id_; }
  // Location of a uniform (-1 when the program has none of that name). Call at load, not per frame.
  int uniform(const char* name) const;

 private:
  unsigned id_ = 0;
};

}  // namespace render
