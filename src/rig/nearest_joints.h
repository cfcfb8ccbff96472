#pragma once
// The search under both distance schemes: for every vertex, the nearest and second-nearest
// candidate joints by squared Euclidean distance in model space. A SIMD (AVX-512 where the CPU has
// AVX-512F, else AVX2, chosen at run time) and multi-threaded fast path, and the plain loop it must
// agree with exactly.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace rig {

// The result for one vertex: candidate indices (into the candidate list, not joint indices) and
// squared distances. With one candidate, second == first and d2 is +inf. A position that is not
// finite gets candidate 0 at +inf.
struct NearestPair {
  uint32_t first, second;
  float d1, d2;
};

// Fills out[v] for each of the `count` positions against `candidates` (at least one). Ties go to
// the lower candidate index. Squared distances are computed as dx*dx + dy*dy + dz*dz in that
// order, so both implementations pick the same joints bit for bit. `out` holds `count` entries.
void nearest_two(const glm::vec3* positions, size_t count, const std::vector<glm::vec3>& candidates, NearestPair* out);

// Like nearest_two, but only `first` and `d1` are meaningful (second == first, d2 = +inf): the
// nearest scheme needs no runner-up, and skipping it halves the work.
void nearest_one(const glm::vec3* positions, size_t count, const std::vector<glm::vec3>& candidates, NearestPair* out);

// nearest_two and nearest_one on the calling thread only (SIMD where available), for callers
// that split the work themselves and do more per vertex in the same pass.
void nearest_two_serial(const glm::vec3* positions, size_t count, const std::vector<glm::vec3>& candidates,
                        NearestPair* out);
void nearest_one_serial(const glm::vec3* positions, size_t count, const std::vector<glm::vec3>& candidates,
                        NearestPair* out);

// The vertices per thread below which splitting a search over `candidates` joints is not worth
// a worker's wake-up (about 50k distance evaluations).
size_t search_min_chunk(size_t candidates);

// The same with a plain scalar loop, one thread: the reference the fast path is tested against.
void nearest_two_reference(const glm::vec3* positions, size_t count, const std::vector<glm::vec3>& candidates,
                           NearestPair* out);

// True when nearest_two uses a SIMD kernel on this machine: the CPU has AVX2 (the AVX-512 kernel
// is taken over it where AVX-512F is there too); false means the scalar loop.
bool nearest_two_uses_simd();

}  // namespace rig
