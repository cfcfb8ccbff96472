#pragma once
// A replaced global operator new that counts allocations while `alloc_counter::counting` is set,
// for tests that prove a frame allocates nothing. Include it in exactly one file of a test
// executable: it defines the program's operator new and delete.

#include <atomic>
#include <cstdlib>
#include <new>

namespace alloc_counter {
inline std::atomic<bool> counting{false};
inline std::atomic<long> allocations{0};
inline void note() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace alloc_counter

void* operator new(std::size_t size) {
  alloc_counter::note();
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
