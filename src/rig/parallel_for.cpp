#include "rig/parallel_for.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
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

  // Runs job(i) for i in [1, parts) on the workers and job(0) on the caller. When a part
  // throws, the parts not yet started are skipped, the started ones are waited for (they use
  // `job`, which lives in the caller's frame), and the first exception is rethrown here.
  void run(unsigned parts, const std::function<void(unsigned)>& job) {
    std::unique_lock<std::mutex> lock(call_mutex_);  // one parallel_for at a time
    {
      std::lock_guard<std::mutex> guard(mutex_);
      job_ = &job;
      parts_ = parts;
      next_ = 1;
      pending_ = parts - 1;
      error_ = nullptr;
      ++generation_;
    }
    wake_.notify_all();
    try {
      job(0);
    } catch (...) {
      keep_first_error(std::current_exception());
    }
    std::unique_lock<std::mutex> wait_lock(mutex_);
    done_.wait(wait_lock, [&] { return pending_ == 0; });
    job_ = nullptr;
    std::exception_ptr error = std::move(error_);
    error_ = nullptr;
    wait_lock.unlock();
    if (error) std::rethrow_exception(error);
  }

 private:
  Pool() {
    const unsigned n = std::max(1u, std::thread::hardware_concurrency());
    workers_.reserve(n - 1);
    for (unsigned i = 1; i < n; ++i) {
      // A thread the system refuses (no address space left for its stack, too many threads)
      // leaves a smaller pool, not an exception out of every parallel_for.
      try {
        workers_.emplace_back([this] { loop(); });
      } catch (const std::system_error&) {
        break;
      }
    }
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
        // An exception leaving a std::thread's function would end the process: it goes back
        // to the caller of run() instead.
        try {
          (*job)(part);
        } catch (...) {
          keep_first_error(std::current_exception());
        }
        lock.lock();
        if (--pending_ == 0) done_.notify_one();
      }
    }
  }
  // Records `e` unless an earlier part failed first, and hands out no further parts.
  void keep_first_error(std::exception_ptr e) {
    std::lock_guard<std::mutex> guard(mutex_);
    if (!error_) error_ = std::move(e);
    pending_ -= parts_ - next_;  // the parts nobody took will never report done
    next_ = parts_;
  }

  pid_t owner_ = ::getpid();
  std::vector<std::thread> workers_;
  std::mutex call_mutex_, mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(unsigned)>* job_ = nullptr;
  unsigned parts_ = 0, next_ = 0, pending_ = 0, generation_ = 0;
  std::exception_ptr error_;  // the first exception of the running call
  bool stop_ = false;
};

// Set by run_parallel_for_serially; read before Pool::instance(), which would start the workers.
std::atomic<bool> g_serial{false};

}  // namespace

void run_parallel_for_serially() {
  g_serial = true;
}

void parallel_for(size_t count, size_t min_chunk, const std::function<void(size_t, size_t)>& body) {
  Pool* pool = g_serial ? nullptr : &Pool::instance();
  const size_t by_size = min_chunk > 0 ? count / min_chunk : count;
  const unsigned parts = pool ? static_cast<unsigned>(std::min<size_t>(pool->size(), std::max<size_t>(by_size, 1))) : 1;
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
