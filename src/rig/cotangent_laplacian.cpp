#include "rig/cotangent_laplacian.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace rig {

namespace {

constexpr double kMaxCotangent = 1e4;

// The cotangent of the angle at `at` between the edges to `p` and `q`, clamped.
double cotangent(const glm::dvec3& at, const glm::dvec3& p, const glm::dvec3& q) {
  const glm::dvec3 u = p - at, v = q - at;
  const double sine = glm::length(glm::cross(u, v));
  if (!(sine > 0.0)) return 0.0;
  const double c = glm::dot(u, v) / sine;
  return std::isfinite(c) ? std::clamp(c, 0.0, kMaxCotangent) : 0.0;
}

}  // namespace

void cotangent_laplacian(const std::vector<glm::dvec3>& points, const uint32_t* indices, size_t triangle_count,
                         std::vector<SparseEntry>* entries, std::vector<double>* mass) {
  const size_t n = points.size();
  mass->assign(n, 0.0);
  entries->reserve(entries->size() + triangle_count * 9);
  for (size_t t = 0; t < triangle_count; ++t) {
    const uint32_t i = indices[3 * t], j = indices[3 * t + 1], k = indices[3 * t + 2];
    if (i >= n || j >= n || k >= n || i == j || j == k || i == k) continue;
    const glm::dvec3 &a = points[i], &b = points[j], &c = points[k];
    const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
    if (!(area > 0.0) || !std::isfinite(area)) continue;
    // The angle at each corner faces the opposite edge.
    const double ci = 0.5 * cotangent(a, b, c), cj = 0.5 * cotangent(b, c, a), ck = 0.5 * cotangent(c, a, b);
    const auto edge = [&](uint32_t p, uint32_t q, double w) {
      entries->push_back({p, q, -w});
      entries->push_back({q, p, -w});
      entries->push_back({p, p, w});
      entries->push_back({q, q, w});
    };
    edge(j, k, ci);
    edge(k, i, cj);
    edge(i, j, ck);
    (*mass)[i] += area / 3.0;
    (*mass)[j] += area / 3.0;
    (*mass)[k] += area / 3.0;
  }
}

}  // namespace rig
