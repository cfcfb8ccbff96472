#pragma once
// A replaced global operator new that counts allocations while `alloc_counter::counting` is set,
// for tests that prove a frame allocates nothing. Include it in exactly one file of a test
// executable: it defines the program's operator new and delete.

#include <execinfo.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>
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

// Every replaceable form is replaced, so that no allocation escapes the count and every block is
// freed by the allocator that made it (AddressSanitizer reports a block made by its own operator
// new and freed by a replaced delete, as libLLVM's nothrow and aligned forms would be).
namespace alloc_counter {
inline void* allocate(std::size_t size, std::size_t alignment) noexcept {
  note();
  if (size == 0) size = 1;
  if (alignment <= alignof(std::max_align_t)) return std::malloc(size);
  void* p = nullptr;
  return posix_memalign(&p, alignment, size) == 0 ? p : nullptr;
}
inline void* allocate_or_throw(std::size_t size, std::size_t alignment) {
  if (void* p = allocate(size, alignment)) return p;
  throw std::bad_alloc();
}
}  // namespace alloc_counter

void* operator new(std::size_t size) {
  return alloc_counter::allocate_or_throw(size, 0);
}
void* operator new[](std::size_t size) {
  return alloc_counter::allocate_or_throw(size, 0);
}
void* operator new(std::size_t size, std::align_val_t a) {
  return alloc_counter::allocate_or_throw(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return alloc_counter::allocate_or_throw(size, static_cast<std::size_t>(a));
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return alloc_counter::allocate(size, 0);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return alloc_counter::allocate(size, 0);
}
void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  return alloc_counter::allocate(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  return alloc_counter::allocate(size, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
