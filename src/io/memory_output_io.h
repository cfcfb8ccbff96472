#pragma once
// Internal to src/io (includes Assimp): an Assimp IOSystem that keeps every file an exporter
// writes in memory, under the name the exporter asked for, so that rigscope writes them to disk
// itself, checked, all parts or none (app/output_file.h). Reading is refused: exporters only write.

#include <memory>
#include <string>
#include <vector>

#include <assimp/IOSystem.hpp>

namespace io::detail {

// One file an exporter wrote: the path it opened and every byte it wrote, in order.
struct MemoryFile {
  std::string path;
  std::string bytes;
};

class MemoryOutputIOSystem : public Assimp::IOSystem {
 public:
  // A file "exists" once the exporter has written it here; the disk is never consulted.
  bool Exists(const char* file) const override;
  char getOsSeparator() const override { return '/'; }
  // Opens `file` for writing (any mode with 'w' or 'a'; a second open of one name starts it
  // again). Returns null for reading modes and a null name.
  Assimp::IOStream* Open(const char* file, const char* mode = "rb") override;
  void Close(Assimp::IOStream* stream) override;

  // The files written so far, in the order they were first opened. Valid while this lives.
  const std::vector<std::unique_ptr<MemoryFile>>& files() const { return files_; }

 private:
  std::vector<std::unique_ptr<MemoryFile>> files_;
};

}  // namespace io::detail
