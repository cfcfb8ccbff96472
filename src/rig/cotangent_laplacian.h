#pragma once
// The cotangent Laplacian of a triangle mesh (Pinkall and Polthier; Meyer et al.), the smoothness
// term of the heat scheme's solve: for points i, j joined by an edge, L(i, j) = -(cot a + cot b) / 2
// over the angles a, b facing the edge, L(i, i) = -sum of the row, and the lumped mass of each
// point, a third of the area of its triangles. With it, L w = 0 where w is harmonic on the surface.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace rig {

// One entry of a sparse symmetric matrix (row, column, value); entries of the same place add up.
struct SparseEntry {
  uint32_t row, col;
  double value;
};

// Appends to `entries` the off-diagonal and diagonal entries of L for the `triangle_count`
// triangles (three indices each into `points`, any units: L is scale-free), and writes to `mass`
// (resized to points.size()) each point's lumped area (units squared). Triangles with an index out
// of range, a repeated corner or no area are left out, so a point in none of the others has an
// empty row and mass 0. Each cotangent is clamped to [0, 1e4] before use: an obtuse angle's
// negative cotangent would let the solution leave [0, 1] (the matrix stays an M-matrix), and a
// sliver's huge one would dominate its row. A non-manifold edge (three or more triangles) simply
// adds every triangle's term. Allocates.
void cotangent_laplacian(const std::vector<glm::dvec3>& points, const uint32_t* indices, size_t triangle_count,
                         std::vector<SparseEntry>* entries, std::vector<double>* mass);

}  // namespace rig
