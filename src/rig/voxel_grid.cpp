#include "rig/voxel_grid.h"

#include "rig/point_bounds.h"

#include <algorithm>
#include <cmath>

#include "rig/schemes.h"

namespace rig {

namespace {

constexpr float kGrow = 1e-4f;  // of a cell's edge: a surface on a cell face marks both sides

// The interval of the three corners' projections on `axis` lies farther than the cube's
// projected radius from the cube's centre (at the origin): `axis` separates them.
bool separated(const glm::vec3& axis, float half, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const float pa = glm::dot(axis, a), pb = glm::dot(axis, b), pc = glm::dot(axis, c);
  const float r = half * (std::fabs(axis.x) + std::fabs(axis.y) + std::fabs(axis.z));
  return std::min({pa, pb, pc}) > r || std::max({pa, pb, pc}) < -r;
}

}  // namespace

glm::ivec3 VoxelGrid::cell_of(const glm::vec3& p) const {
  const glm::vec3 f = (p - origin) / cell;
  glm::ivec3 c;
  for (int k = 0; k < 3; ++k) {
    const float v = std::floor(std::clamp(f[k], 1.0f, static_cast<float>(dims[k] - 2)));
    c[k] = std::clamp(static_cast<int>(v), 1, dims[k] - 2);
  }
  return c;
}

bool layout_grid(const glm::vec3& lo, const glm::vec3& hi, int resolution, size_t max_cells, VoxelGrid* grid) {
  grid->dims = glm::ivec3(0);
  grid->label.clear();
  const glm::vec3 size = hi - lo;
  const float longest = std::max({size.x, size.y, size.z});
  if (!(longest > 0.0f) || !std::isfinite(longest) || resolution < 1) return false;
  const float cell = longest / static_cast<float>(resolution);
  glm::ivec3 inner;
  for (int k = 0; k < 3; ++k) {
    inner[k] = std::clamp(static_cast<int>(std::ceil(size[k] / cell)), 1, resolution);
  }
  const glm::ivec3 dims = inner + 2;
  const double cells = static_cast<double>(dims.x) * dims.y * dims.z;
  if (cells > static_cast<double>(max_cells) || cells > 4.0e9) return false;
  grid->dims = dims;
  grid->cell = cell;
  // Centre the model in the inner box; the border is one cell outside it.
  grid->origin = 0.5f * (lo + hi) - 0.5f * glm::vec3(inner) * cell - glm::vec3(cell);
  grid->label.assign(grid->cell_count(), uint8_t(VoxelLabel::kEmpty));
  return true;
}

void layout_window(const VoxelGrid& parent, const glm::ivec3& first, const glm::ivec3& last, VoxelGrid* grid) {
  grid->dims = last - first + 3;
  grid->cell = parent.cell;
  grid->origin = parent.origin + glm::vec3(first - 1) * parent.cell;
  grid->label.assign(grid->cell_count(), uint8_t(VoxelLabel::kEmpty));
}

bool triangle_overlaps_cube(const glm::vec3& center, float half, const glm::vec3& a0, const glm::vec3& b0,
                            const glm::vec3& c0) {
  const glm::vec3 a = a0 - center, b = b0 - center, c = c0 - center;
  // The cube's own axes: the triangle's bounding box against the cube.
  for (int k = 0; k < 3; ++k) {
    if (std::min({a[k], b[k], c[k]}) > half || std::max({a[k], b[k], c[k]}) < -half) return false;
  }
  const glm::vec3 e0 = b - a, e1 = c - b, e2 = a - c;
  // The triangle's plane (a zero normal of a degenerate triangle separates nothing).
  if (separated(glm::cross(e0, e1), half, a, b, c)) return false;
  const glm::vec3 axes[3] = {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)};
  for (const glm::vec3& u : axes) {
    if (separated(glm::cross(u, e0), half, a, b, c)) return false;
    if (separated(glm::cross(u, e1), half, a, b, c)) return false;
    if (separated(glm::cross(u, e2), half, a, b, c)) return false;
  }
  return true;
}

bool mark_surface(const glm::vec3* positions, size_t count, const uint32_t* indices, const uint32_t* triangles,
                  size_t triangle_count, VoxelGrid* grid, SchemeProgress* progress, size_t* used) {
  const float cell = grid->cell;
  const float half = 0.5f * cell * (1.0f + kGrow);
  const glm::ivec3 top = grid->dims - 2;
  size_t marked = 0;
  for (size_t n = 0; n < triangle_count; ++n) {
    if ((n & 4095) == 4095 && progress && progress->cancelled()) return false;
    const size_t t = triangles ? triangles[n] : n;
    const uint32_t i0 = indices[3 * t], i1 = indices[3 * t + 1], i2 = indices[3 * t + 2];
    if (i0 >= count || i1 >= count || i2 >= count) continue;
    const glm::vec3 a = positions[i0], b = positions[i1], c = positions[i2];
    if (!is_finite(a) || !is_finite(b) || !is_finite(c)) continue;
    ++marked;
    const glm::vec3 lo = (glm::min(a, glm::min(b, c)) - grid->origin) / cell - kGrow;
    const glm::vec3 hi = (glm::max(a, glm::max(b, c)) - grid->origin) / cell + kGrow;
    glm::ivec3 first, last;
    for (int k = 0; k < 3; ++k) {
      first[k] = std::clamp(static_cast<int>(std::floor(std::max(lo[k], 0.0f))), 1, top[k]);
      last[k] = std::clamp(static_cast<int>(std::floor(std::min(hi[k], float(top[k])))), 1, top[k]);
    }
    const bool one_cell = first == last;
    for (int z = first.z; z <= last.z; ++z) {
      for (int y = first.y; y <= last.y; ++y) {
        for (int x = first.x; x <= last.x; ++x) {
          uint8_t& l = grid->label[grid->index(x, y, z)];
          if (l == uint8_t(VoxelLabel::kSurface)) continue;
          if (one_cell || triangle_overlaps_cube(grid->center({x, y, z}), half, a, b, c)) {
            l = uint8_t(VoxelLabel::kSurface);
          }
        }
      }
    }
  }
  if (used) *used = marked;
  return true;
}

size_t fill_exterior(VoxelGrid* grid, std::vector<uint32_t>* queue) {
  const glm::ivec3 d = grid->dims;
  uint8_t* label = grid->label.data();
  queue->clear();
  queue->reserve(grid->cell_count());
  const auto seed = [&](size_t i) {
    if (label[i] == uint8_t(VoxelLabel::kEmpty)) {
      label[i] = uint8_t(VoxelLabel::kExterior);
      queue->push_back(static_cast<uint32_t>(i));
    }
  };
  // The border layer is never surface: start from all of it.
  for (int z = 0; z < d.z; ++z) {
    for (int y = 0; y < d.y; ++y) {
      for (int x = 0; x < d.x; ++x) {
        if (x == 0 || y == 0 || z == 0 || x == d.x - 1 || y == d.y - 1 || z == d.z - 1) seed(grid->index(x, y, z));
      }
    }
  }
  const size_t sx = 1, sy = static_cast<size_t>(d.x), sz = static_cast<size_t>(d.x) * d.y;
  for (size_t head = 0; head < queue->size(); ++head) {
    const size_t i = (*queue)[head];
    const glm::ivec3 c = grid->coords(i);
    if (c.x > 0) seed(i - sx);
    if (c.x < d.x - 1) seed(i + sx);
    if (c.y > 0) seed(i - sy);
    if (c.y < d.y - 1) seed(i + sy);
    if (c.z > 0) seed(i - sz);
    if (c.z < d.z - 1) seed(i + sz);
  }
  size_t solid = 0;
  for (size_t i = 0, n = grid->cell_count(); i < n; ++i) {
    if (label[i] == uint8_t(VoxelLabel::kEmpty)) label[i] = uint8_t(VoxelLabel::kInterior);
    solid += label[i] != uint8_t(VoxelLabel::kExterior);
  }
  return solid;
}

size_t fill_by_votes(const glm::vec3* positions, size_t count, const uint32_t* indices, const uint32_t* triangles,
                     size_t triangle_count, VoxelGrid* grid, std::vector<uint8_t>* votes) {
  const auto corners = [&](size_t n, glm::vec3* p) {
    const size_t t = triangles ? triangles[n] : n;
    for (int k = 0; k < 3; ++k) {
      const uint32_t i = indices[3 * t + k];
      if (i >= count || !is_finite(positions[i])) return false;
      p[k] = positions[i];
    }
    return true;
  };
  // Outward winding: the enclosed volume is positive.
  double volume = 0.0;
  glm::vec3 p[3];
  for (size_t n = 0; n < triangle_count; ++n) {
    if (!corners(n, p)) continue;
    const glm::vec3 o = grid->origin;
    volume += glm::dot(glm::dvec3(p[0] - o), glm::cross(glm::dvec3(p[1] - o), glm::dvec3(p[2] - o)));
  }
  const float outward = volume < 0.0 ? -1.0f : 1.0f;
  const glm::ivec3 d = grid->dims;
  votes->assign(grid->cell_count(), 0);
  struct Hit {
    uint32_t row;
    float depth;
    int8_t facing;  // +1: the triangle's outside is towards +axis
  };
  std::vector<Hit> hits;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    hits.clear();
    for (size_t n = 0; n < triangle_count; ++n) {
      if (!corners(n, p)) continue;
      const glm::vec3 normal = glm::cross(p[1] - p[0], p[2] - p[0]) * outward;
      if (normal[axis] == 0.0f) continue;  // edge-on along this axis: no row crosses it
      // The rows whose centre line lies inside the triangle's shadow on the (u, v) plane.
      const glm::vec2 a((p[0][u] - grid->origin[u]) / grid->cell, (p[0][v] - grid->origin[v]) / grid->cell);
      const glm::vec2 b((p[1][u] - grid->origin[u]) / grid->cell, (p[1][v] - grid->origin[v]) / grid->cell);
      const glm::vec2 c((p[2][u] - grid->origin[u]) / grid->cell, (p[2][v] - grid->origin[v]) / grid->cell);
      const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      if (area == 0.0f) continue;
      const int i0 = std::max(1, static_cast<int>(std::ceil(std::min({a.x, b.x, c.x}) - 0.5f)));
      const int i1 = std::min(d[u] - 2, static_cast<int>(std::floor(std::max({a.x, b.x, c.x}) - 0.5f)));
      const int j0 = std::max(1, static_cast<int>(std::ceil(std::min({a.y, b.y, c.y}) - 0.5f)));
      const int j1 = std::min(d[v] - 2, static_cast<int>(std::floor(std::max({a.y, b.y, c.y}) - 0.5f)));
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
          const glm::vec2 q(static_cast<float>(i) + 0.5f, static_cast<float>(j) + 0.5f);
          const float wa = ((b.x - q.x) * (c.y - q.y) - (b.y - q.y) * (c.x - q.x)) / area;
          const float wb = ((c.x - q.x) * (a.y - q.y) - (c.y - q.y) * (a.x - q.x)) / area;
          const float wc = 1.0f - wa - wb;
          if (wa < 0.0f || wb < 0.0f || wc < 0.0f) continue;
          const float depth = wa * p[0][axis] + wb * p[1][axis] + wc * p[2][axis];
          hits.push_back({static_cast<uint32_t>(j * d[u] + i), depth, static_cast<int8_t>(normal[axis] > 0 ? 1 : -1)});
        }
      }
    }
    std::sort(hits.begin(), hits.end(),
              [](const Hit& x, const Hit& y) { return x.row != y.row ? x.row < y.row : x.depth < y.depth; });
    glm::ivec3 cell;
    for (size_t h = 0; h < hits.size();) {
      size_t e = h;
      while (e < hits.size() && hits[e].row == hits[h].row) ++e;
      cell[u] = static_cast<int>(hits[h].row % static_cast<uint32_t>(d[u]));
      cell[v] = static_cast<int>(hits[h].row / static_cast<uint32_t>(d[u]));
      size_t next = h;  // the first hit beyond the cell's centre
      for (int k = 1; k <= d[axis] - 2; ++k) {
        const float at = grid->origin[axis] + (static_cast<float>(k) + 0.5f) * grid->cell;
        while (next < e && hits[next].depth <= at) ++next;
        const bool ahead = next < e && hits[next].facing > 0;  // the back of a surface ahead
        const bool behind = next > h && hits[next - 1].facing < 0;
        if (ahead && behind) {
          cell[axis] = k;
          ++(*votes)[grid->index(cell.x, cell.y, cell.z)];
        }
      }
      h = e;
    }
  }
  size_t turned = 0;
  for (size_t i = 0, n = grid->cell_count(); i < n; ++i) {
    if (grid->label[i] == uint8_t(VoxelLabel::kExterior) && (*votes)[i] >= 2) {
      grid->label[i] = uint8_t(VoxelLabel::kInterior);
      ++turned;
    }
  }
  return turned;
}

}  // namespace rig
