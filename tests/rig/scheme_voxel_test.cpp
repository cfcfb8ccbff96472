// The voxel scheme (geodesic voxel binding) on constructed meshes with known answers, its pieces
// (triangle/box overlap, the solid, the geodesic search), cancelling, and bad input.

#include "rig/scheme_voxel.h"

#include <chrono>
#include <cmath>
#include <thread>

#include <gtest/gtest.h>

#include "rig/schemes.h"
#include "rig/synthetic_rig.h"
#include "rig/voxel_geodesic.h"
#include "rig/voxel_grid.h"

namespace {

// Adds the box [lo, hi] as a closed surface: each face an n x n grid of quads with its own
// vertices (as importers split a box at its edges), triangles wound outwards. Face `skip`
// (axis * 2 + side, side 1 the high one) is left out when given: an open box.
void add_box(rig::Mesh* m, const glm::vec3& lo, const glm::vec3& hi, int n, int skip = -1) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      if (axis * 2 + side == skip) continue;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const uint32_t base = static_cast<uint32_t>(m->positions.size());
      for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
          glm::vec3 p;
          p[axis] = side ? hi[axis] : lo[axis];
          p[u] = lo[u] + (hi[u] - lo[u]) * static_cast<float>(i) / static_cast<float>(n);
          p[v] = lo[v] + (hi[v] - lo[v]) * static_cast<float>(j) / static_cast<float>(n);
          m->positions.push_back(p);
        }
      }
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          const uint32_t a = base + static_cast<uint32_t>(j * (n + 1) + i), b = a + 1,
                         c = a + static_cast<uint32_t>(n + 1), d = c + 1;
          if (side) {
            m->indices.insert(m->indices.end(), {a, b, d, a, d, c});
          } else {
            m->indices.insert(m->indices.end(), {a, d, b, a, c, d});
          }
        }
      }
    }
  }
  m->normals.assign(m->positions.size(), glm::vec3(0, 0, 1));
}

// A closed tube along +X from 0 to `length`, radius `r`, `rings` rings of `sides` vertices and
// a centre vertex on each cap.
rig::Mesh tube(float length, float r, int rings, int sides) {
  rig::Mesh m;
  for (int k = 0; k < rings; ++k) {
    const float x = length * static_cast<float>(k) / static_cast<float>(rings - 1);
    for (int s = 0; s < sides; ++s) {
      const float a = 6.2831853f * static_cast<float>(s) / static_cast<float>(sides);
      m.positions.push_back({x, r * std::cos(a), r * std::sin(a)});
    }
  }
  const uint32_t ns = static_cast<uint32_t>(sides);
  for (uint32_t k = 0; k + 1 < static_cast<uint32_t>(rings); ++k) {
    for (uint32_t s = 0; s < ns; ++s) {
      const uint32_t a = k * ns + s, b = k * ns + (s + 1) % ns, c = a + ns, d = b + ns;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  }
  const uint32_t start = static_cast<uint32_t>(m.positions.size());
  m.positions.push_back({0, 0, 0});
  m.positions.push_back({length, 0, 0});
  const uint32_t last = static_cast<uint32_t>(rings - 1) * ns;
  for (uint32_t s = 0; s < ns; ++s) {
    m.indices.insert(m.indices.end(), {start, (s + 1) % ns, s});
    m.indices.insert(m.indices.end(), {start + 1, last + s, last + (s + 1) % ns});
  }
  m.normals.assign(m.positions.size(), glm::vec3(0, 0, 1));
  return m;
}

// Candidates 0..n-1 on joints 0..n-1, each with one segment from `start` along `axis`.
rig::CandidateSet bones(const std::vector<std::pair<glm::vec3, glm::vec3>>& segments) {
  rig::CandidateSet c;
  c.segment_first.push_back(0);
  for (size_t i = 0; i < segments.size(); ++i) {
    c.joints.push_back(static_cast<uint32_t>(i));
    c.positions.push_back(segments[i].first);
    c.segment_start.push_back(segments[i].first);
    c.segment_axis.push_back(segments[i].second);
    c.segment_first.push_back(static_cast<uint32_t>(i + 1));
  }
  return c;
}

float weight_of(const rig::VertexWeights& w, size_t v, uint32_t joint) {
  for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) {
    if (i->joint == joint) return i->weight;
  }
  return 0.0f;
}

// Every vertex with a finite position: finite weights in [0, 1] summing to 1.
void expect_valid(const rig::VertexWeights& w, const rig::Mesh& m, const char* what) {
  ASSERT_EQ(w.vertex_count(), m.vertex_count()) << what;
  for (size_t v = 0; v < w.vertex_count(); ++v) {
    float sum = 0.0f;
    for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) {
      ASSERT_TRUE(std::isfinite(i->weight) && i->weight >= 0.0f && i->weight <= 1.0f) << what << " vertex " << v;
      sum += i->weight;
    }
    ASSERT_NEAR(sum, 1.0f, 1e-5f) << what << " vertex " << v;
  }
}

rig::VertexWeights voxel(const rig::Mesh& m, const rig::CandidateSet& c, std::string* notes = nullptr,
                         const rig::SchemeSettings* settings = nullptr) {
  rig::SchemeScratch scratch;
  rig::VertexWeights w;
  EXPECT_TRUE(rig::compute_weights(rig::Scheme::kVoxel, m, c, &scratch, &w, settings));
  if (notes) *notes = scratch.notes;
  return w;
}

TEST(VoxelGrid, TriangleBoxOverlapSeparatesByEachAxisKind) {
  const glm::vec3 o(0.0f);
  // Through the cube, flat beside it (a box axis), above it (the normal), and beside its edge
  // though their boxes overlap (an edge cross product).
  EXPECT_TRUE(rig::triangle_overlaps_cube(o, 0.5f, {-2, -2, 0}, {2, -2, 0}, {0, 2, 0}));
  EXPECT_FALSE(rig::triangle_overlaps_cube(o, 0.5f, {0.6f, -2, 0}, {2, -2, 0}, {2, 2, 0}));
  EXPECT_FALSE(rig::triangle_overlaps_cube(o, 0.5f, {-2, -2, 0.7f}, {2, -2, 0.7f}, {0, 2, 0.7f}));
  EXPECT_FALSE(rig::triangle_overlaps_cube(o, 0.5f, {0.3f, 0.9f, 0}, {0.9f, 0.3f, 0}, {0.9f, 0.9f, 0}));
  EXPECT_TRUE(rig::triangle_overlaps_cube(o, 0.5f, {0.3f, 0.6f, 0}, {0.6f, 0.3f, 0}, {0.9f, 0.9f, 0}));
  // A triangle of zero area is its segment.
  EXPECT_TRUE(rig::triangle_overlaps_cube(o, 0.5f, {-1, 0, 0}, {1, 0, 0}, {0, 0, 0}));
  EXPECT_FALSE(rig::triangle_overlaps_cube(o, 0.5f, {-1, 0.6f, 0}, {1, 0.6f, 0}, {0, 0.6f, 0}));
}

// A closed box is surface around interior; with one face missing the flood gets in and only
// the surface is solid; the geodesic distance around a wall is longer than the straight line.
TEST(VoxelGrid, ClosedShellsAreFilledAndOpenOnesKeepTheirSurface) {
  for (bool open : {false, true}) {
    rig::Mesh m;
    add_box(&m, glm::vec3(0.0f), glm::vec3(1.0f), 2, open ? 5 : -1);
    rig::VoxelGrid g;
    ASSERT_TRUE(rig::layout_grid(glm::vec3(0.0f), glm::vec3(1.0f), 10, 1u << 20, &g));
    EXPECT_EQ(g.dims, glm::ivec3(12));
    ASSERT_TRUE(rig::mark_surface(m.positions.data(), m.positions.size(), m.indices.data(), nullptr,
                                  m.indices.size() / 3, &g, nullptr));
    std::vector<uint32_t> queue;
    const size_t solid = rig::fill_exterior(&g, &queue);
    const glm::ivec3 mid = g.cell_of(glm::vec3(0.5f));
    if (open) {
      EXPECT_EQ(g.label[g.index(mid.x, mid.y, mid.z)], uint8_t(rig::VoxelLabel::kExterior));
      EXPECT_LT(solid, 1000u);
    } else {
      EXPECT_EQ(g.label[g.index(mid.x, mid.y, mid.z)], uint8_t(rig::VoxelLabel::kInterior));
      EXPECT_EQ(solid, 1000u);  // all 10 x 10 x 10 inner cells
    }
  }
  // The vote fills the open box again (its rows through the hole see the inside on one side
  // only, the other two axes still vote) and leaves a lone sheet's half-space empty.
  for (bool sheet : {false, true}) {
    rig::Mesh m;
    if (sheet) {
      add_box(&m, glm::vec3(0.0f), glm::vec3(1.0f), 2);
      m.indices.resize(8 * 3);  // the face x = 0 alone
    } else {
      add_box(&m, glm::vec3(0.0f), glm::vec3(1.0f), 2, 5);
    }
    rig::VoxelGrid g;
    ASSERT_TRUE(rig::layout_grid(glm::vec3(0.0f), glm::vec3(1.0f), 10, 1u << 20, &g));
    ASSERT_TRUE(rig::mark_surface(m.positions.data(), m.positions.size(), m.indices.data(), nullptr,
                                  m.indices.size() / 3, &g, nullptr));
    std::vector<uint32_t> queue;
    rig::fill_exterior(&g, &queue);
    std::vector<uint8_t> votes;
    const size_t turned = rig::fill_by_votes(m.positions.data(), m.positions.size(), m.indices.data(), nullptr,
                                             m.indices.size() / 3, &g, &votes);
    const glm::ivec3 mid = g.cell_of(glm::vec3(0.5f));
    EXPECT_EQ(g.label[g.index(mid.x, mid.y, mid.z)],
              uint8_t(sheet ? rig::VoxelLabel::kExterior : rig::VoxelLabel::kInterior))
        << (sheet ? "sheet" : "open box");
    if (sheet) {
      EXPECT_EQ(turned, 0u);
    }
  }
  // Geodesic: a U of solid cells (a slab with a wall cut out of its middle).
  rig::VoxelGrid g;
  ASSERT_TRUE(rig::layout_grid(glm::vec3(0.0f), glm::vec3(5.0f, 3.0f, 1.0f), 5, 1u << 20, &g));
  for (int y = 1; y <= 3; ++y) {
    for (int x = 1; x <= 5; ++x) g.label[g.index(x, y, 1)] = uint8_t(rig::VoxelLabel::kInterior);
  }
  for (int y = 1; y <= 2; ++y) g.label[g.index(3, y, 1)] = uint8_t(rig::VoxelLabel::kExterior);
  rig::SolidCells solid;
  ASSERT_TRUE(rig::number_solid(g, &solid));
  ASSERT_EQ(solid.size(), 13u);
  rig::GeodesicWork work;
  const uint32_t seed = static_cast<uint32_t>(solid.id_of[g.index(1, 1, 1)]);
  const float zero = 0.0f;
  ASSERT_TRUE(rig::geodesic_distances(g, solid, &seed, &zero, 1, &work, nullptr));
  const float across = work.distance[static_cast<size_t>(solid.id_of[g.index(5, 1, 1)])];
  // (1,1) -> (2,2) -> (3,3) -> (4,2) -> (5,1): four diagonal steps of sqrt 2.
  EXPECT_NEAR(across, 4.0f * std::sqrt(2.0f) * g.cell, 1e-4f);
  EXPECT_EQ(work.distance[static_cast<size_t>(solid.id_of[g.index(2, 1, 1)])], g.cell);
}

// Issue 13: two closed boxes touching along the plane x = 0 (not sharing a vertex), each with its
// own bone inside: each box's vertices follow their own bone, the ones on the touching face too.
TEST(VoxelScheme, TwoTouchingShellsBindToTheirOwnBones) {
  rig::Mesh m;
  add_box(&m, {-1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 1.0f}, 4);
  const size_t first_b = m.positions.size();
  add_box(&m, {0.0f, 0.13f, 0.13f}, {1.0f, 1.13f, 1.13f}, 5);
  const rig::CandidateSet c =
      bones({{{-0.5f, 0.2f, 0.5f}, {0.0f, 0.6f, 0.0f}}, {{0.5f, 0.3f, 0.6f}, {0.0f, 0.6f, 0.0f}}});
  const rig::VertexWeights w = voxel(m, c);
  expect_valid(w, m, "boxes");
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    const uint32_t own = v < first_b ? 0u : 1u;
    EXPECT_GT(weight_of(w, v, own), 0.9f) << "vertex " << v << " at x " << m.positions[v].x;
  }
}

// A two-bone tube: the first bone's weight falls monotonically and smoothly along the tube from
// 1 at its start to 0 at the far end, and every vertex's weights sum to 1.
TEST(VoxelScheme, ATwoBoneTubeIsSmoothAndMonotone) {
  const int rings = 41, sides = 12;
  const rig::Mesh m = tube(2.0f, 0.2f, rings, sides);
  const rig::CandidateSet c = bones({{{0, 0, 0}, {1, 0, 0}}, {{1, 0, 0}, {1, 0, 0}}});
  const rig::VertexWeights w = voxel(m, c);
  expect_valid(w, m, "tube");
  std::vector<float> ring(rings, 0.0f);
  for (int k = 0; k < rings; ++k) {
    for (int s = 0; s < sides; ++s) ring[k] += weight_of(w, static_cast<size_t>(k * sides + s), 0) / sides;
  }
  EXPECT_GT(ring[2], 0.95f);
  EXPECT_LT(ring[rings - 3], 0.05f);
  EXPECT_NEAR(ring[rings / 2], 0.5f, 0.2f);
  for (int k = 0; k + 1 < rings; ++k) {
    EXPECT_LE(ring[k + 1], ring[k] + 1e-3f) << "ring " << k;
    EXPECT_LT(ring[k] - ring[k + 1], 0.25f) << "a step between rings " << k << " and " << k + 1;
  }
  // Each ring is bound alike all round (the grid does not show through).
  for (int k = 0; k < rings; ++k) {
    for (int s = 0; s < sides; ++s) {
      EXPECT_NEAR(weight_of(w, static_cast<size_t>(k * sides + s), 0), ring[k], 0.1f) << k << " " << s;
    }
  }
}

// The solid keeps a bent limb's bones apart: in an upside-down U the right arm's inner face lies
// 0.2 from the left arm's bone and 0.5 from its own (the straight line would bind it to the left
// bone), but through the solid the left bone is up, across and down again: it keeps its own.
// The arms are open at the bottom (the flood gets into them; the vote fills them again).
TEST(VoxelScheme, DistancesRunThroughTheSolidNotTheAir) {
  rig::Mesh m;
  const int bottom = 2;                                                            // the face y = lo
  add_box(&m, {0.0f, 0.0f, 0.0f}, {0.2f, 4.0f, 0.2f}, 16, bottom);                 // left arm
  add_box(&m, {0.0f, 4.0f, 0.0f}, {0.9f, 4.2f, 0.2f}, 8);                          // the bridge on top
  add_box(&m, {0.3f, 0.0f, 0.0f}, {0.9f, 4.0f, 0.2f}, 16, bottom);                 // right arm
  const rig::CandidateSet c = bones({{{0.1f, 0.1f, 0.1f}, {0.0f, 4.0f, 0.0f}},     // up the left arm
                                     {{0.8f, 4.1f, 0.1f}, {0.0f, -4.0f, 0.0f}}});  // down the right arm
  const rig::VertexWeights w = voxel(m, c);
  expect_valid(w, m, "U");
  size_t checked = 0;
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    const glm::vec3 p = m.positions[v];
    if (p.x == 0.3f && p.y < 2.0f) {
      EXPECT_GT(weight_of(w, v, 1), 0.9f) << "vertex " << v << " at y " << p.y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20u);
}

TEST(VoxelScheme, TheDefaultResolutionFollowsTheVertexCount) {
  EXPECT_EQ(rig::default_voxel_resolution(0), 48);
  EXPECT_EQ(rig::default_voxel_resolution(100000000), 160);
  EXPECT_LE(rig::default_voxel_resolution(1000), rig::default_voxel_resolution(10000));
}

// A cancel before the start returns at once; one during the computation within a few ms.
TEST(VoxelScheme, CancelReturnsEarly) {
  rig::SyntheticRigSpec spec;
  spec.vertices = 10000;
  spec.joints = 65;
  const rig::Rig r = rig::make_synthetic_rig(spec);
  const rig::CandidateSet c = rig::make_candidates(r.skeleton, rig::Candidates::kBones);
  rig::SchemeScratch scratch;
  rig::VertexWeights w;
  {
    rig::SchemeProgress progress;
    progress.cancel();
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_FALSE(rig::compute_weights(rig::Scheme::kVoxel, r.meshes[0], c, &scratch, &w, nullptr, &progress));
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.2);
  }
  rig::SchemeSettings fine;
  fine.voxel_resolution = 320;  // several seconds of work
  rig::SchemeProgress progress;
  std::chrono::steady_clock::time_point cancelled_at;
  std::thread canceller([&] {
    while (progress.fraction() < 0.2f) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    cancelled_at = std::chrono::steady_clock::now();
    progress.cancel();
  });
  const bool finished = rig::compute_weights(rig::Scheme::kVoxel, r.meshes[0], c, &scratch, &w, &fine, &progress);
  const auto returned = std::chrono::steady_clock::now();
  canceller.join();
  EXPECT_FALSE(finished);
  EXPECT_LT(std::chrono::duration<double>(returned - cancelled_at).count(), 0.25);
}

TEST(VoxelSchemeBadInput, EmptyMeshAndNoCandidates) {
  const rig::CandidateSet c = bones({{{0, 0, 0}, {1, 0, 0}}});
  rig::Mesh empty;
  std::string notes;
  EXPECT_EQ(voxel(empty, c, &notes).vertex_count(), 0u);
  const rig::Mesh t = tube(2.0f, 0.2f, 5, 6);
  const rig::VertexWeights none = voxel(t, rig::CandidateSet{}, &notes);
  ASSERT_EQ(none.vertex_count(), t.vertex_count());
  EXPECT_TRUE(none.influences.empty());
}

// No triangles, or only degenerate ones (all corners on one line or one point): every vertex is
// bound by its nearest bone, and the note says so.
TEST(VoxelSchemeBadInput, NoOrDegenerateTrianglesFallBackToTheNearestBone) {
  const rig::CandidateSet c = bones({{{0, 0, 0}, {1, 0, 0}}, {{1, 0, 0}, {1, 0, 0}}});
  rig::Mesh m = tube(2.0f, 0.2f, 5, 6);
  m.indices.clear();
  std::string notes;
  rig::VertexWeights w = voxel(m, c, &notes);
  expect_valid(w, m, "no triangles");
  EXPECT_NE(notes.find("nearest bone"), std::string::npos) << notes;
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    EXPECT_EQ(w.count(v), 1u);
    EXPECT_EQ(w.begin(v)->joint, m.positions[v].x <= 1.0f ? 0u : 1u) << v;  // ties to the lower
  }
  // Every triangle on one line, then every position on one point.
  rig::Mesh line;
  for (int i = 0; i < 30; ++i) line.positions.push_back({0.1f * static_cast<float>(i % 20), 0, 0});
  for (uint32_t i = 0; i + 2 < 30; ++i) line.indices.insert(line.indices.end(), {i, i + 1, i + 2});
  line.normals.assign(line.positions.size(), glm::vec3(0, 0, 1));
  expect_valid(voxel(line, c, &notes), line, "collinear");
  rig::Mesh point = line;
  for (glm::vec3& p : point.positions) p = glm::vec3(0.5f, 0.0f, 0.0f);
  w = voxel(point, c, &notes);
  expect_valid(w, point, "one point");
  EXPECT_NE(notes.find("nearest bone"), std::string::npos) << notes;
  // Indices out of range are skipped, not read.
  rig::Mesh bad = tube(2.0f, 0.2f, 5, 6);
  bad.indices[0] = 1000000;
  expect_valid(voxel(bad, c, &notes), bad, "index out of range");
}

// The model's scale changes nothing: the same tube at 1e-30 and 1e30 binds alike.
TEST(VoxelSchemeBadInput, TinyAndHugeScalesBindAlike) {
  const rig::Mesh m = tube(2.0f, 0.2f, 21, 8);
  const rig::CandidateSet c = bones({{{0, 0, 0}, {1, 0, 0}}, {{1, 0, 0}, {1, 0, 0}}});
  const rig::VertexWeights ref = voxel(m, c);
  for (float scale : {1e-30f, 1e30f}) {
    rig::Mesh s = m;
    for (glm::vec3& p : s.positions) p *= scale;
    rig::CandidateSet cs = c;
    for (glm::vec3& p : cs.positions) p *= scale;
    for (glm::vec3& p : cs.segment_start) p *= scale;
    for (glm::vec3& p : cs.segment_axis) p *= scale;
    const rig::VertexWeights w = voxel(s, cs);
    expect_valid(w, s, "scaled");
    for (size_t v = 0; v < m.vertex_count(); ++v) {
      EXPECT_NEAR(weight_of(w, v, 0), weight_of(ref, v, 0), 0.02f) << "scale " << scale << " vertex " << v;
    }
  }
}

// A vertex whose position is NaN or infinite gets no influence and a note; the rest bind.
TEST(VoxelSchemeBadInput, PositionsThatAreNotFiniteAreLeftUnbound) {
  rig::Mesh m = tube(2.0f, 0.2f, 11, 8);
  m.positions[3] = glm::vec3(NAN, 0.0f, 0.0f);
  m.positions[20] = glm::vec3(0.0f, INFINITY, 0.0f);
  const rig::CandidateSet c = bones({{{0, 0, 0}, {1, 0, 0}}, {{1, 0, 0}, {1, 0, 0}}});
  std::string notes;
  const rig::VertexWeights w = voxel(m, c, &notes);
  ASSERT_EQ(w.vertex_count(), m.vertex_count());
  EXPECT_EQ(w.count(3), 0u);
  EXPECT_EQ(w.count(20), 0u);
  EXPECT_NE(notes.find("2 vertices with a position that is not finite"), std::string::npos) << notes;
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    if (v == 3 || v == 20) continue;
    float sum = 0.0f;
    for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) sum += i->weight;
    EXPECT_NEAR(sum, 1.0f, 1e-5f) << v;
  }
}

// Resolutions at both ends of the setting's range; the largest is lowered to fit the cell budget
// and the note says so. Smoothing 0 and 16 and one influence stay valid.
TEST(VoxelSchemeBadInput, ExtremeSettingsStayValid) {
  const rig::Mesh m = tube(2.0f, 0.2f, 11, 8);
  const rig::CandidateSet c = bones({{{0, 0, 0}, {1, 0, 0}}, {{1, 0, 0}, {1, 0, 0}}});
  rig::SchemeSettings s;
  std::string notes;
  s.voxel_resolution = 16;
  expect_valid(voxel(m, c, &notes, &s), m, "16");
  s.voxel_resolution = 1024;
  s.voxel_smoothing = 16;
  s.max_influences = 1;
  rig::Mesh cube;
  add_box(&cube, glm::vec3(0.0f), glm::vec3(2.0f), 3);
  const rig::VertexWeights w = voxel(cube, c, &notes, &s);
  expect_valid(w, cube, "1024");
  EXPECT_NE(notes.find("lowered from 1024"), std::string::npos) << notes;
  for (size_t v = 0; v < w.vertex_count(); ++v) EXPECT_EQ(w.count(v), 1u);
}

}  // namespace
