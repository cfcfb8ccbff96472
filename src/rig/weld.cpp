#include "rig/weld.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <numeric>

namespace rig {

namespace {

// The position's bits, with -0 as +0 so that the two compare equal as floats do.
std::array<uint32_t, 3> key(const glm::vec3& p) {
  std::array<uint32_t, 3> k{};
  for (int c = 0; c < 3; ++c) {
    const float v = p[c] == 0.0f ? 0.0f : p[c];
    std::memcpy(&k[static_cast<size_t>(c)], &v, sizeof v);
  }
  return k;
}

}  // namespace

uint32_t weld_positions(const std::vector<glm::vec3>& positions, std::vector<uint32_t>* ids) {
  const size_t n = positions.size();
  ids->assign(n, 0);
  std::vector<std::array<uint32_t, 3>> keys(n);
  for (size_t i = 0; i < n; ++i) keys[i] = key(positions[i]);
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  // Stable: within a run of equal positions the first vertex comes first.
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return keys[a] < keys[b]; });
  // Each run's representative is its first vertex; number representatives by first appearance.
  std::vector<uint32_t> representative(n);
  for (size_t i = 0; i < n; ++i)
    representative[order[i]] =
        (i > 0 && keys[order[i]] == keys[order[i - 1]]) ? representative[order[i - 1]] : order[i];
  std::vector<uint32_t> number(n, UINT32_MAX);
  uint32_t count = 0;
  for (size_t v = 0; v < n; ++v) {
    uint32_t& id = number[representative[v]];
    if (id == UINT32_MAX) id = count++;
    (*ids)[v] = id;
  }
  return count;
}

}  // namespace rig
