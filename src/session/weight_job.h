#pragma once
// Weight computations on a worker thread of their own, one at a time, so that the editor keeps
// drawing (and showing the weights it has) while a slow scheme solves: the UI thread starts a job,
// polls it once a frame and adopts the result; a new start or a cancel drops the running job's
// result. The thread starts with the first job and ends with the WeightJob.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "rig/schemes.h"
#include "session/weight_set.h"

namespace session {

class WeightJob {
 public:
  // What a job runs on the worker: computes a fresh WeightSet with the worker's scratch (kept
  // between jobs) and `progress` (its fraction is what fraction() shows; it returns early, with
  // null, when progress->cancelled()). Null also means it failed (out of memory). Everything it
  // reads must stay alive and unchanged until it returns: capture it by value or shared_ptr.
  using Work =
      std::function<std::shared_ptr<const WeightSet>(rig::SchemeScratch* scratch, rig::SchemeProgress* progress)>;

  WeightJob() = default;
  // Cancels the running job and joins the worker (within the scheme's next cancel check).
  ~WeightJob();
  WeightJob(const WeightJob&) = delete;
  WeightJob& operator=(const WeightJob&) = delete;

  // Starts `work`, which computes `key`; a job still running is cancelled first and its result is
  // never returned. Allocates (the job's progress, the worker on first use); never blocks on the
  // running job. Call start, cancel and poll from one thread (the UI thread).
  void start(const WeightKey& key, Work work);
  // Drops the pending job, running or not yet started: poll() returns nothing for it. Returns at
  // once; the worker stops at the scheme's next cancel check. Nothing when idle.
  void cancel();
  // Waits until the worker has nothing to run (after cancel(): until it has let go of the work).
  void wait_idle();

  // Whether a job was started and has neither been polled nor cancelled.
  bool busy() const { return busy_; }
  // The pending job's key (meaningful while busy()).
  const WeightKey& key() const { return key_; }
  // How far the pending job has got, 0..1 (0 when idle).
  float fraction() const { return busy_ ? progress_->fraction() : 0.0f; }

  // When the pending job has finished: sets `*result` to what it computed (null: it failed),
  // leaves busy() and returns true, exactly once per job. Otherwise returns false at once, without
  // locking or allocating.
  bool poll(std::shared_ptr<const WeightSet>* result);
  // Waits for the pending job to finish and returns like poll(): false only when idle.
  bool wait(std::shared_ptr<const WeightSet>* result);

 private:
  void run();

  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::thread thread_;
  // Guarded by mutex_: the job waiting for the worker, whether the worker runs one, the id of the
  // job whose result is still wanted (0: none), the finished result.
  Work next_;
  std::shared_ptr<rig::SchemeProgress> next_progress_;
  uint64_t next_id_ = 0, wanted_ = 0, last_id_ = 0;
  bool has_next_ = false, running_ = false, quit_ = false;
  std::shared_ptr<const WeightSet> done_;
  // Set by the worker (under mutex_) when the wanted job's result is in done_; read without the
  // lock by poll().
  std::atomic<bool> finished_{false};
  // The UI thread's own: the pending job.
  bool busy_ = false;
  WeightKey key_;
  std::shared_ptr<rig::SchemeProgress> progress_;
};

}  // namespace session
