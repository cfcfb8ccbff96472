#include "rig/parallel_for.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "rig/denormals.h"

namespace rig {

namespace {

class Pool {
 public:
  static Pool& instance() {
    static Pool pool;
    return pool;
  }
  unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }
  // False in a child forked after the pool started (the import child): it has none of the
  // worker threads, and a mutex may have been held at the fork, so it must not use the pool.
  bool usable() const { return ::getpid() == owner_; }

  // Runs job(i) for i in [1, parts) on the workers and job(0) on the caller.
  void run(unsigned parts, const std::function<void(unsigned)>& job) {
    std::unique_lock<std::mutex> lock(call_mutex_);  // one parallel_for at a time
    {
      std::lock_guard<std::mutex> guard(mutex_);
      job_ = &job;
      parts_ = parts;
      next_ = 1;
      pending_ = parts - 1;
      ++generation_;
    }
    wake_.notify_all();
    job(0);
    std::unique_lock<std::mutex> wait_lock(mutex_);
    done_.wait(wait_lock, [&] { return pending_ == 0; });
    job_ = nullptr;
  }

 private:
  Pool() {
    const unsigned n = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 1; i < n; ++i) workers_.emplace_back([this] { loop(); });
  }
  ~Pool() {
    {
      std::lock_guard<std::mutex> guard(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
  }
  void loop() {
    unsigned seen = 0;
    for (;;) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || (generation_ != seen && next_ < parts_); });
      if (stop_) return;
      seen = generation_;
      while (next_ < parts_) {
        const unsigned part = next_++;
        const std::function<void(unsigned)>* job = job_;
        lock.unlock();
        (*job)(part);
        lock.lock();
        if (--pending_ == 0) done_.notify_one();
      }
    }
  }

  pid_t owner_ = ::getpid();
  std::vector<std::thread> workers_;
  std::mutex call_mutex_, mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(unsigned)>* job_ = nullptr;
  unsigned parts_ = 0, next_ = 0, pending_ = 0, generation_ = 0;
  bool stop_ = false;
};

// Set by run_parallel_for_serially; read before Pool::instance(), which would start the workers.
std::atomic<bool> g_serial{false};

}  // namespace

void run_parallel_for_serially() { g_serial = true; }

void parallel_for(size_t count, size_t min_chunk, const std::function<void(size_t, size_t)>& body) {
  Pool* pool = g_serial ? nullptr : &Pool::instance();
  const size_t by_size = min_chunk > 0 ? count / min_chunk : count;
  const unsigned parts =
      pool ? static_cast<unsigned>(std::min<size_t>(pool->size(), std::max<size_t>(by_size, 1))) : 1;
  if (parts <= 1 || !pool->usable()) {
    ScopedFlushDenormals flush;
    if (count > 0) body(0, count);
    return;
  }
  const size_t chunk = (count + parts - 1) / parts;
  pool->run(parts, [&](unsigned part) {
    ScopedFlushDenormals flush;  // per thread: workers do not share the caller's SSE state
    const size_t begin = part * chunk, end = std::min(count, begin + chunk);
    if (begin < end) body(begin, end);
  });
}

}  // namespace rig
