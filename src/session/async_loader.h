#pragma once
// Loads a rig on a worker thread (session::load_source) so that the editor keeps drawing while
// it loads; for a file that thread waits for the import child (session/isolated_load.h), where
// Assimp parses.

#include <atomic>
#include <chrono>
#include <future>
#include <optional>
#include <string>

#include "io/load.h"

namespace session {

class AsyncLoader {
 public:
  ~AsyncLoader();
  // Starts loading `source` (a path, demo:NAME or synthetic:VxJ). Returns false, and starts
  // nothing, while an earlier load is still running: the caller says so to the user. A load that
  // runs out of memory finishes as a failure, "needs more memory than is available".
  bool start(const std::string& source);
  bool busy() const { return busy_; }
  const std::string& source() const { return source_; }
  // Seconds since the running load started (0 when idle), for the progress indicator.
  float elapsed_s() const;
  // Returns the result once the load has finished (exactly once per start), else nothing.
  std::optional<io::LoadResult> poll();

 private:
  std::future<io::LoadResult> future_;
  std::string source_;
  bool busy_ = false;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace session
