#pragma once
// Writing a file so that an interrupted write (a crash, a full disk, a kill) leaves any earlier
// file of that name whole: the bytes go to a new temporary file beside it, are flushed to disk,
// and the temporary file is renamed over the old one.

#include <string>

namespace app {

// Writes `bytes` to `path` atomically. Returns an empty string, or the reason (naming the path)
// when nothing could be written; the old file is then untouched and no temporary file is left.
std::string write_file_atomically(const std::string& path, const std::string& bytes);

}  // namespace app
