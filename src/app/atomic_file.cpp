#include "app/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "app/temp_files.h"

namespace app {

namespace {

// The mode a new file would get from open(..., 0666): mkostemp creates 0600. An existing file's
// own bits are kept. The umask can only be read by setting it; nothing else in rigscope creates
// files at that instant.
mode_t mode_for(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return st.st_mode & 07777;
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

// Writes one part to a new temporary file, flushed to disk. Returns its name, or sets `*error`.
std::string write_temp(const FilePart& part, std::string* error) {
  std::string temp;
  const int fd = create_temp_beside(part.path, &temp, error);
  if (fd < 0) return {};
  std::string failure = write_all(fd, part.bytes);
  if (failure.empty() && ::fchmod(fd, mode_for(part.path)) != 0) failure = std::strerror(errno);
  if (failure.empty() && ::fsync(fd) != 0) failure = std::strerror(errno);
  if (::close(fd) != 0 && failure.empty()) failure = std::strerror(errno);
  if (failure.empty()) return temp;
  remove_temp(temp);
  *error = "cannot write '" + part.path + "': " + failure;
  return {};
}

}  // namespace

std::string write_all(int fd, const std::string& bytes) {
  const char* p = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return std::strerror(errno);
    if (n == 0) return "the write made no progress";
    p += n;
    left -= static_cast<size_t>(n);
  }
  return {};
}

std::string write_files_atomically(const std::vector<FilePart>& parts) {
  std::vector<std::string> temps;
  std::string error;
  for (const FilePart& part : parts) {
    remove_stale_temps(part.path);
    temps.push_back(write_temp(part, &error));
    if (!error.empty()) break;
  }
  // Renamed last part first, the main file (part 0) last.
  for (size_t i = parts.size(); error.empty() && i-- > 0;) {
    if (std::rename(temps[i].c_str(), parts[i].path.c_str()) != 0)
      error = "cannot replace '" + parts[i].path + "': " + std::strerror(errno);
    else
      forget_temp(temps[i]);
  }
  if (!error.empty()) {
    for (const std::string& temp : temps)
      if (!temp.empty()) remove_temp(temp);
    return error;
  }
  // The renames themselves reach the disk with the folder's own flush.
  for (const FilePart& part : parts) {
    const int dir = ::open(folder_of(part.path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
      ::fsync(dir);
      ::close(dir);
    }
  }
  return {};
}

std::string write_file_atomically(const std::string& path, const std::string& bytes) {
  return write_files_atomically({FilePart{path, bytes}});
}

}  // namespace app
