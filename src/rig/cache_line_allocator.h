#pragma once
// A std::allocator that starts every block on a 64-byte cache line: a 64-byte element (a
// glm::mat4) then never straddles two lines, which the AVX-512 skinning kernel's one-register
// matrix loads need to run at full speed (docs/PERFORMANCE.md (c')).

#include <cstddef>
#include <new>

namespace rig {

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlignment{64};

  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}  // NOLINT: allocators convert implicitly

  // Throws std::bad_alloc as operator new does.
  T* allocate(size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
  void deallocate(T* p, size_t) noexcept { ::operator delete(p, kAlignment); }

  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const {
    return true;
  }
  template <class U>
  bool operator!=(const CacheLineAllocator<U>&) const {
    return false;
  }
};

}  // namespace rig
