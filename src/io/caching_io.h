#pragma once
// Internal to src/io (includes Assimp): an Assimp IOSystem that keeps the bytes of the file being
// imported, so that rigscope's own look at the same file (the glTF interpolation check) reads
// memory instead of the disk a second time, and Assimp's repeated opens of it (format detection,
// then parsing) are served from memory too.

#include <cstdint>
#include <string>
#include <vector>

#include <assimp/DefaultIOSystem.h>

namespace io::detail {

class CachingIOSystem : public Assimp::DefaultIOSystem {
 public:
  explicit CachingIOSystem(std::string main_file) : main_file_(std::move(main_file)) {}
  // Opens `file` for reading; the main file is read whole on first open and served from memory.
  // Other files (a glTF's .bin, textures) and any write go to the default implementation.
  Assimp::IOStream* Open(const char* file, const char* mode = "rb") override;
  // The main file's bytes, or null when Assimp never opened it (or it could not be read).
  const std::vector<uint8_t>* main_bytes() const { return loaded_ ? &bytes_ : nullptr; }

 private:
  std::string main_file_;
  std::vector<uint8_t> bytes_;
  bool loaded_ = false;
};

}  // namespace io::detail
