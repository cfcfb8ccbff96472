#include "rig/facing.h"

#include <gtest/gtest.h>

#include "rig/demo_rig.h"
#include "rig/synthetic_rig.h"

namespace {

// A unit cube with its corners split per face (as importers split them at hard edges), its
// triangles counter-clockwise seen from outside; `flip` winds them the other way.
rig::Mesh split_cube(bool flip) {
  rig::Mesh m;
  const glm::vec3 n[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& normal : n) {
    // Two axes across the face, u x v = normal, so (0,0),(1,0),(1,1),(0,1) run counter-clockwise.
    const glm::vec3 u = std::abs(normal.x) > 0.5f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 v = glm::cross(normal, u);
    const uint32_t base = static_cast<uint32_t>(m.positions.size());
    for (const auto& [a, b] : {std::pair<float, float>{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      m.positions.push_back(0.5f * (normal + a * u + b * v));
      m.normals.push_back(normal);
    }
    for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + k);
  }
  if (flip)
    for (size_t t = 0; t < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
  return m;
}

TEST(Facing, AClosedMeshSplitAtItsCornersFacesOutward) {
  EXPECT_EQ(rig::mesh_facing(split_cube(false)), rig::Facing::kCounterClockwise);
  EXPECT_EQ(rig::mesh_facing(split_cube(true)), rig::Facing::kClockwise);
}

TEST(Facing, AHoleAFlippedTriangleOrAnInsideOutShellMakeItTwoSided) {
  rig::Mesh open = split_cube(false);
  open.indices.resize(open.indices.size() - 6);  // one face gone
  EXPECT_EQ(rig::mesh_facing(open), rig::Facing::kTwoSided);
  rig::Mesh flipped = split_cube(false);
  std::swap(flipped.indices[1], flipped.indices[2]);
  EXPECT_EQ(rig::mesh_facing(flipped), rig::Facing::kTwoSided);
  // Two cubes, one of them inside out: no one side faces outward on both.
  rig::Mesh two = split_cube(false);
  const rig::Mesh other = split_cube(true);
  const uint32_t base = static_cast<uint32_t>(two.positions.size());
  for (const glm::vec3& p : other.positions) two.positions.push_back(p + glm::vec3(3, 0, 0));
  for (uint32_t i : other.indices) two.indices.push_back(base + i);
  two.normals.resize(two.positions.size());
  EXPECT_EQ(rig::mesh_facing(two), rig::Facing::kTwoSided);
  // The same two both outward: one facing for the whole mesh.
  for (size_t t = base / 4 * 6; t < two.indices.size(); t += 3) std::swap(two.indices[t + 1], two.indices[t + 2]);
  EXPECT_EQ(rig::mesh_facing(two), rig::Facing::kCounterClockwise);
}

TEST(Facing, ADoubleSidedSheetAndNoTrianglesAreTwoSided) {
  rig::Mesh sheet;
  sheet.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  sheet.indices = {0, 1, 2, 0, 2, 1};  // both sides, closed but without a volume
  EXPECT_EQ(rig::mesh_facing(sheet), rig::Facing::kTwoSided);
  EXPECT_EQ(rig::mesh_facing(rig::Mesh{}), rig::Facing::kTwoSided);
  rig::Mesh degenerate;
  degenerate.positions = {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  degenerate.indices = {0, 1, 2};
  EXPECT_EQ(rig::mesh_facing(degenerate), rig::Facing::kTwoSided);
}

// The demo and synthetic rigs are tubes open at their ends: both sides can be seen.
TEST(Facing, TheOpenDemoAndSyntheticTubesAreTwoSided) {
  for (const char* name : {"arm", "mannequin", "tentacle"}) {
    rig::Rig r;
    ASSERT_TRUE(rig::make_demo_rig(name, &r));
    for (const rig::Mesh& m : r.meshes) EXPECT_EQ(rig::mesh_facing(m), rig::Facing::kTwoSided) << name;
  }
  rig::SyntheticRigSpec spec;
  spec.vertices = 5000;
  const rig::Rig synthetic = rig::make_synthetic_rig(spec);
  for (const rig::Mesh& m : synthetic.meshes) EXPECT_EQ(rig::mesh_facing(m), rig::Facing::kTwoSided);
}

}  // namespace
