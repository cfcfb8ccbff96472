// The worker pool: every index covered once, and an exception thrown in any chunk (a worker's
// or the caller's) comes back to the caller instead of ending the process.

#include "rig/parallel_for.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace {

constexpr size_t kCount = 100000;
constexpr size_t kMinChunk = 1000;

// Runs a plain parallel_for and returns how often each index was visited.
std::vector<int> visits() {
  std::vector<std::atomic<int>> seen(kCount);
  rig::parallel_for(kCount, kMinChunk, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) ++seen[i];
  });
  std::vector<int> out(kCount);
  for (size_t i = 0; i < kCount; ++i) out[i] = seen[i];
  return out;
}

TEST(ParallelFor, CoversEveryIndexOnce) {
  const std::vector<int> seen = visits();
  for (size_t i = 0; i < kCount; ++i) ASSERT_EQ(seen[i], 1) << i;
}

// The chunk that does not start at 0 is never the caller's: it runs on a worker thread.
TEST(ParallelFor, AnAllocationFailureOnAWorkerIsRethrownOnTheCaller) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one core: parallel_for runs inline";
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> thrown_on_worker{false};
  EXPECT_THROW(rig::parallel_for(kCount, kMinChunk,
                                 [&](size_t begin, size_t) {
                                   if (begin == 0) return;
                                   thrown_on_worker = thrown_on_worker || std::this_thread::get_id() != caller;
                                   throw std::bad_alloc();
                                 }),
               std::bad_alloc);
  EXPECT_TRUE(thrown_on_worker);
  // The pool is still whole: the next call covers everything.
  const std::vector<int> seen = visits();
  for (size_t i = 0; i < kCount; ++i) ASSERT_EQ(seen[i], 1) << i;
}

TEST(ParallelFor, AnExceptionOnTheCallersChunkWaitsForTheWorkersAndIsRethrown) {
  std::atomic<int> finished{0};
  EXPECT_THROW(rig::parallel_for(kCount, kMinChunk,
                                 [&](size_t begin, size_t) {
                                   if (begin == 0) throw std::runtime_error("first chunk");
                                   std::this_thread::sleep_for(std::chrono::milliseconds(20));
                                   ++finished;
                                 }),
               std::runtime_error);
  // Every chunk a worker had started finished before parallel_for returned: the count no longer
  // moves once the caller has the exception.
  const int at_return = finished;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(finished, at_return);
  const std::vector<int> seen = visits();
  for (size_t i = 0; i < kCount; ++i) ASSERT_EQ(seen[i], 1) << i;
}

// When every chunk throws, exactly one exception arrives, one of theirs.
TEST(ParallelFor, WhenEveryChunkThrowsOneOfTheirExceptionsArrives) {
  std::mutex m;
  std::vector<size_t> begins;
  try {
    rig::parallel_for(kCount, kMinChunk, [&](size_t begin, size_t) {
      {
        std::lock_guard<std::mutex> guard(m);
        begins.push_back(begin);
      }
      throw std::runtime_error(std::to_string(begin));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    bool one_of_them = false;
    for (size_t b : begins) one_of_them = one_of_them || e.what() == std::to_string(b);
    EXPECT_TRUE(one_of_them) << e.what();
  }
}

// The inline path (too little work to split) throws straight through.
TEST(ParallelFor, AnExceptionOnTheInlinePathPassesThrough) {
  EXPECT_THROW(rig::parallel_for(10, kMinChunk, [](size_t, size_t) { throw std::bad_alloc(); }), std::bad_alloc);
}

}  // namespace
