#include "rig/voxel_smoothing.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "rig/parallel_for.h"
#include "rig/voxel_slots.h"

namespace rig {

bool smooth_slots(const std::vector<uint32_t>& triangles, const std::vector<glm::vec3>& points, float cell,
                  size_t candidates, int k, int passes, SchemeProgress* progress, std::vector<Influence>* slots,
                  std::vector<uint8_t>* used) {
  const size_t distinct = points.size();
  if (passes <= 0 || triangles.empty()) return true;
  // The welded edges, each vertex's neighbours sorted and unique.
  std::vector<uint32_t> first(distinct + 1, 0), next;
  const size_t triangle_count = triangles.size() / 3;
  const auto each_edge = [&](auto&& f) {
    for (size_t t = 0; t < triangle_count; ++t) {
      const uint32_t* v = &triangles[3 * t];
      if (v[0] == kNoSlot || v[1] == kNoSlot || v[2] == kNoSlot) continue;
      for (int e = 0; e < 3; ++e) {
        const uint32_t a = v[e], b = v[(e + 1) % 3];
        if (a == b) continue;
        f(a, b);
        f(b, a);
      }
    }
  };
  each_edge([&](uint32_t a, uint32_t) { ++first[a + 1]; });
  for (size_t u = 0; u < distinct; ++u) first[u + 1] += first[u];
  next.resize(first[distinct]);
  {
    std::vector<uint32_t> fill(first.begin(), first.end() - 1);
    each_edge([&](uint32_t a, uint32_t b) { next[fill[a]++] = b; });
  }
  std::vector<uint32_t> row_end(distinct);
  for (size_t u = 0; u < distinct; ++u) {
    uint32_t* b = next.data() + first[u];
    std::sort(b, next.data() + first[u + 1]);
    row_end[u] = static_cast<uint32_t>(std::unique(b, next.data() + first[u + 1]) - next.data());
  }
  // The share of the neighbours: a half where the edges are at most two cells long, less where
  // they are longer. Smoothing is there to take out the voxels' staircase, which a long edge
  // averages out by itself; on a coarse mesh one ring of neighbours reaches far across a bone.
  std::vector<float> reach(distinct, 0.0f);
  for (size_t u = 0; u < distinct; ++u) {
    float length = 0.0f;
    for (uint32_t e = first[u]; e < row_end[u]; ++e) length += glm::length(points[next[e]] - points[u]);
    const uint32_t n = row_end[u] - first[u];
    if (n > 0 && length > 0.0f) reach[u] = 0.5f * std::min(1.0f, 2.0f * cell * static_cast<float>(n) / length);
  }
  std::vector<Influence> other((*slots).size());
  std::vector<uint8_t> other_used(distinct);
  const size_t n = candidates;
  for (int pass = 0; pass < passes; ++pass) {
    if ((progress && progress->cancelled())) return false;
    parallel_for(distinct, 2048, [&](size_t begin, size_t end) {
      std::vector<float> sum(n, 0.0f);
      std::vector<uint32_t> touched;
      touched.reserve(n);
      const auto add = [&](size_t u, float share) {
        for (int i = 0; i < (*used)[u]; ++i) {
          const Influence& f = (*slots)[u * k + i];
          if (sum[f.joint] == 0.0f) touched.push_back(f.joint);
          sum[f.joint] += share * f.weight;
        }
      };
      for (size_t u = begin; u < end; ++u) {
        Influence* dst = &other[u * k];
        if ((*used)[u] == 0) {
          other_used[u] = 0;
          for (int i = 0; i < k; ++i) dst[i] = {kNoSlot, 0.0f};
          continue;
        }
        size_t neighbours = 0;
        for (uint32_t e = first[u]; e < row_end[u]; ++e) neighbours += (*used)[next[e]] > 0;
        touched.clear();
        const float lambda = neighbours > 0 ? reach[u] : 0.0f;
        add(u, 1.0f - lambda);
        for (uint32_t e = first[u]; e < row_end[u]; ++e) {
          if ((*used)[next[e]] > 0) add(next[e], lambda / static_cast<float>(neighbours));
        }
        for (int i = 0; i < k; ++i) dst[i] = {kNoSlot, 0.0f};
        for (uint32_t j : touched) {
          if (sum[j] > 0.0f) offer_to_slots(dst, k, j, sum[j]);
          sum[j] = 0.0f;
        }
        float total = 0.0f;
        int m = 0;
        while (m < k && dst[m].joint != kNoSlot) total += dst[m++].weight;
        for (int i = 0; i < m; ++i) dst[i].weight /= total;
        other_used[u] = static_cast<uint8_t>(m);
      }
    });
    (*slots).swap(other);
    (*used).swap(other_used);
    if (progress) progress->report(0.9f + 0.1f * static_cast<float>(pass + 1) / static_cast<float>(passes));
  }
  return true;
}

}  // namespace rig
