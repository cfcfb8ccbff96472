#include "rig/voxel_geodesic.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rig/schemes.h"

namespace rig {

namespace {}  // namespace

bool number_solid(const VoxelGrid& grid, SolidCells* out) {
  const size_t n = grid.cell_count();
  out->id_of.assign(n, -1);
  out->cell.clear();
  out->edge_first.clear();
  out->edge.clear();
  for (size_t i = 0; i < n; ++i) {
    if (!grid.solid(i)) continue;
    if (out->cell.size() >= (size_t{1} << 30)) {
      out->id_of.clear();
      out->cell.clear();
      return false;
    }
    out->id_of[i] = static_cast<int32_t>(out->cell.size());
    out->cell.push_back(static_cast<uint32_t>(i));
  }
  // Solid cells are never on the border layer, so every neighbour of one exists.
  long offset[26];
  uint32_t kind[26];
  int k = 0;
  const long sy = grid.dims.x, sz = static_cast<long>(grid.dims.x) * grid.dims.y;
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        offset[k] = dx + dy * sy + dz * sz;
        kind[k] = static_cast<uint32_t>(dx * dx + dy * dy + dz * dz) << 30;
        ++k;
      }
    }
  }
  out->edge_first.resize(out->cell.size() + 1);
  out->edge_first[0] = 0;
  for (size_t s = 0; s < out->cell.size(); ++s) {
    const long c = out->cell[s];
    for (int j = 0; j < 26; ++j) {
      const int32_t t = out->id_of[c + offset[j]];
      if (t >= 0) out->edge.push_back(static_cast<uint32_t>(t) | kind[j]);
    }
    out->edge_first[s + 1] = static_cast<uint32_t>(out->edge.size());
  }
  return true;
}

bool geodesic_distances(const VoxelGrid& grid, const SolidCells& solid, const uint32_t* seeds, const float* initial,
                        size_t seed_count, GeodesicWork* work, SchemeProgress* progress) {
  const size_t n = solid.size();
  work->distance.assign(n, std::numeric_limits<float>::infinity());
  work->done.assign(n, 0);
  for (std::vector<uint32_t>& b : work->bucket) b.clear();
  // A step's length by its kind (the top two bits of an edge).
  const float step[4] = {0.0f, grid.cell, grid.cell * std::sqrt(2.0f), grid.cell * std::sqrt(3.0f)};
  float* distance = work->distance.data();
  uint8_t* done = work->done.data();
  const uint32_t* edge_first = solid.edge_first.data();
  const uint32_t* edge = solid.edge.data();
  // Dial's buckets one cell edge wide, the shortest step: a cell taken from the lowest bucket can
  // only lengthen a path into a later bucket, so every cell in the lowest bucket is final, in any
  // order. A step is at most sqrt 3 edges, so three buckets in rotation hold every open cell.
  const float width = grid.cell;
  const auto bucket_of = [&](float d) { return static_cast<size_t>(d / width); };
  size_t low = SIZE_MAX;
  for (size_t i = 0; i < seed_count; ++i) {
    const uint32_t s = seeds[i];
    if (s < n && initial[i] < distance[s]) {
      distance[s] = initial[i];
      low = std::min(low, bucket_of(initial[i]));
    }
  }
  if (low == SIZE_MAX) return true;
  // Seeds may start many buckets apart: they wait, ordered, until the sweep reaches theirs.
  std::vector<uint32_t>& waiting = work->waiting;
  waiting.clear();
  for (size_t i = 0; i < seed_count; ++i) {
    const uint32_t s = seeds[i];
    if (s < n && distance[s] == initial[i]) waiting.push_back(s);
  }
  std::sort(waiting.begin(), waiting.end(),
            [&](uint32_t a, uint32_t b) { return distance[a] != distance[b] ? distance[a] < distance[b] : a < b; });
  size_t next_seed = 0, open = 0, settled = 0;
  for (size_t current = low;; ++current) {
    while (next_seed < waiting.size() && bucket_of(distance[waiting[next_seed]]) <= current + 2) {
      const uint32_t s = waiting[next_seed++];
      work->bucket[bucket_of(distance[s]) % 3].push_back(s);
      ++open;
    }
    if (open == 0) {
      if (next_seed == waiting.size()) break;
      current = bucket_of(distance[waiting[next_seed]]) - 1;
      continue;
    }
    std::vector<uint32_t>& here = work->bucket[current % 3];
    // Cells pushed into this bucket while it is swept are final too (a step of a whole edge
    // from a cell of this bucket lands in the next one at the earliest): the loop sees them.
    for (size_t i = 0; i < here.size(); ++i) {
      const uint32_t s = here[i];
      if (done[s]) continue;
      done[s] = 1;
      if ((++settled & 65535) == 0 && progress && progress->cancelled()) return false;
      const float d = distance[s];
      for (uint32_t e = edge_first[s], end = edge_first[s + 1]; e < end; ++e) {
        const uint32_t t = edge[e] & 0x3fffffffu;
        if (done[t]) continue;
        const float nd = d + step[edge[e] >> 30];
        if (nd < distance[t]) {
          distance[t] = nd;
          work->bucket[bucket_of(nd) % 3].push_back(t);
          ++open;
        }
      }
    }
    open -= here.size();
    here.clear();
  }
  return true;
}

}  // namespace rig
