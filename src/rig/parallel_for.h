#pragma once
// A small persistent worker pool for splitting a loop over the machine's cores. Workers start
// on first use and wait between jobs, so a call costs a wake-up, not a thread start.

#include <cstddef>
#include <functional>

namespace rig {

// Calls body(begin, end) on disjoint chunks covering [0, count), in parallel on up to
// std::thread::hardware_concurrency() threads (the caller's included), and returns when all are
// done. Runs inline when count < min_chunk * 2, only one core is available, or the process is a
// fork of the one that started the workers. `body` must be safe to run concurrently on disjoint
// ranges. When it throws (std::bad_alloc, say), on a worker or on the caller, the chunks not yet
// started are skipped, the running ones finish, and the first exception is rethrown here, on the
// calling thread; the pool stays usable.
void parallel_for(size_t count, size_t min_chunk, const std::function<void(size_t, size_t)>& body);

// Makes every later parallel_for in this process run on the calling thread. For a child forked
// from a threaded process (the import child): creating threads there, or waking a pool whose
// threads stayed behind, is not safe.
void run_parallel_for_serially();

}  // namespace rig
