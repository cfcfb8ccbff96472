#include "io/memory_output_io.h"

#include <algorithm>
#include <cstring>

#include <assimp/IOStream.hpp>

namespace io::detail {

namespace {

// Writes at its cursor (appending, or overwriting after a Seek back) into a MemoryFile owned
// elsewhere.
class MemoryOutputStream : public Assimp::IOStream {
 public:
  MemoryOutputStream(MemoryFile* file, size_t cursor) : file_(file), cursor_(cursor) {}
  size_t Read(void*, size_t, size_t) override { return 0; }
  size_t Write(const void* data, size_t size, size_t count) override {
    if (size == 0 || count == 0) return 0;
    const size_t n = size * count;
    std::string& bytes = file_->bytes;
    if (cursor_ + n > bytes.size()) bytes.resize(cursor_ + n);
    std::memcpy(&bytes[cursor_], data, n);
    cursor_ += n;
    return count;
  }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    // As on a disk file, the cursor may pass the end: the glb writer skips its header, writes
    // the chunks, then seeks back to fill it in. A write there fills the gap with zeros.
    const size_t base = origin == aiOrigin_SET ? 0 : origin == aiOrigin_CUR ? cursor_ : file_->bytes.size();
    cursor_ = base + offset;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return cursor_; }
  size_t FileSize() const override { return file_->bytes.size(); }
  void Flush() override {}

 private:
  MemoryFile* file_;
  size_t cursor_;
};

}  // namespace

bool MemoryOutputIOSystem::Exists(const char* file) const {
  return file && std::any_of(files_.begin(), files_.end(), [file](const auto& f) { return f->path == file; });
}

Assimp::IOStream* MemoryOutputIOSystem::Open(const char* file, const char* mode) {
  if (!file || !mode || (std::strchr(mode, 'w') == nullptr && std::strchr(mode, 'a') == nullptr)) return nullptr;
  auto found = std::find_if(files_.begin(), files_.end(), [file](const auto& f) { return f->path == file; });
  if (found == files_.end()) {
    files_.push_back(std::make_unique<MemoryFile>());
    files_.back()->path = file;
    found = files_.end() - 1;
  }
  const bool append = std::strchr(mode, 'a') != nullptr;
  if (!append) (*found)->bytes.clear();
  return new MemoryOutputStream(found->get(), append ? (*found)->bytes.size() : 0);
}

void MemoryOutputIOSystem::Close(Assimp::IOStream* stream) {
  delete stream;
}

}  // namespace io::detail
