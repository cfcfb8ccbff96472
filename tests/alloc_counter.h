#pragma once
// A replaced global operator new that counts allocations while `alloc_counter::counting` is set,
// for tests that prove a frame allocates nothing. Include it in exactly one file of a test
// executable: it defines the program's operator new and delete.

#include <execinfo.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace alloc_counter {
inline std::atomic<bool> counting{false};
inline std::atomic<long> allocations{0};
// With RIGSCOPE_ALLOC_TRACE set, every counted allocation prints its call stack to stderr (run
// the binary through c++filt), to find what a failing count saw.
inline void note() {
  if (!counting.load(std::memory_order_relaxed)) return;
  allocations.fetch_add(1, std::memory_order_relaxed);
  static const bool trace = std::getenv("RIGSCOPE_ALLOC_TRACE") != nullptr;
  if (trace) {
    counting = false;  // backtrace itself may allocate
    void* frames[16];
    backtrace_symbols_fd(frames, backtrace(frames, 16), 2);
    (void)!write(2, "--\n", 3);
    counting = true;
  }
}
}  // namespace alloc_counter

void* operator new(std::size_t size) {
  alloc_counter::note();
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
