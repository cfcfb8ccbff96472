#include "app/progress_line.h"

#include <chrono>
#include <cstdio>

#include <unistd.h>

namespace app {

ProgressLine::ProgressLine(rig::Scheme scheme, const rig::SchemeProgress* progress) : progress_(progress) {
  const rig::SchemeInfo& info = rig::scheme_info(scheme);
  if (!info.slow || !progress || !isatty(STDERR_FILENO)) return;
  label_ = std::string("computing ") + info.name + " weights";
  thread_ = std::thread([this] {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_) {
      draw();
      wake_.wait_for(lock, std::chrono::milliseconds(100));
    }
  });
}

ProgressLine::~ProgressLine() {
  finish();
}

void ProgressLine::draw() const {
  // Padded so that a shorter redraw covers the longer one before it.
  std::fprintf(stderr, "\r%s %3.0f%%%s", label_.c_str(), 100.0 * progress_->fraction(),
               progress_->cancelled() ? " (cancelled)" : "");
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
  draw();
  std::fputc('\n', stderr);
  std::fflush(stderr);
}

session::WeightSet compute_with_progress(const rig::Rig& rig, const session::WeightKey& key,
                                         const session::AuthoredReference* reference) {
  const rig::CandidateSet candidates = rig::make_candidates(rig.skeleton, key.candidates);
  session::WeightSet set;
  rig::SchemeScratch scratch;
  rig::SchemeProgress progress;
  ProgressLine line(key.scheme, &progress);
  session::compute_weight_set(session::WeightInputs::of(rig, candidates, reference), key, &scratch, &progress, &set);
  return set;
}

}  // namespace app
