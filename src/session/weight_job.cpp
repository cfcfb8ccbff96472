#include "session/weight_job.h"

#include <new>

namespace session {

WeightJob::~WeightJob() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
    if (progress_) progress_->cancel();
    has_next_ = false;
    next_ = nullptr;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void WeightJob::start(const WeightKey& key, Work work) {
  auto progress = std::make_shared<rig::SchemeProgress>();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (progress_) progress_->cancel();
    next_ = std::move(work);
    next_progress_ = progress;
    has_next_ = true;
    next_id_ = wanted_ = ++last_id_;
    done_.reset();
    finished_.store(false, std::memory_order_relaxed);
    if (!thread_.joinable()) thread_ = std::thread(&WeightJob::run, this);
  }
  wake_.notify_one();
  busy_ = true;
  key_ = key;
  progress_ = std::move(progress);
}

void WeightJob::cancel() {
  if (!busy_) return;
  Work dropped;  // destroyed outside the lock
  {
    std::lock_guard<std::mutex> lock(mutex_);
    progress_->cancel();
    dropped = std::move(next_);
    next_ = nullptr;
    next_progress_.reset();
    has_next_ = false;
    wanted_ = 0;
    done_.reset();
    finished_.store(false, std::memory_order_relaxed);
  }
  busy_ = false;
  progress_.reset();
}

void WeightJob::wait_idle() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return !running_ && !has_next_; });
}

bool WeightJob::poll(std::shared_ptr<const WeightSet>* result) {
  if (!busy_ || !finished_.load(std::memory_order_acquire)) return false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    *result = std::move(done_);
    done_.reset();
    finished_.store(false, std::memory_order_relaxed);
    wanted_ = 0;
  }
  busy_ = false;
  progress_.reset();
  return true;
}

bool WeightJob::wait(std::shared_ptr<const WeightSet>* result) {
  if (!busy_) return false;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [this] { return finished_.load(std::memory_order_relaxed) || (!running_ && !has_next_); });
  }
  if (poll(result)) return true;
  // The worker let go of the job without a result it kept: only a failed job ends so.
  result->reset();
  busy_ = false;
  progress_.reset();
  return true;
}

void WeightJob::run() {
  rig::SchemeScratch scratch;  // the worker's own, kept between jobs
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return quit_ || has_next_; });
    if (quit_) return;
    Work work = std::move(next_);
    next_ = nullptr;
    std::shared_ptr<rig::SchemeProgress> progress = std::move(next_progress_);
    const uint64_t id = next_id_;
    has_next_ = false;
    running_ = true;
    lock.unlock();
    std::shared_ptr<const WeightSet> result;
    try {
      result = work(&scratch, progress.get());
    } catch (const std::bad_alloc&) {
      result.reset();  // out of memory fails the job, as a load does; the weights shown stay
    }
    work = nullptr;  // let go of what it captured (the rig) before saying it is done
    lock.lock();
    running_ = false;
    if (id == wanted_ && !progress->cancelled()) {
      done_ = std::move(result);
      finished_.store(true, std::memory_order_release);
    }
    result.reset();
    idle_.notify_all();
  }
}

}  // namespace session
