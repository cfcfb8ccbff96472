#include "rig/facing.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <glm/geometric.hpp>

#include "rig/point_bounds.h"
#include "rig/weld.h"

namespace rig {

namespace {

uint32_t find_root(std::vector<uint32_t>* parent, uint32_t v) {
  while ((*parent)[v] != v) v = (*parent)[v] = (*parent)[(*parent)[v]];
  return v;
}

}  // namespace

Facing mesh_facing(const Mesh& mesh) {
  std::vector<uint32_t> id;
  const uint32_t count = weld_positions(mesh.positions, &id);
  // Directed edges of the triangles with three distinct corners, as (from << 32 | to).
  std::vector<uint64_t> edges;
  edges.reserve(mesh.indices.size());
  std::vector<uint32_t> parent(count);
  std::iota(parent.begin(), parent.end(), 0u);
  PointBounds box;
  for (const glm::vec3& p : mesh.positions) box.add(p);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = id[mesh.indices[t]], b = id[mesh.indices[t + 1]], c = id[mesh.indices[t + 2]];
    if (a == b || b == c || c == a) continue;
    for (const auto& [from, to] : {std::pair<uint32_t, uint32_t>{a, b}, {b, c}, {c, a}})
      edges.push_back(static_cast<uint64_t>(from) << 32 | to);
    parent[find_root(&parent, b)] = find_root(&parent, a);
    parent[find_root(&parent, c)] = find_root(&parent, a);
  }
  if (edges.empty()) return Facing::kTwoSided;
  std::sort(edges.begin(), edges.end());
  for (size_t e = 0; e < edges.size(); ++e) {
    if (e > 0 && edges[e] == edges[e - 1]) return Facing::kTwoSided;  // two triangles wound alike, or a fan
    const uint64_t reverse = (edges[e] << 32) | (edges[e] >> 32);
    if (!std::binary_search(edges.begin(), edges.end(), reverse)) return Facing::kTwoSided;  // a border
  }
  // Six times each shell's signed volume, about the bounds' centre (for precision).
  const glm::dvec3 centre(box.center());
  std::vector<double> volume(count, 0.0);
  std::vector<uint8_t> has_triangles(count, 0);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = id[mesh.indices[t]], b = id[mesh.indices[t + 1]], c = id[mesh.indices[t + 2]];
    if (a == b || b == c || c == a) continue;
    const glm::dvec3 p = glm::dvec3(mesh.positions[mesh.indices[t]]) - centre;
    const glm::dvec3 q = glm::dvec3(mesh.positions[mesh.indices[t + 1]]) - centre;
    const glm::dvec3 r = glm::dvec3(mesh.positions[mesh.indices[t + 2]]) - centre;
    const uint32_t shell = find_root(&parent, a);
    volume[shell] += glm::dot(p, glm::cross(q, r));
    has_triangles[shell] = 1;
  }
  // A shell thinner than this (a closed pair of coincident sheets) has no outside to face.
  const double size = box.longest_side();
  const double flat = 1e-9 * size * size * size;
  int positive = 0, negative = 0;
  for (uint32_t v = 0; v < count; ++v) {
    if (!has_triangles[v]) continue;  // not a shell's root, or a vertex of no triangle
    if (volume[v] > flat) {
      ++positive;
    } else if (volume[v] < -flat) {
      ++negative;
    } else {
      return Facing::kTwoSided;  // a flat closed shell
    }
  }
  if (positive > 0 && negative == 0) return Facing::kCounterClockwise;
  if (negative > 0 && positive == 0) return Facing::kClockwise;
  return Facing::kTwoSided;
}

}  // namespace rig
