#include "render/region_colors.h"

#include <algorithm>
#include <array>

#include "render/vertex_colors.h"

namespace render {

glm::u8vec4 region_palette(int index) {
  static const std::array<glm::u8vec4, kRegionPaletteSize> kPalette = {{
      {230, 80, 70, 255},
      {70, 150, 230, 255},
      {240, 200, 60, 255},
      {120, 200, 90, 255},
      {200, 110, 220, 255},
      {60, 200, 200, 255},
      {240, 140, 40, 255},
      {150, 110, 70, 255},
      {110, 120, 240, 255},
      {230, 120, 160, 255},
      {40, 140, 90, 255},
      {190, 220, 130, 255},
  }};
  return kPalette[static_cast<size_t>(((index % kRegionPaletteSize) + kRegionPaletteSize) % kRegionPaletteSize)];
}

void region_colors(const rig::Rig& rig, const std::vector<rig::VertexWeights>& weights, std::vector<glm::u8vec4>* out) {
  const int n = rig.skeleton.joint_count();
  out->resize(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) (*out)[static_cast<size_t>(j)] = rgba8(joint_color(static_cast<uint32_t>(j)));
  // Neighbour pairs (a, b), a < b, packed into one key each; sorted and made unique.
  std::vector<uint64_t> pairs;
  std::vector<uint8_t> dominates(static_cast<size_t>(n), 0);
  for (size_t m = 0; m < rig.meshes.size() && m < weights.size(); ++m) {
    const rig::Mesh& mesh = rig.meshes[m];
    const rig::VertexWeights& w = weights[m];
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      int d[3];
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = mesh.indices[t + static_cast<size_t>(k)];
        d[k] = v < w.vertex_count() ? rig::dominant_joint(w, v) : -1;
        if (d[k] >= 0 && d[k] < n) dominates[static_cast<size_t>(d[k])] = 1;
      }
      for (int k = 0; k < 3; ++k) {
        const int a = d[k], b = d[(k + 1) % 3];
        if (a < 0 || b < 0 || a == b || a >= n || b >= n) continue;
        pairs.push_back((static_cast<uint64_t>(std::min(a, b)) << 32) | static_cast<uint32_t>(std::max(a, b)));
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  // Greedy in joint order (parents first): the palette colour least used among the neighbours
  // coloured so far, the lowest index on ties.
  std::vector<int> color(static_cast<size_t>(n), -1);
  std::vector<std::vector<int>> neighbours(static_cast<size_t>(n));
  for (uint64_t p : pairs) {
    const int a = static_cast<int>(p >> 32), b = static_cast<int>(p & 0xffffffffu);
    neighbours[static_cast<size_t>(a)].push_back(b);
    neighbours[static_cast<size_t>(b)].push_back(a);
  }
  int next = 0;  // joints without neighbours still cycle through the palette
  for (int j = 0; j < n; ++j) {
    if (!dominates[static_cast<size_t>(j)]) continue;
    std::array<int, kRegionPaletteSize> used{};
    for (int k : neighbours[static_cast<size_t>(j)])
      if (color[static_cast<size_t>(k)] >= 0) ++used[static_cast<size_t>(color[static_cast<size_t>(k)])];
    int best = -1;
    for (int c = 0; c < kRegionPaletteSize; ++c) {
      const int candidate = (next + c) % kRegionPaletteSize;
      if (best < 0 || used[static_cast<size_t>(candidate)] < used[static_cast<size_t>(best)]) best = candidate;
    }
    color[static_cast<size_t>(j)] = best;
    next = (best + 1) % kRegionPaletteSize;
    (*out)[static_cast<size_t>(j)] = region_palette(best);
  }
}

}  // namespace render
