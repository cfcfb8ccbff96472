#pragma once
// Writing regular files so that an interrupted write (a crash, a full disk, a kill) leaves any
// earlier file of that name whole: the bytes go to new temporary files beside their targets
// (app/temp_files.h), every write is checked, each file is flushed to disk, and only when every
// part is complete are they renamed over the old ones, the first part last.

#include <string>
#include <vector>

namespace app {

// One file to write: its path and its whole contents.
struct FilePart {
  std::string path;
  std::string bytes;
};

// Writes every part atomically, all or none: a failure in any part (cannot create, short write,
// disk full, file size limit, fsync) removes every temporary file and replaces nothing. The
// renames themselves run back to back once all parts are on disk, the first part (the file that
// names the others, a .gltf) last, so a reader never finds the main file before its siblings.
// A replaced file keeps its permission bits; a new one gets 0666 less the umask. Temporary files
// that a killed rigscope left beside a target are removed first. Returns an empty string, or the
// reason naming the path.
std::string write_files_atomically(const std::vector<FilePart>& parts);

// write_files_atomically for one file.
std::string write_file_atomically(const std::string& path, const std::string& bytes);

// Writes all of `bytes` to the open descriptor `fd`, retrying short writes and EINTR. Returns an
// empty string, or the system's reason (e.g. "No space left on device").
std::string write_all(int fd, const std::string& bytes);

}  // namespace app
