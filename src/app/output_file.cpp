#include "app/output_file.h"

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

namespace app {

namespace {

enum class Target { kNew, kRegular, kStdout, kStream, kSocket, kFolder, kBlockDevice, kUnknown };

Target classify(const std::string& path, std::string* error) {
  if (path == "-") return Target::kStdout;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return Target::kNew;  // also a dangling link: the link is replaced
    *error = "cannot write '" + path + "': " + std::strerror(errno);
    return Target::kUnknown;
  }
  if (S_ISREG(st.st_mode)) return Target::kRegular;
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return Target::kStream;
  if (S_ISSOCK(st.st_mode)) return Target::kSocket;
  if (S_ISDIR(st.st_mode)) return Target::kFolder;
  if (S_ISBLK(st.st_mode)) return Target::kBlockDevice;
  *error = "cannot write '" + path + "': it is not a file";
  return Target::kUnknown;
}

// Where a regular file's bytes really go: a symlink is written through to its target (the link
// stays a link), so the rename happens beside the target.
std::string resolve_links(const std::string& path) {
  char resolved[PATH_MAX];
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
  return ::realpath(path.c_str(), resolved) ? std::string(resolved) : path;
}

std::string write_through(int fd, const std::string& path, const std::string& bytes) {
  const std::string failure = write_all(fd, bytes);
  return failure.empty() ? std::string() : "cannot write '" + path + "': " + failure;
}

// A character device or FIFO, opened without creating or truncating anything. A FIFO is opened
// non-blocking first, so that one without a reader is refused at once instead of waiting forever.
std::string write_stream(const std::string& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    if (errno == ENXIO) return "cannot write '" + path + "': it is a pipe that nothing reads";
    return "cannot write '" + path + "': " + std::strerror(errno);
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  std::string error = write_through(fd, path, bytes);
  if (::close(fd) != 0 && error.empty()) error = "cannot write '" + path + "': " + std::strerror(errno);
  return error;
}

std::string write_socket(const std::string& path, const std::string& bytes) {
  sockaddr_un address{};
  if (path.size() >= sizeof address.sun_path) return "cannot write '" + path + "': the socket's path is too long";
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return "cannot write '" + path + "': " + std::strerror(errno);
  std::string error;
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0)
    error = "cannot write '" + path + "': " + std::strerror(errno);
  if (error.empty()) error = write_through(fd, path, bytes);
  ::close(fd);
  return error;
}

}  // namespace

std::string refuse_input_overwrite(const std::string& output, const std::vector<std::string>& inputs) {
  struct stat out {};
  if (output == "-" || ::stat(output.c_str(), &out) != 0) return {};
  for (const std::string& input : inputs) {
    struct stat in {};
    if (::stat(input.c_str(), &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino)
      return "refusing to write over the input '" + input + "'";
  }
  return {};
}

std::string write_output(const std::vector<FilePart>& parts, const std::vector<std::string>& inputs) {
  if (parts.empty()) return "nothing to write";
  std::vector<FilePart> files;
  for (const FilePart& part : parts) {
    if (std::string refused = refuse_input_overwrite(part.path, inputs); !refused.empty()) return refused;
    std::string error;
    const Target target = classify(part.path, &error);
    if (!error.empty()) return error;
    switch (target) {
      case Target::kFolder:
        return "cannot write '" + part.path + "': it is a folder";
      case Target::kBlockDevice:
        return "cannot write '" + part.path + "': it is a block device";
      case Target::kNew:
      case Target::kRegular:
        files.push_back({resolve_links(part.path), part.bytes});
        continue;
      default:
        break;
    }
    if (parts.size() > 1)
      return "cannot write '" + part.path + "': this format is several files, which need a folder, not a stream";
    if (target == Target::kStdout) return write_through(1, "standard output", part.bytes);
    return target == Target::kSocket ? write_socket(part.path, part.bytes) : write_stream(part.path, part.bytes);
  }
  return write_files_atomically(files);
}

std::string write_output(const std::string& path, const std::string& bytes, const std::vector<std::string>& inputs) {
  return write_output(std::vector<FilePart>{{path, bytes}}, inputs);
}

}  // namespace app
