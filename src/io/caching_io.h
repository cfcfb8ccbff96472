#pragma once
// Internal to src/io (includes Assimp): the Assimp IOSystem of every import. It records each file
// the importer opens for reading (so that outputs can refuse to land on any of them), and for
// glTF it keeps the bytes of the main file, so that rigscope's own look at the same file (the glTF
// interpolation check) reads memory instead of the disk a second time, and Assimp's repeated
// opens of it (format detection, then parsing) are served from memory too.

#include <cstdint>
#include <string>
#include <vector>

#include <assimp/DefaultIOSystem.h>

namespace io::detail {

class CachingIOSystem : public Assimp::DefaultIOSystem {
 public:
  // `cache_main`: serve `main_file` from memory (glTF); otherwise every open goes to the disk.
  CachingIOSystem(std::string main_file, bool cache_main) : main_file_(std::move(main_file)), cache_main_(cache_main) {}
  // Opens `file` for reading, recording it when it opens; the main file is read whole on first
  // open and served from memory when caching. Other files (a glTF's .bin, textures) and any write
  // go to the default implementation.
  Assimp::IOStream* Open(const char* file, const char* mode = "rb") override;
  // The absolute paths of the files opened for reading, each once, in the order first opened.
  const std::vector<std::string>& opened() const { return opened_; }
  // Adds `file` to opened() unless it is there.
  void record(const char* file);
  // The main file's bytes, or null when Assimp never opened it (or it could not be read).
  const std::vector<uint8_t>* main_bytes() const { return loaded_ ? &bytes_ : nullptr; }

 private:
  std::string main_file_;
  bool cache_main_;
  std::vector<std::string> opened_;
  std::vector<uint8_t> bytes_;
  bool loaded_ = false;
};

}  // namespace io::detail
