#include "io/caching_io.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>

#include <assimp/MemoryIOWrapper.h>
#include <assimp/IOStream.hpp>

namespace io::detail {

void CachingIOSystem::record(const char* file) {
  std::error_code ec;
  const std::string path = std::filesystem::absolute(file, ec).lexically_normal().string();
  if (!ec && std::find(opened_.begin(), opened_.end(), path) == opened_.end()) opened_.push_back(path);
}

Assimp::IOStream* CachingIOSystem::Open(const char* file, const char* mode) {
  const bool reading = mode && std::strchr(mode, 'w') == nullptr && std::strchr(mode, 'a') == nullptr;
  if (!reading || !file) return DefaultIOSystem::Open(file, mode);
  if (!cache_main_ || !ComparePaths(file, main_file_.c_str())) {
    Assimp::IOStream* stream = DefaultIOSystem::Open(file, mode);
    if (stream) record(file);
    return stream;
  }
  record(file);
  if (!loaded_) {
    Assimp::IOStream* disk = DefaultIOSystem::Open(file, mode);
    if (!disk) return nullptr;
    bytes_.resize(disk->FileSize());
    const size_t got = bytes_.empty() ? 0 : disk->Read(bytes_.data(), 1, bytes_.size());
    DefaultIOSystem::Close(disk);
    if (got != bytes_.size()) {
      bytes_.clear();
      return DefaultIOSystem::Open(file, mode);
    }
    loaded_ = true;
  }
  // Not owning: the bytes live as long as this IOSystem, which outlives the import.
  return new Assimp::MemoryIOStream(bytes_.data(), bytes_.size(), false);
}

}  // namespace io::detail
