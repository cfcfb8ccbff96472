#include "app/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace app {

std::string write_file_atomically(const std::string& path, const std::string& bytes) {
  // mkstemp picks a name no other writer uses, in the target's directory (rename cannot cross
  // file systems).
  std::vector<char> tmp(path.begin(), path.end());
  const char suffix[] = ".tmp-XXXXXX";
  tmp.insert(tmp.end(), suffix, suffix + sizeof suffix);  // with the terminating zero
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) return "cannot create a file beside '" + path + "': " + std::strerror(errno);
  const char* p = bytes.data();
  size_t left = bytes.size();
  std::string error;
  while (left > 0 && error.empty()) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = "cannot write '" + path + "': " + std::strerror(errno);
      break;
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (error.empty() && ::fsync(fd) != 0) error = "cannot write '" + path + "': " + std::strerror(errno);
  if (::close(fd) != 0 && error.empty()) error = "cannot write '" + path + "': " + std::strerror(errno);
  // mkstemp creates the file 0600; give it the usual permissions (umask applies to creat, not here).
  if (error.empty()) {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::chmod(tmp.data(), 0666 & ~mask);
  }
  if (error.empty() && std::rename(tmp.data(), path.c_str()) != 0)
    error = "cannot replace '" + path + "': " + std::strerror(errno);
  if (!error.empty()) ::unlink(tmp.data());
  return error;
}

}  // namespace app
