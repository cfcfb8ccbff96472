#pragma once
// Private to src/rig: the hash by which rig::share_keys and detail::KeyTimelines find key-time
// arrays equal bit for bit.

#include <cstddef>
#include <cstdint>

namespace rig::detail {

// FNV-1a over the bits of `count` key times: equal arrays hash alike, so candidates need comparing
// only within one hash. No allocation.
inline uint64_t hash_times(const float* times, uint32_t count) {
  uint64_t h = 1469598103934665603ull ^ count;
  const unsigned char* p = reinterpret_cast<const unsigned char*>(times);
  for (size_t i = 0; i < static_cast<size_t>(count) * sizeof(float); ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

}  // namespace rig::detail
