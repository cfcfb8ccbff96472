#pragma once
// The command line's progress for a computation that may take seconds (a slow scheme, a row of
// rig::schemes() with slow = true): one line on stderr, "computing heat weights  42%", redrawn in
// place with a carriage return a few times a second and ended by one newline. Only when stderr is
// a terminal: a script or a test reading stderr never sees it.

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "rig/rig.h"
#include "rig/schemes.h"
#include "session/weight_set.h"

namespace app {

class ProgressLine {
 public:
  // Shows `progress` (which must outlive this line) under "computing LABEL weights" from a
  // thread of its own while the caller computes, when `scheme` is slow and stderr is a terminal;
  // otherwise does nothing at all.
  ProgressLine(rig::Scheme scheme, const rig::SchemeProgress* progress);
  // finish().
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // Draws the line a last time and ends it with a newline; nothing after the first call.
  void finish();
  // Whether the line is shown.
  bool shown() const { return thread_.joinable(); }

 private:
  void draw() const;

  std::string label_;
  const rig::SchemeProgress* progress_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;  // guarded by mutex_
  std::thread thread_;
};

// A command's computation of `key`'s weights over every mesh of `rig` (compared with `reference`'s
// authored weights when not null), with the progress line above while it runs. Allocates; the
// command line cannot cancel it, so it always completes.
session::WeightSet compute_with_progress(const rig::Rig& rig, const session::WeightKey& key,
                                         const session::AuthoredReference* reference);

}  // namespace app
