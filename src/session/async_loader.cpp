#include "session/async_loader.h"

#include <new>

#include "session/rig_source.h"

namespace session {

AsyncLoader::~AsyncLoader() {
  if (future_.valid()) future_.wait();
}

bool AsyncLoader::start(const std::string& source) {
  if (busy_) return false;
  source_ = source;
  busy_ = true;
  started_ = std::chrono::steady_clock::now();
  future_ = std::async(std::launch::async, [source] {
    // Out of memory is a failed load like any other: the editor says so and keeps its model.
    try {
      return load_source(source);
    } catch (const std::bad_alloc&) {
      io::LoadResult failed;
      failed.error = "needs more memory than is available";
      return failed;
    }
  });
  return true;
}

float AsyncLoader::elapsed_s() const {
  if (!busy_) return 0.0f;
  return std::chrono::duration<float>(std::chrono::steady_clock::now() - started_).count();
}

std::optional<io::LoadResult> AsyncLoader::poll() {
  if (!busy_ || future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
  busy_ = false;
  return future_.get();
}

}  // namespace session
