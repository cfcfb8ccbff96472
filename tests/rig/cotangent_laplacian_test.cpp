// The cotangent Laplacian of small meshes with known cotangents.

#include "rig/cotangent_laplacian.h"

#include <cmath>
#include <map>
#include <utility>

#include <gtest/gtest.h>

namespace {

std::map<std::pair<uint32_t, uint32_t>, double> summed(const std::vector<rig::SparseEntry>& entries) {
  std::map<std::pair<uint32_t, uint32_t>, double> m;
  for (const rig::SparseEntry& e : entries) m[{e.row, e.col}] += e.value;
  return m;
}

// A right isosceles triangle: the angle at the right corner has cotangent 0, the two others 1.
TEST(CotangentLaplacian, ARightTriangleHasItsCotangentsRowsSummingToZeroAndAThirdOfItsArea) {
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const uint32_t tri[] = {0, 1, 2};
  std::vector<rig::SparseEntry> e;
  std::vector<double> mass;
  rig::cotangent_laplacian(p, tri, 1, &e, &mass);
  auto m = summed(e);
  // Edge 1-2 faces the right angle at 0: weight 0. Edges 0-1 and 0-2 face 45-degree angles: 1/2.
  EXPECT_NEAR(m[std::make_pair(1u, 2u)], 0.0, 1e-12);
  EXPECT_NEAR(m[std::make_pair(0u, 1u)], -0.5, 1e-12);
  EXPECT_NEAR(m[std::make_pair(0u, 2u)], -0.5, 1e-12);
  EXPECT_NEAR(m[std::make_pair(1u, 0u)], m[std::make_pair(0u, 1u)], 1e-15);
  for (uint32_t r = 0; r < 3; ++r) {
    double row = 0.0;
    for (uint32_t c = 0; c < 3; ++c) row += m[std::make_pair(r, c)];
    EXPECT_NEAR(row, 0.0, 1e-12) << r;
    EXPECT_NEAR(mass[r], 0.5 / 3.0, 1e-12) << r;
  }
}

// An obtuse angle's negative cotangent is clamped to 0; triangles with a repeated corner, no area
// or an index out of range are left out; three triangles on one edge all add their terms.
TEST(CotangentLaplacian, ObtuseAnglesClampAndBadTrianglesAreLeftOut) {
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {2, 0, 0}, {1, 0.1, 0}, {1, 0, 1}, {1, 0, -1}, {3, 0, 0}};
  const uint32_t tris[] = {0, 1, 2, 0, 1, 3, 0, 1, 4, 0, 0, 1, 0, 1, 5, 0, 1, 9};
  std::vector<rig::SparseEntry> e;
  std::vector<double> mass;
  rig::cotangent_laplacian(p, tris, 6, &e, &mass);
  auto m = summed(e);
  // Edge 0-1 faces the obtuse angle at 2 (clamped to 0) and right angles at 3 and 4 (cot 0).
  EXPECT_NEAR(m[std::make_pair(0u, 1u)], 0.0, 1e-12);
  EXPECT_LT(m[std::make_pair(0u, 2u)], 0.0);
  for (const rig::SparseEntry& x : e) {
    EXPECT_LT(x.row, 5u);
    EXPECT_LT(x.col, 5u);
  }
  EXPECT_EQ(mass[5], 0.0);  // only in the degenerate triangle
}

}  // namespace
