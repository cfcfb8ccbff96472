// The weight worker on its own, with work that takes as long as the test wants: a job's result
// comes back once, a cancel or a new start drops it, the worker stops at the next cancel check,
// and a job running when the WeightJob goes away is cancelled and joined.

#include "session/weight_job.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include <gtest/gtest.h>

namespace {

using Clock = std::chrono::steady_clock;

// Work that reports progress until cancelled or until `release` is set, then returns a set
// naming `scheme` (or null when cancelled), counting how often it ran to the end.
session::WeightJob::Work slow_work(rig::Scheme scheme, std::atomic<bool>* release, std::atomic<int>* finished) {
  return [scheme, release, finished](rig::SchemeScratch*, rig::SchemeProgress* progress) {
    std::shared_ptr<const session::WeightSet> out;
    while (!release->load()) {
      if (progress->cancelled()) return out;
      progress->report(0.5f);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    auto set = std::make_shared<session::WeightSet>();
    set->key.scheme = scheme;
    ++*finished;
    out = std::move(set);
    return out;
  };
}

// Polls until the job's result comes or `seconds` pass.
bool poll_for(session::WeightJob* job, std::shared_ptr<const session::WeightSet>* out, double seconds = 10.0) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    if (job->poll(out)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

session::WeightKey key_of(rig::Scheme scheme) {
  session::WeightKey key;
  key.scheme = scheme;
  return key;
}

TEST(WeightJob, AFinishedJobsResultComesBackOnceAndItsProgressShowsMeanwhile) {
  session::WeightJob job;
  std::atomic<bool> release{false};
  std::atomic<int> finished{0};
  std::shared_ptr<const session::WeightSet> out;
  EXPECT_FALSE(job.busy());
  EXPECT_FALSE(job.poll(&out));
  job.start(key_of(rig::Scheme::kNearest), slow_work(rig::Scheme::kNearest, &release, &finished));
  EXPECT_TRUE(job.busy());
  EXPECT_EQ(job.key().scheme, rig::Scheme::kNearest);
  const auto end = Clock::now() + std::chrono::seconds(10);
  while (job.fraction() < 0.5f && Clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_FLOAT_EQ(job.fraction(), 0.5f);
  EXPECT_FALSE(job.poll(&out));  // still running: nothing, at once
  release = true;
  ASSERT_TRUE(poll_for(&job, &out));
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->key.scheme, rig::Scheme::kNearest);
  EXPECT_FALSE(job.busy());
  EXPECT_FALSE(job.poll(&out));  // once
  EXPECT_EQ(finished, 1);
}

TEST(WeightJob, ACancelledJobStopsAtItsNextCheckAndNeverComesBack) {
  session::WeightJob job;
  std::atomic<bool> release{false};
  std::atomic<int> finished{0};
  job.start(key_of(rig::Scheme::kNearest), slow_work(rig::Scheme::kNearest, &release, &finished));
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto start = Clock::now();
  job.cancel();
  EXPECT_FALSE(job.busy());
  job.wait_idle();
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(2));  // it stopped; nothing released it
  std::shared_ptr<const session::WeightSet> out;
  EXPECT_FALSE(job.poll(&out));
  EXPECT_EQ(finished, 0);
  // The worker takes the next job.
  release = true;
  job.start(key_of(rig::Scheme::kTwoBone), slow_work(rig::Scheme::kTwoBone, &release, &finished));
  ASSERT_TRUE(poll_for(&job, &out));
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->key.scheme, rig::Scheme::kTwoBone);
}

// A job that finished but was not polled yet is dropped too: cancel means the weights shown stay.
TEST(WeightJob, ACancelAfterTheWorkFinishedStillDropsTheResult) {
  session::WeightJob job;
  std::atomic<bool> release{true};
  std::atomic<int> finished{0};
  job.start(key_of(rig::Scheme::kNearest), slow_work(rig::Scheme::kNearest, &release, &finished));
  job.wait_idle();
  EXPECT_EQ(finished, 1);
  job.cancel();
  std::shared_ptr<const session::WeightSet> out;
  EXPECT_FALSE(job.poll(&out));
  EXPECT_FALSE(job.busy());
}

TEST(WeightJob, ANewStartCancelsTheRunningJobAndOnlyTheNewOneComesBack) {
  session::WeightJob job;
  std::atomic<bool> hold{false}, release{true};
  std::atomic<int> first{0}, second{0};
  job.start(key_of(rig::Scheme::kNearest), slow_work(rig::Scheme::kNearest, &hold, &first));
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  job.start(key_of(rig::Scheme::kSegment), slow_work(rig::Scheme::kSegment, &release, &second));
  EXPECT_EQ(job.key().scheme, rig::Scheme::kSegment);
  std::shared_ptr<const session::WeightSet> out;
  ASSERT_TRUE(poll_for(&job, &out));
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->key.scheme, rig::Scheme::kSegment);
  EXPECT_EQ(first, 0);
  EXPECT_EQ(second, 1);
}

TEST(WeightJob, ARunningJobIsCancelledAndJoinedWhenTheJobGoesAway) {
  std::atomic<bool> release{false};
  std::atomic<int> finished{0};
  const auto start = Clock::now();
  {
    session::WeightJob job;
    job.start(key_of(rig::Scheme::kNearest), slow_work(rig::Scheme::kNearest, &release, &finished));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(2));
  EXPECT_EQ(finished, 0);
}

// Work that throws std::bad_alloc fails its job: it comes back once, null, and the worker goes on.
TEST(WeightJob, AJobOutOfMemoryComesBackNull) {
  session::WeightJob job;
  job.start(key_of(rig::Scheme::kNearest),
            [](rig::SchemeScratch*, rig::SchemeProgress*) -> std::shared_ptr<const session::WeightSet> {
              throw std::bad_alloc();
            });
  std::shared_ptr<const session::WeightSet> out = std::make_shared<session::WeightSet>();
  ASSERT_TRUE(job.wait(&out));
  EXPECT_EQ(out, nullptr);
  EXPECT_FALSE(job.busy());
}

}  // namespace
