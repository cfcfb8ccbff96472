#include "rig/voxel_shells.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "rig/schemes.h"

namespace rig {

namespace {

uint32_t root(std::vector<uint32_t>& parent, uint32_t v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

bool usable(const glm::vec3* p, size_t count, const uint32_t* t) {
  for (int k = 0; k < 3; ++k) {
    if (t[k] >= count) return false;
    const glm::vec3& q = p[t[k]];
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) return false;
  }
  return true;
}

// Gives `shell` its row when its solid (`solid(grid cell)`) is closed and holds a bone.
template <typename Solid>
void add_row(size_t shell, bool closed, Solid solid, const uint32_t* raster_first, const uint32_t* raster_cells,
             size_t candidate_count, ShellBones* out) {
  if (!closed) return;
  const size_t row = out->allowed.size() / candidate_count;
  out->allowed.resize(out->allowed.size() + candidate_count, 0);
  bool any = false;
  for (size_t c = 0; c < candidate_count; ++c) {
    for (uint32_t r = raster_first[c]; r < raster_first[c + 1]; ++r) {
      if (solid(raster_cells[r])) {
        out->allowed[row * candidate_count + c] = 1;
        any = true;
        break;
      }
    }
  }
  if (!any) {
    out->allowed.resize(row * candidate_count);
    return;
  }
  out->row_of[shell] = static_cast<int32_t>(row);
  ++out->restricted_shells;
}

}  // namespace

bool find_shell_bones(const VoxelGrid& grid, const glm::vec3* positions, size_t count, const uint32_t* triangles,
                      size_t triangle_count, const uint32_t* raster_first, const uint32_t* raster_cells,
                      size_t candidate_count, SchemeProgress* progress, ShellBones* out) {
  out->candidate_count = candidate_count;
  out->allowed.clear();
  out->restricted_shells = 0;
  std::vector<uint32_t> parent(count);
  std::iota(parent.begin(), parent.end(), 0u);
  for (size_t t = 0; t < triangle_count; ++t) {
    const uint32_t* tri = triangles + 3 * t;
    if (!usable(positions, count, tri)) continue;
    const uint32_t a = root(parent, tri[0]), b = root(parent, tri[1]), c = root(parent, tri[2]);
    parent[b] = a;
    parent[root(parent, c)] = a;
  }
  // Shell numbers in the order of each shell's first vertex.
  out->shell_of.assign(count, 0);
  std::vector<uint32_t> number(count, UINT32_MAX);
  uint32_t shells = 0;
  for (size_t v = 0; v < count; ++v) {
    const uint32_t r = root(parent, static_cast<uint32_t>(v));
    if (number[r] == UINT32_MAX) number[r] = shells++;
    out->shell_of[v] = number[r];
  }
  out->row_of.assign(shells, -1);
  if (candidate_count == 0 || shells == 0) return true;
  // Each shell's triangles and the inner cells they lie in.
  std::vector<uint32_t> first(shells + 1, 0), lists;
  std::vector<glm::ivec3> lo(shells, glm::ivec3(INT32_MAX)), hi(shells, glm::ivec3(INT32_MIN));
  for (size_t t = 0; t < triangle_count; ++t) {
    const uint32_t* tri = triangles + 3 * t;
    if (!usable(positions, count, tri)) continue;
    const uint32_t s = out->shell_of[tri[0]];
    ++first[s + 1];
    for (int k = 0; k < 3; ++k) {
      const glm::ivec3 c = grid.cell_of(positions[tri[k]]);
      lo[s] = glm::min(lo[s], c);
      hi[s] = glm::max(hi[s], c);
    }
  }
  size_t with_triangles = 0;
  for (uint32_t s = 0; s < shells; ++s) {
    with_triangles += first[s + 1] > 0;
    first[s + 1] += first[s];
  }
  if (with_triangles == 1) {
    bool closed = false;
    for (uint8_t l : grid.label) closed = closed || l == uint8_t(VoxelLabel::kInterior);
    for (uint32_t only = 0; only < shells; ++only) {
      if (first[only + 1] == first[only]) continue;
      add_row(
          only, closed, [&](uint32_t cell) { return grid.solid(cell); }, raster_first, raster_cells, candidate_count,
          out);
    }
    return true;
  }
  lists.resize(first[shells]);
  {
    std::vector<uint32_t> fill(first.begin(), first.end() - 1);
    for (size_t t = 0; t < triangle_count; ++t) {
      const uint32_t* tri = triangles + 3 * t;
      if (usable(positions, count, tri)) lists[fill[out->shell_of[tri[0]]]++] = static_cast<uint32_t>(t);
    }
  }
  const glm::ivec3 top = grid.dims - 2;
  const auto window_cells = [&](uint32_t s) {
    const glm::ivec3 size = glm::min(hi[s] + 1, top) - glm::max(lo[s] - 1, glm::ivec3(1)) + 3;
    return static_cast<double>(size.x) * size.y * size.z;
  };
  std::vector<uint32_t> order;
  for (uint32_t s = 0; s < shells; ++s) {
    if (first[s + 1] - first[s] >= 4) order.push_back(s);
  }
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    const double ca = window_cells(a), cb = window_cells(b);
    return ca != cb ? ca > cb : a < b;
  });
  double budget = 2.0 * static_cast<double>(grid.cell_count());
  VoxelGrid window;
  std::vector<uint32_t> queue;
  std::vector<uint8_t> votes;
  for (uint32_t s : order) {
    const double cells = window_cells(s);
    if (cells > budget) continue;
    budget -= cells;
    const glm::ivec3 from = glm::max(lo[s] - 1, glm::ivec3(1)), to = glm::min(hi[s] + 1, top);
    layout_window(grid, from, to, &window);
    if (!mark_surface(positions, count, triangles, lists.data() + first[s], first[s + 1] - first[s], &window,
                      progress)) {
      return false;
    }
    fill_exterior(&window, &queue);
    fill_by_votes(positions, count, triangles, lists.data() + first[s], first[s + 1] - first[s], &window, &votes);
    bool closed = false;
    for (uint8_t l : window.label) closed = closed || l == uint8_t(VoxelLabel::kInterior);
    const auto solid = [&](uint32_t cell) {
      const glm::ivec3 c = grid.coords(cell) - from + 1;
      if (glm::any(glm::lessThan(c, glm::ivec3(1))) || glm::any(glm::greaterThan(c, window.dims - 2))) return false;
      return window.solid(window.index(c.x, c.y, c.z));
    };
    add_row(s, closed, solid, raster_first, raster_cells, candidate_count, out);
    if (progress && progress->cancelled()) return false;
  }
  return true;
}

}  // namespace rig
