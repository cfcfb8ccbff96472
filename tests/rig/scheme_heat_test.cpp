// The heat scheme on constructed surfaces with known answers: a closed tube around two bones
// (smooth, monotone, summing to 1), the same tube split per face corner (welding), scaled by 10^4,
// a piece no bone can see, points on no surface, and bad input.

#include "rig/scheme_heat.h"

#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include "rig/candidates.h"
#include "rig/schemes.h"

namespace {

// Two bones along +X: root at 0, a leaf at 1 (its segment continues to 2).
rig::Skeleton two_bones(float scale = 1.0f) {
  rig::Skeleton s;
  for (int j = 0; j < 2; ++j) {
    s.names.push_back("j" + std::to_string(j));
    s.parents.push_back(j - 1);
    s.rest_local.push_back(glm::translate(glm::mat4(1.0f), glm::vec3(j > 0 ? scale : 0.0f, 0, 0)));
    s.rest_trs.push_back(rig::Transform{});
    s.inverse_bind.push_back(glm::translate(glm::mat4(1.0f), glm::vec3(-scale * static_cast<float>(j), 0, 0)));
    s.flags.push_back(rig::kJointIsBone);
  }
  return s;
}

constexpr int kRings = 41, kSides = 12;

// A closed tube of radius 0.2 from x = 0 to x = 2 (rings of kSides points, 0.05 apart, capped by
// a centre point at each end), counter-clockwise seen from outside, scaled by `scale`.
rig::Mesh tube(float scale = 1.0f) {
  rig::Mesh m;
  for (int r = 0; r < kRings; ++r)
    for (int a = 0; a < kSides; ++a) {
      const float angle = 6.2831853f * static_cast<float>(a) / kSides;
      m.positions.push_back(scale *
                            glm::vec3(0.05f * static_cast<float>(r), 0.2f * std::cos(angle), 0.2f * std::sin(angle)));
    }
  const uint32_t cap0 = static_cast<uint32_t>(m.positions.size());
  m.positions.push_back({0, 0, 0});
  const uint32_t cap1 = cap0 + 1;
  m.positions.push_back(scale * glm::vec3(2, 0, 0));
  const auto at = [](int r, int a) { return static_cast<uint32_t>(r * kSides + (a % kSides)); };
  for (int r = 0; r + 1 < kRings; ++r)
    for (int a = 0; a < kSides; ++a) {
      m.indices.insert(m.indices.end(), {at(r, a), at(r, a + 1), at(r + 1, a + 1)});
      m.indices.insert(m.indices.end(), {at(r, a), at(r + 1, a + 1), at(r + 1, a)});
    }
  for (int a = 0; a < kSides; ++a) {
    m.indices.insert(m.indices.end(), {cap0, at(0, a + 1), at(0, a)});
    m.indices.insert(m.indices.end(), {cap1, at(kRings - 1, a), at(kRings - 1, a + 1)});
  }
  m.normals = rig::compute_normals(m.positions, m.indices);
  m.authored.offsets.assign(m.positions.size() + 1, 0);
  return m;
}

// The mesh with every triangle's corners as vertices of their own, as importers split them.
rig::Mesh split(const rig::Mesh& m) {
  rig::Mesh s;
  for (uint32_t i : m.indices) {
    s.indices.push_back(static_cast<uint32_t>(s.positions.size()));
    s.positions.push_back(m.positions[i]);
    s.normals.push_back(m.normals[i]);
  }
  s.authored.offsets.assign(s.positions.size() + 1, 0);
  return s;
}

float weight_of(const rig::VertexWeights& w, size_t v, uint32_t joint) {
  for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i)
    if (i->joint == joint) return i->weight;
  return 0.0f;
}

void expect_valid(const rig::VertexWeights& w, size_t vertices, const char* what) {
  ASSERT_EQ(w.vertex_count(), vertices) << what;
  for (size_t v = 0; v < vertices; ++v) {
    float sum = 0.0f;
    for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) {
      ASSERT_TRUE(i->weight > 0.0f && i->weight <= 1.0f) << what << " vertex " << v << " weight " << i->weight;
      sum += i->weight;
    }
    ASSERT_NEAR(sum, 1.0f, 1e-5f) << what << " vertex " << v;
  }
}

rig::VertexWeights heat_of(const rig::Mesh& m, const rig::CandidateSet& c, std::string* notes = nullptr) {
  rig::SchemeScratch scratch;
  rig::VertexWeights w;
  EXPECT_TRUE(rig::compute_weights(rig::Scheme::kHeat, m, c, &scratch, &w));
  if (notes) *notes = scratch.notes;
  return w;
}

// Along the tube the root's weight falls from 1 to 0 without a rise and without a jump, the
// leaf's rises as it falls; each end belongs to its own bone.
TEST(HeatScheme, ATubeBlendsSmoothlyAndMonotonicallyAlongItsBones) {
  const rig::Mesh m = tube();
  const rig::CandidateSet c = rig::make_candidates(two_bones(), rig::Candidates::kBones);
  std::string notes;
  const rig::VertexWeights w = heat_of(m, c, &notes);
  expect_valid(w, m.vertex_count(), "tube");
  EXPECT_EQ(notes, "");
  float previous = 2.0f;
  for (int r = 0; r < kRings; ++r) {
    float ring = 0.0f;
    for (int a = 0; a < kSides; ++a) ring += weight_of(w, static_cast<size_t>(r * kSides + a), 0);
    ring /= kSides;
    // The ring is one value: the tube is symmetric around its axis.
    for (int a = 0; a < kSides; ++a)
      EXPECT_NEAR(weight_of(w, static_cast<size_t>(r * kSides + a), 0), ring, 0.02f) << "ring " << r;
    if (previous <= 1.0f) {
      EXPECT_LE(ring, previous + 1e-4f) << "ring " << r;
      EXPECT_LT(previous - ring, 0.2f) << "a jump at ring " << r;
    }
    previous = ring;
    if (r <= 10) {
      EXPECT_GT(ring, 0.9f) << "ring " << r;
    }
    if (r >= 30) {
      EXPECT_LT(ring, 0.1f) << "ring " << r;
    }
  }
  // Both bones share the middle: the blend is not a step at the joint.
  float middle = 0.0f;
  for (int a = 0; a < kSides; ++a) middle += weight_of(w, static_cast<size_t>(20 * kSides + a), 0);
  middle /= kSides;
  EXPECT_GT(middle, 0.2f);
  EXPECT_LT(middle, 0.8f);
}

// Split per face corner, the surface is still one: the weights are those of the shared tube, at
// every corner of each point. Scaled by 10^4 (a model in millimetres), they do not change.
TEST(HeatScheme, SplitCornersAndAHugeScaleGiveTheSameWeights) {
  const rig::Mesh m = tube();
  const rig::CandidateSet c = rig::make_candidates(two_bones(), rig::Candidates::kBones);
  const rig::VertexWeights shared = heat_of(m, c);
  const rig::Mesh corners = split(m);
  const rig::VertexWeights apart = heat_of(corners, c);
  expect_valid(apart, corners.vertex_count(), "split");
  for (size_t k = 0; k < m.indices.size(); ++k)
    for (uint32_t j = 0; j < 2; ++j)
      ASSERT_NEAR(weight_of(apart, k, j), weight_of(shared, m.indices[k], j), 1e-4f) << "corner " << k;

  const rig::Mesh big = tube(1e4f);
  const rig::CandidateSet big_c = rig::make_candidates(two_bones(1e4f), rig::Candidates::kBones);
  const rig::VertexWeights scaled = heat_of(big, big_c);
  expect_valid(scaled, big.vertex_count(), "scaled");
  for (size_t v = 0; v < m.vertex_count(); ++v)
    for (uint32_t j = 0; j < 2; ++j) ASSERT_NEAR(weight_of(scaled, v, j), weight_of(shared, v, j), 2e-3f) << v;
}

// A separate closed box that every path to the bones enters the tube to reach sees no bone: it
// is attached to the nearest one through the surfaces, said in the notes. Points in no triangle
// take two-segment weights, also said.
TEST(HeatScheme, APieceNoBoneCanSeeAndLoosePointsFallBackWithANote) {
  rig::Mesh m = tube();
  const rig::CandidateSet c = rig::make_candidates(two_bones(), rig::Candidates::kBones);
  // A box inside a shell around the tube's middle would see through; one above it, whose every
  // path to the bone axis passes through the tube's top wall from outside, cannot.
  const uint32_t base = static_cast<uint32_t>(m.positions.size());
  for (int k = 0; k < 8; ++k)
    m.positions.push_back(glm::vec3(0.45f + 0.1f * static_cast<float>(k & 1),
                                    0.5f + 0.1f * static_cast<float>((k >> 1) & 1),
                                    -0.05f + 0.1f * static_cast<float>((k >> 2) & 1)));
  const uint32_t faces[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  for (const auto& f : faces) m.indices.insert(m.indices.end(), {base + f[0], base + f[1], base + f[2]});
  m.positions.push_back({1.5f, 3.0f, 0.0f});  // in no triangle
  m.normals = rig::compute_normals(m.positions, m.indices);
  m.authored.offsets.assign(m.positions.size() + 1, 0);
  std::string notes;
  const rig::VertexWeights w = heat_of(m, c, &notes);
  expect_valid(w, m.vertex_count(), "box");
  EXPECT_NE(notes.find("1 piece of surface no bone can see (8 points)"), std::string::npos) << notes;
  EXPECT_NE(notes.find("1 point on no surface took two-segment weights"), std::string::npos) << notes;
  // The box sits over the root's bone (x 0.45..0.55): it follows the root.
  for (uint32_t v = base; v < base + 8; ++v) EXPECT_GT(weight_of(w, v, 0), 0.5f) << v;
  // The loose point at x = 1.5 lies along the leaf's bone.
  EXPECT_EQ(w.begin(m.vertex_count() - 1)->joint, 1u);
}

// Bad input gives weights (or none) and no crash: no triangles, only degenerate ones, NaN
// positions, no candidates, no vertices.
TEST(HeatScheme, BadInputFallsBackWithoutACrash) {
  const rig::CandidateSet c = rig::make_candidates(two_bones(), rig::Candidates::kBones);
  rig::Mesh points = tube();
  points.indices.clear();
  std::string notes;
  expect_valid(heat_of(points, c, &notes), points.vertex_count(), "no triangles");
  EXPECT_NE(notes.find("on no surface took two-segment weights"), std::string::npos) << notes;

  rig::Mesh flat = tube();
  for (glm::vec3& p : flat.positions) p.y = p.z = 0.0f;  // every triangle collapses to a line
  expect_valid(heat_of(flat, c), flat.vertex_count(), "degenerate triangles");

  rig::Mesh nan = tube();
  nan.positions[5] = glm::vec3(NAN, 0.0f, 0.0f);
  const rig::VertexWeights w = heat_of(nan, c);
  ASSERT_EQ(w.vertex_count(), nan.vertex_count());
  for (size_t v = 0; v < w.vertex_count(); ++v) {
    float sum = 0.0f;
    for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) sum += i->weight;
    ASSERT_TRUE(v == 5 ? sum == 0.0f || std::fabs(sum - 1.0f) < 1e-5f : std::fabs(sum - 1.0f) < 1e-5f)
        << v << " " << sum;
  }

  const rig::VertexWeights none = heat_of(tube(), rig::CandidateSet{});
  EXPECT_TRUE(none.influences.empty());
  rig::Mesh empty;
  EXPECT_EQ(heat_of(empty, c).vertex_count(), 0u);
}

// A cancel request stops the computation: compute_weights says so.
TEST(HeatScheme, ACancelledComputationSaysSo) {
  const rig::Mesh m = tube();
  const rig::CandidateSet c = rig::make_candidates(two_bones(), rig::Candidates::kBones);
  rig::SchemeProgress progress;
  progress.cancel();
  rig::SchemeScratch scratch;
  rig::VertexWeights w;
  EXPECT_FALSE(rig::compute_weights(rig::Scheme::kHeat, m, c, &scratch, &w, nullptr, &progress));
  rig::SchemeProgress fresh;
  EXPECT_TRUE(rig::compute_weights(rig::Scheme::kHeat, m, c, &scratch, &w, nullptr, &fresh));
  EXPECT_FLOAT_EQ(fresh.fraction(), 1.0f);
}

}  // namespace
